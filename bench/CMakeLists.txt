# Benchmarks (not tests): `make bench` runs them; figures go to the README.
add_executable(mpct_bench ExpressionBench.cpp CoordinatorBench.cpp)
target_link_libraries(mpct_bench PRIVATE mpct_core benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(mpct_bench PRIVATE MPCT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(mpct_solver_grid SolverGrid.cpp)
target_link_libraries(mpct_solver_grid PRIVATE mpct_core)
target_compile_definitions(mpct_solver_grid PRIVATE MPCT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(mpct_cold_starts ColdStarts.cpp)
target_link_libraries(mpct_cold_starts PRIVATE mpct_core)
target_include_directories(mpct_cold_starts PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
target_compile_definitions(mpct_cold_starts PRIVATE MPCT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(MPCT_HAVE_MPI)
  add_executable(mpct_mpi_coordinator MpiCoordinator.cpp)
  # MPI before Ipopt's sequential MUMPS on the link line (see app/CMakeLists.txt).
  target_link_libraries(mpct_mpi_coordinator PRIVATE mpct_cluster MPI::MPI_C mpct_core)
  target_compile_definitions(mpct_mpi_coordinator PRIVATE MPCT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

if(MPCT_BUILD_GUI)
  # The shipped examples are resources: the window loads PVTOL from them.
  qt_add_executable(mpct_gui_latency GuiLatency.cpp ${PROJECT_SOURCE_DIR}/resources/resources.qrc)
  target_link_libraries(mpct_gui_latency PRIVATE mpct_widgets Qt6::Widgets)
endif()
