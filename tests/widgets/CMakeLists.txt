# One test program per part of the workbench (the problem's views, study jobs, the project file,
# the results' views, the trajectories), each with a folder of its own, so that ctest runs them
# side by side and a failure names the part. QtTest 6.4's watchdog (QTEST_FUNCTION_TIMEOUT, 300 s)
# measures a whole run, not a function: ctest's TIMEOUT bounds it.
set(MPCT_WORKBENCH_TESTS ProblemViewsTest StudyJobsTest ProjectFileTest ResultsViewsTest TrajectoriesTest)
foreach(view ${MPCT_WORKBENCH_TESTS})
  qt_add_executable(test_${view} ${view}.cpp ${PROJECT_SOURCE_DIR}/resources/resources.qrc)
  set_target_properties(test_${view} PROPERTIES AUTOMOC ON)
  target_link_libraries(test_${view} PRIVATE mpct_widgets Qt6::Test SQLite::SQLite3)
  target_compile_definitions(test_${view} PRIVATE MPCT_BINARY_DIR="${PROJECT_BINARY_DIR}" MPCT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(test_${view} mpctuner mpctuner-workbench)
  add_test(NAME test_${view} COMMAND test_${view})
  set_tests_properties(test_${view} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QTEST_FUNCTION_TIMEOUT=900000;MPCT_GUI_TMP=gui_tmp_${view}" TIMEOUT 600)
endforeach()

# Under ThreadSanitizer (make tsan), the tests in which a job's thread runs beside the window's:
# the others only repeat the release build's single-threaded checks, 30 times slower there.
# Under a real X server (Xvfb), where input and painting go through xcb, the widgets that take
# input (sliders, the job runner's states, the table's selection); not in the sanitizer build:
# the X libraries' own allocations are not ours to report.
find_program(XVFB_RUN xvfb-run)
function(mpct_workbench_subset view)
  cmake_parse_arguments(ARG "" "" "THREADS;X11" ${ARGN})
  if(MPCT_TSAN AND ARG_THREADS)
    add_test(NAME test_${view}_threads COMMAND test_${view} ${ARG_THREADS})
    set_tests_properties(test_${view}_threads PROPERTIES
      ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QTEST_FUNCTION_TIMEOUT=900000;MPCT_GUI_TMP=gui_tmp_${view}_threads" TIMEOUT 600)
  endif()
  if(NOT MPCT_SANITIZE AND XVFB_RUN AND ARG_X11)
    add_test(NAME test_${view}_x11
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:test_${view}> ${ARG_X11})
    set_tests_properties(test_${view}_x11 PROPERTIES
      ENVIRONMENT "QT_QPA_PLATFORM=xcb;MPCT_GUI_TMP=gui_tmp_${view}_x11" TIMEOUT 300)
  endif()
endfunction()

mpct_workbench_subset(ProblemViewsTest
  X11 boundAndShapeSlidersMoveTheBoxesAndTheChart invertedBoundsDisableRunWithTheReason)
mpct_workbench_subset(StudyJobsTest
  THREADS smallStudyFillsTheViewsWhileTheWindowStaysResponsive cancelAndResumeFromTheGui
          oneJobAtATimeAndClosingCancelsAndJoins thisMachinesProfileIsCalibratedAsAJobThenTheStudyRuns
          anIpoptSettingIsRecertifiedAsAJobThenExportsAsCode
  X11 oneJobAtATimeAndClosingCancelsAndJoins)
mpct_workbench_subset(ResultsViewsTest
  THREADS theSelectionStaysOnItsCandidateWhileAStudyRuns
  X11 theSelectionStaysOnItsCandidateWhileAStudyRuns aBrushOnTheParallelCoordinatesFiltersTheCandidateTable
      theTradeOffChartDrawsTheCertifiedFrontAndAClickSelectsItsSetting)
mpct_workbench_subset(TrajectoriesTest
  THREADS theLiveViewSurvivesTabSwitchesCancelAndResume theTrajectoriesFollowTheRunThenTwoCandidatesOverlay
  X11 theLiveViewSurvivesTabSwitchesCancelAndResume)
mpct_workbench_subset(ProjectFileTest
  X11 theStudyListSwitchesStudiesAndComparesTwo unsavedEditsAskBeforeQuitting)

# --help and --version need no window system: without a display they print, they do not abort.
add_test(NAME workbench_help_without_a_display COMMAND $<TARGET_FILE:mpctuner-workbench> --help)
set_tests_properties(workbench_help_without_a_display PROPERTIES
  ENVIRONMENT "DISPLAY=;WAYLAND_DISPLAY=;QT_QPA_PLATFORM="
  PASS_REGULAR_EXPRESSION "--screenshot <file>")
