cmake_minimum_required(VERSION 3.25)
project(MpcTunerWorkbench VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The fast solver's iteration is C99 (core/solver/mpct_fast_solver.c): the exported controller
# carries the same text.
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(MPCT_BUILD_TESTS "Build the tests" ON)
option(MPCT_BUILD_BENCH "Build the benchmarks" ON)
option(MPCT_BUILD_GUI "Build the Qt workbench" ON)
# AddressSanitizer and UndefinedBehaviorSanitizer on everything this project compiles (make
# sanitize; CI runs the whole test suite so).
option(MPCT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# ThreadSanitizer on the threaded parts (make tsan: the executors, the study on threads, the
# closed-loop tap and the workbench's job runner). A build of its own: TSan cannot be combined
# with AddressSanitizer.
option(MPCT_TSAN "Build with ThreadSanitizer" OFF)

find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)   # adds -DHAVE_CSTDDEF
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(toml11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
# Studies on an MPI cluster (core/cluster), built when Open MPI's development files are there
# (tools/packages.txt installs them); `mpctuner --version` says whether it is in.
option(MPCT_WITH_MPI "Build the MPI executor when MPI is found" ON)
if(MPCT_WITH_MPI)
  find_package(MPI COMPONENTS C)
endif()
set(MPCT_HAVE_MPI ${MPI_C_FOUND})

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(MPCT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # With clang, the same objects carry libFuzzer's coverage too, so that the fuzz harnesses
  # (tests/fuzz) link against the sanitizer build instead of a third build of everything.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_compile_options(-fsanitize=fuzzer-no-link)
    set(MPCT_FUZZ ON)
  endif()
endif()

if(MPCT_TSAN)
  if(MPCT_SANITIZE)
    message(FATAL_ERROR "MPCT_TSAN and MPCT_SANITIZE are separate builds")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

if(MPCT_BUILD_GUI)
  find_package(Qt6 6.2 REQUIRED COMPONENTS Widgets Charts Test LinguistTools)
  set(CMAKE_AUTORCC ON)
endif()

add_subdirectory(core)

# The clients (app/, widgets/) reach core through core/session and these value headers only
# (docs/architecture.md says why each): checked at build time, as the layers are.
set(MPCT_CLIENT_HEADERS
  base/Escape.h base/Files.h base/Machine.h base/Phrase.h
  problem/Problem.h problem/Diagnostic.h
  ocp/OcpBackend.h ocp/DesignVector.h
  solver/Solver.h solver/SolverRegistry.h solver/DeviceProfile.h
  sim/ClosedLoop.h sim/Condition.h
  design/Candidate.h design/Certificate.h design/Certification.h design/DesignSpace.h design/Evaluation.h
  design/Importance.h design/Study.h design/StudyOptions.h
  codec/Codec.h codec/Differences.h
  store/ProjectStore.h store/StudyRecord.h)
# The command line is also a study's worker process and an MPI rank: it starts those executors.
set(MPCT_CLI_HEADERS exec/WorkerPool.h cluster/MpiCluster.h)
function(mpct_client_includes target client)
  set(allowed ${MPCT_CLIENT_HEADERS} ${ARGN})
  string(REPLACE ";" "," allowedList "${allowed}")
  file(GLOB files ${PROJECT_SOURCE_DIR}/${client}/*.h ${PROJECT_SOURCE_DIR}/${client}/*.cpp)
  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/client-includes-${target}.stamp)
  add_custom_command(OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -DCLIENT=${client} -DALLOWED=${allowedList} -DDIR=${PROJECT_SOURCE_DIR}
            -DSTAMP=${stamp} -P ${PROJECT_SOURCE_DIR}/cmake/ClientIncludes.cmake
    DEPENDS ${files} ${PROJECT_SOURCE_DIR}/cmake/ClientIncludes.cmake
    COMMENT "Checking that ${client}/ reaches core through core/session")
  add_custom_target(${target}_client_includes DEPENDS ${stamp})
  add_dependencies(${target} ${target}_client_includes)
endfunction()

if(MPCT_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

if(MPCT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(MPCT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
