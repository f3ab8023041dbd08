add_executable(mpctuner
  main.cpp
  CalibrateCommand.cpp
  CheckCommand.cpp
  SimulateCommand.cpp
  ProjectCommands.cpp
  StudyCommand.cpp
  StudyReport.cpp
)
target_link_libraries(mpctuner PRIVATE mpct_core CLI11::CLI11 nlohmann_json::nlohmann_json)

if(MPCT_BUILD_GUI)
  qt_add_executable(mpctuner-workbench workbench.cpp ${PROJECT_SOURCE_DIR}/resources/resources.qrc)
  target_link_libraries(mpctuner-workbench PRIVATE mpct_widgets)
  # French translation, kept with lupdate (target update_translations) and compiled by lrelease
  # into the binary's resources at :/i18n.
  file(GLOB widget_sources ${PROJECT_SOURCE_DIR}/widgets/*.cpp ${PROJECT_SOURCE_DIR}/widgets/*.h)
  qt_add_translations(mpctuner-workbench
    TS_FILES ${PROJECT_SOURCE_DIR}/translations/mpctuner_fr.ts
    SOURCES ${widget_sources} ${CMAKE_CURRENT_SOURCE_DIR}/workbench.cpp
    RESOURCE_PREFIX /i18n)
  add_dependencies(mpctuner-workbench mpctuner) # its worker processes
endif()
