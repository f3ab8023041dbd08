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

# The layer include check refuses every spelling of an include of a layer above.
add_test(NAME layer_include_bypasses
         COMMAND ${CMAKE_COMMAND} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/layers_tmp
                 -DCHECK=${PROJECT_SOURCE_DIR}/cmake/LayerIncludes.cmake -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/IncludeBypasses.cmake)
# The clients' include check refuses every spelling of an include past core/session.
add_test(NAME client_include_bypasses
         COMMAND ${CMAKE_COMMAND} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/clients_tmp
                 -DCHECK=${PROJECT_SOURCE_DIR}/cmake/ClientIncludes.cmake -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/ClientIncludeBypasses.cmake)

# The command line through the real binary.
add_executable(test_cli app/CliTest.cpp app/DamagedProjectTest.cpp app/HostileInputTest.cpp)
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

# What the tool certifies: studies through the binary, their certified settings exported and run by
# a closed loop of the tests' own (tests/app/deployed/independent_loop.c, compiled with cc), and the
# default answer against the other searches. In the release build only: the sanitizers do not change
# what is certified, and every path of the tool these studies run is under them in the tests above.
if(NOT MPCT_SANITIZE AND NOT MPCT_TSAN)
  add_executable(test_certified app/DeployedLoopTest.cpp app/DefaultAnswerTest.cpp)
  target_link_libraries(test_certified PRIVATE mpct_core GTest::gtest GTest::gtest_main SQLite::SQLite3
                                               nlohmann_json::nlohmann_json)
  target_compile_definitions(test_certified PRIVATE MPCT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             MPCT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_dependencies(test_certified mpctuner)
  gtest_discover_tests(test_certified DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 600)
endif()

# Studies on MPI ranks (mpirun --oversubscribe -n 3 on this machine, as root too). Not in the
# sanitizer build: Open MPI's own allocations at MPI_Init are not ours to fix, and the executor's
# logic is the same code in both builds.
if(MPCT_HAVE_MPI AND MPIEXEC_EXECUTABLE AND NOT MPCT_SANITIZE)
  set(mpirun ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe)
  add_executable(test_mpi_ranks core/exec/MpiClusterTest.cpp)
  # MPI before Ipopt's sequential MUMPS on the link line (see app/CMakeLists.txt).
  target_link_libraries(test_mpi_ranks PRIVATE mpct_cluster MPI::MPI_C mpct_core GTest::gtest)
  target_compile_definitions(test_mpi_ranks PRIVATE MPCT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME mpi_ranks COMMAND ${mpirun} -n 3 $<TARGET_FILE:test_mpi_ranks>)
  set_tests_properties(mpi_ranks PROPERTIES TIMEOUT 120)

  add_executable(test_mpi_study app/MpiStudyTest.cpp)
  target_link_libraries(test_mpi_study PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json
                                               SQLite::SQLite3)
  target_compile_definitions(test_mpi_study PRIVATE MPCT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             MPCT_BINARY_DIR="${PROJECT_BINARY_DIR}" MPCT_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(test_mpi_study mpctuner)
  gtest_discover_tests(test_mpi_study DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 300)
endif()

if(MPCT_BUILD_GUI)
  add_subdirectory(widgets)
endif()

# The sources are as .clang-format writes them: once, in the release build (the sanitizer builds
# would read the same files again, 20 s each).
if(NOT MPCT_SANITIZE AND NOT MPCT_TSAN)
  add_test(NAME format COMMAND ${PROJECT_SOURCE_DIR}/tools/check-format.sh)
endif()

if(MPCT_FUZZ)
  add_subdirectory(fuzz)
endif()
