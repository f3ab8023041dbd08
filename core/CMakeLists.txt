# The tuning engine. Links no Qt.
add_library(mpct_core STATIC
  exec/NativeLibrary.cpp
  exec/Protocol.cpp
  exec/Reproducible.cpp
  exec/ThreadExecutor.cpp
  exec/WorkerPool.cpp
  expr/CSource.cpp
  expr/ExpressionParser.cpp
  expr/GinacBridge.cpp
  expr/Tape.cpp
  problem/Problem.cpp
  problem/ProblemReader.cpp
  problem/ProblemWriter.cpp
  design/Certification.cpp
  design/DesignSpace.cpp
  design/Evaluation.cpp
  design/Study.cpp
  model/Model.cpp
  ocp/DesignVector.cpp
  ocp/Ocp.cpp
  ocp/OcpNative.cpp
  ocp/OcpSensitivities.cpp
  ocp/OcpStagewise.cpp
  ocp/Rk4.cpp
  sim/ClosedLoop.cpp
  sim/Clock.cpp
  sim/Controller.cpp
  sim/Scenario.cpp
  solver/FastSolver.cpp
  solver/IpoptTnlpAdapter.cpp
  store/ProjectStore.cpp
  store/StudySession.cpp
  store/Export.cpp
  solver/Solver.cpp
)
target_include_directories(mpct_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mpct_core
  PUBLIC Eigen3::Eigen PkgConfig::GINAC nlohmann_json::nlohmann_json Threads::Threads ${CMAKE_DL_LIBS}
  PRIVATE toml11::toml11 PkgConfig::IPOPT SQLite::SQLite3)
