include(GoogleTest)
# One GoogleTest executable per core area; tests use the public API only.
function(mpct_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE mpct_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE MPCT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             MPCT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST)
endfunction()
add_subdirectory(core)

# The command line through the real binary.
add_executable(test_cli app/CliTest.cpp app/DamagedProjectTest.cpp)
target_link_libraries(test_cli PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json SQLite::SQLite3)
target_compile_definitions(test_cli PRIVATE MPCT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MPCT_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(test_cli mpctuner)
gtest_discover_tests(test_cli DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 300)

# The exported controller: a study and an export through the binary, the directory compiled and
# replayed, the replay checked against the project file.
add_executable(test_export app/ControllerExportTest.cpp)
target_link_libraries(test_export PRIVATE mpct_core GTest::gtest GTest::gtest_main)
target_compile_definitions(test_export PRIVATE MPCT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MPCT_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(test_export mpctuner)
gtest_discover_tests(test_export DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 300)

if(MPCT_BUILD_GUI)
  add_subdirectory(widgets)
endif()

# The sources are as .clang-format writes them.
add_test(NAME format COMMAND ${PROJECT_SOURCE_DIR}/tools/check-format.sh)

if(MPCT_FUZZ)
  add_subdirectory(fuzz)
endif()
