add_executable(mpctuner
  main.cpp
  CheckCommand.cpp
  SimulateCommand.cpp
  ProjectCommands.cpp
  StudyCommand.cpp
  StudyReport.cpp
)
target_link_libraries(mpctuner PRIVATE mpct_core CLI11::CLI11 nlohmann_json::nlohmann_json)
