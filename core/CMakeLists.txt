# The tuning engine, one static library per folder. Each layer links only the layers below it:
#
#   base < expr < problem < model < ocp < solver < sim < design < codec < {exec, store} < session
#   store < export (the exports: the certified controller as C, its templates in export/templates)
#   design < device (calibrations, device-profile files) < session
#   export < session (the use cases: core/session is the clients' front door)
#   exec < cluster (the MPI executor, when MPI is found)
#
# and two checks keep it so, at build time:
# - includes: a layer's files may include only its own headers and those of the layers below
#   (cmake/LayerIncludes.cmake, run whenever a file of the layer changes);
# - the link: mpct_<layer>_layer_check is every object of the layer linked with the layers below
#   and nothing else, so a symbol from a layer above is undefined and the link fails.
# core links no Qt.

set(MPCT_LAYER_CHECK_MAIN ${CMAKE_CURRENT_SOURCE_DIR}/base/LayerCheckMain.cpp)

# mpct_layer(NAME SOURCES ... [LAYERS below ...] [PUBLIC libs ...] [PRIVATE libs ...])
function(mpct_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;LAYERS;PUBLIC;PRIVATE" ${ARGN})
  add_library(mpct_${name} STATIC ${L_SOURCES})
  target_include_directories(mpct_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  set(below "")
  foreach(l IN LISTS L_LAYERS)
    list(APPEND below mpct_${l})
  endforeach()
  target_link_libraries(mpct_${name} PUBLIC ${below} ${L_PUBLIC} PRIVATE ${L_PRIVATE})

  # The layers this one may see: itself and, transitively, every layer below.
  set(allowed ${name})
  foreach(l IN LISTS L_LAYERS)
    list(APPEND allowed ${l} ${MPCT_LAYERS_BELOW_${l}})
  endforeach()
  list(REMOVE_DUPLICATES allowed)
  set(MPCT_LAYERS_BELOW_${name} ${allowed} PARENT_SCOPE)

  file(GLOB_RECURSE files ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.h ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.c)
  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/layer-includes-${name}.stamp)
  string(REPLACE ";" "," allowedList "${allowed}")
  add_custom_command(OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -DLAYER=${name} -DALLOWED=${allowedList} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}
            -DSTAMP=${stamp} -P ${PROJECT_SOURCE_DIR}/cmake/LayerIncludes.cmake
    DEPENDS ${files} ${PROJECT_SOURCE_DIR}/cmake/LayerIncludes.cmake
    COMMENT "Checking that core/${name} includes only the layers below it")
  add_custom_target(mpct_${name}_includes DEPENDS ${stamp})
  add_dependencies(mpct_${name} mpct_${name}_includes)

  add_executable(mpct_${name}_layer_check ${MPCT_LAYER_CHECK_MAIN})
  target_link_libraries(mpct_${name}_layer_check PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,mpct_${name}>" ${below})
endfunction()

mpct_layer(base SOURCES base/Escape.cpp base/Files.cpp base/Machine.cpp base/NativeLibrary.cpp base/Phrase.cpp base/Process.cpp
  PRIVATE ${CMAKE_DL_LIBS})
# The C helpers the interpreter and the generated code share (expr/mpct_math.h), embedded as the
# generated code's prelude; rounded as written in the interpreter too.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/expr/mpct_math.h)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/expr/mpct_math.h MPCT_MATH_H_TEXT)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/expr/MathPrelude.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/MathPrelude.cpp @ONLY)
set_source_files_properties(expr/Tape.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
mpct_layer(expr SOURCES ${CMAKE_CURRENT_BINARY_DIR}/generated/MathPrelude.cpp expr/CSource.cpp expr/ExpressionParser.cpp expr/Symbolic.cpp expr/Tape.cpp
  LAYERS base)
mpct_layer(problem SOURCES problem/NonFinite.cpp problem/Problem.cpp problem/ProblemReader.cpp
  problem/ScenarioReader.cpp problem/TomlBounds.cpp problem/TomlDocument.cpp
  LAYERS expr base PRIVATE toml11::toml11)
mpct_layer(model SOURCES model/Model.cpp LAYERS problem expr base)
# The control moves' term, C that the exported controller holds too (export/Templates.h).
set_source_files_properties(ocp/mpct_moves.c PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# The sweeps' C text: compiled here for any model (mpct_sweeps_interpreted.c includes it) and
# embedded with its vector row operations in every model's native source (ocp/SweepsSource.h).
# Rounded as written.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ocp/mpct_sweeps.c
  ${CMAKE_CURRENT_SOURCE_DIR}/ocp/mpct_sweeps_vector.h)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/ocp/mpct_sweeps.c MPCT_SWEEPS_C_TEXT)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/ocp/mpct_sweeps_vector.h MPCT_SWEEPS_VECTOR_H_TEXT)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/ocp/SweepsSource.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/SweepsSource.cpp @ONLY)
set_source_files_properties(ocp/mpct_sweeps_interpreted.c ocp/mpct_sweeps_interpreted_w8.c ocp/mpct_sweeps_interpreted_w16.c
  PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
mpct_layer(ocp SOURCES ocp/DesignVector.cpp ocp/Ocp.cpp ocp/OcpModel.cpp ocp/OcpNative.cpp ocp/OcpSensitivities.cpp
  ocp/OcpStagewise.cpp ocp/Rk4.cpp ocp/mpct_moves.c ocp/mpct_sweeps_interpreted.c ocp/mpct_sweeps_interpreted_w8.c
  ocp/mpct_sweeps_interpreted_w16.c
  ${CMAKE_CURRENT_BINARY_DIR}/generated/SweepsSource.cpp
  LAYERS model base PUBLIC Eigen3::Eigen)
# The fast solver's C text, embedded for the controller export (solver/FastSolverSource.h); CMake
# configures again when it changes.
foreach(f mpct_fast_solver.h mpct_fast_solver.c)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/solver/${f})
endforeach()
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/solver/mpct_fast_solver.h MPCT_FAST_SOLVER_H_TEXT)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/solver/mpct_fast_solver.c MPCT_FAST_SOLVER_C_TEXT)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/solver/FastSolverSource.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/FastSolverSource.cpp @ONLY)
# Rounded as written, on every machine, like the native sweeps: no contraction into fused
# multiply-adds.
set_source_files_properties(solver/mpct_fast_solver.c PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
mpct_layer(solver SOURCES solver/Clock.cpp solver/DeviceProfile.cpp solver/FastSolver.cpp solver/IpoptTnlpAdapter.cpp solver/Solver.cpp
  solver/SolverRegistry.cpp solver/mpct_fast_solver.c ${CMAKE_CURRENT_BINARY_DIR}/generated/FastSolverSource.cpp
  LAYERS ocp PRIVATE PkgConfig::IPOPT)
mpct_layer(sim SOURCES sim/ClosedLoop.cpp sim/Conditions.cpp sim/Controller.cpp sim/Scenario.cpp sim/Settle.cpp sim/Signals.cpp LAYERS solver)
mpct_layer(design SOURCES design/AdmissibleScan.cpp design/BatchCertification.cpp design/Candidate.cpp design/Certificate.cpp design/Certification.cpp design/DesignSpace.cpp design/Evaluation.cpp design/EvaluationCache.cpp design/Executor.cpp design/FailureClassifier.cpp design/FrontGrid.cpp design/Importance.cpp design/RealTimeDichotomy.cpp design/Study.cpp design/StudyOptions.cpp design/StudyRun.cpp
  LAYERS sim)
mpct_layer(codec SOURCES codec/Codec.cpp codec/Differences.cpp LAYERS design PUBLIC nlohmann_json::nlohmann_json)
mpct_layer(exec SOURCES exec/Protocol.cpp exec/ThreadExecutor.cpp exec/WorkerPool.cpp
  LAYERS codec PUBLIC Threads::Threads)
mpct_layer(store SOURCES store/EvaluationWriter.cpp store/ProjectFile.cpp store/ProjectStore.cpp store/Schema.cpp store/Sqlite.cpp
  store/StudyRecord.cpp
  LAYERS codec PUBLIC SQLite::SQLite3 Threads::Threads)
mpct_layer(device SOURCES device/Calibration.cpp device/ProfileCache.cpp device/ProfileFile.cpp device/TimesCsv.cpp
  LAYERS design PRIVATE toml11::toml11)
# The exports: the certified controller's fixed C text is kept as files in export/templates/,
# embedded here (CMake configures again when one changes).
set(templates controller_api.h:MPCT_CONTROLLER_API_TEXT controller_glue.c:MPCT_CONTROLLER_GLUE_TEXT
    replay.c:MPCT_REPLAY_TEXT Makefile:MPCT_MAKEFILE_TEXT)
foreach(t ${templates})
  string(REPLACE ":" ";" t ${t})
  list(GET t 0 file)
  list(GET t 1 var)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/export/templates/${file})
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/export/templates/${file} ${var})
endforeach()
foreach(f mpct_moves.h:MPCT_MOVES_H_TEXT mpct_moves.c:MPCT_MOVES_C_TEXT)
  string(REPLACE ":" ";" f ${f})
  list(GET f 0 file)
  list(GET f 1 var)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ocp/${file})
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/ocp/${file} ${var})
endforeach()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/export/Templates.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/Templates.cpp @ONLY)
mpct_layer(export SOURCES export/ControllerExport.cpp export/Export.cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/Templates.cpp
  LAYERS store)
mpct_layer(session SOURCES session/Devices.cpp session/Documents.cpp session/Exports.cpp session/Inspection.cpp
  session/Project.cpp session/Simulation.cpp session/StudyLaunch.cpp
  session/StudySession.cpp LAYERS exec store device export)

# The MPI executor, beside the session (which takes any executor): only the command line links it.
if(MPCT_HAVE_MPI)
  mpct_layer(cluster SOURCES cluster/MpiCluster.cpp LAYERS exec PUBLIC MPI::MPI_C)
  target_compile_definitions(mpct_cluster PUBLIC MPCT_HAVE_MPI=1
    PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1) # the C API only: MPI-2 C++ bindings are gone from MPI-3
endif()

# Everything, for the executables and the tests.
add_library(mpct_core INTERFACE)
target_link_libraries(mpct_core INTERFACE mpct_session mpct_export)
