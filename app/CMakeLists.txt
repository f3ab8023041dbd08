add_executable(mpctuner
  main.cpp
  CalibrateCommand.cpp
  Environment.cpp
  CheckCommand.cpp
  SimulateCommand.cpp
  ProjectCommands.cpp
  StudyCommand.cpp
  StudyReport.cpp
  PrintableOutput.cpp
)
target_compile_definitions(mpctuner PRIVATE MPCT_VERSION="${PROJECT_VERSION}")
if(MPCT_HAVE_MPI)
  # Open MPI first on the link line, so that it comes before Ipopt's sequential MUMPS in the
  # binary's search order: that MUMPS exports stand-ins for MPI_Init, MPI_Comm_rank,
  # MPI_Finalize and MPI_Wtime (its libseq), which would otherwise answer our calls (every rank
  # would be rank 0 of 1). Ipopt and MUMPS never call those C functions themselves;
  # MpiCluster checks the rank count against the launcher's.
  target_link_libraries(mpctuner PRIVATE mpct_cluster MPI::MPI_C)
endif()
target_link_libraries(mpctuner PRIVATE mpct_core CLI11::CLI11 nlohmann_json::nlohmann_json)
mpct_client_includes(mpctuner app ${MPCT_CLI_HEADERS})
# CLI11 is header-only (Debian ships no compiled form) and costs about 5 s per command file:
# compiled once as the target's precompiled header.
target_precompile_headers(mpctuner PRIVATE <CLI/CLI.hpp>)

if(MPCT_BUILD_GUI)
  qt_add_executable(mpctuner-workbench workbench.cpp Environment.cpp ${PROJECT_SOURCE_DIR}/resources/resources.qrc)
  target_link_libraries(mpctuner-workbench PRIVATE mpct_widgets)
  # French translation, kept with lupdate (target update_translations) and compiled by lrelease
  # into the binary's resources at :/i18n.
  file(GLOB widget_sources ${PROJECT_SOURCE_DIR}/widgets/*.cpp ${PROJECT_SOURCE_DIR}/widgets/*.h)
  # core's phrases (core/base/Phrase.h) are marked MPCT_PHRASE("Phrase", ...), read as QT_TRANSLATE_NOOP.
  set(phrase_sources ${PROJECT_SOURCE_DIR}/core/sim/Conditions.cpp ${PROJECT_SOURCE_DIR}/core/design/Certificate.cpp
                     ${PROJECT_SOURCE_DIR}/core/solver/SolverRegistry.cpp)
  qt_add_translations(mpctuner-workbench
    TS_FILES ${PROJECT_SOURCE_DIR}/translations/mpctuner_fr.ts
    SOURCES ${widget_sources} ${phrase_sources} ${CMAKE_CURRENT_SOURCE_DIR}/workbench.cpp
    LUPDATE_OPTIONS -tr-function-alias QT_TRANSLATE_NOOP+=MPCT_PHRASE
    RESOURCE_PREFIX /i18n)
  add_dependencies(mpctuner-workbench mpctuner) # its worker processes
endif()
