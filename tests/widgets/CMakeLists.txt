qt_add_executable(test_workbench WorkbenchTest.cpp ${PROJECT_SOURCE_DIR}/resources/resources.qrc)
set_target_properties(test_workbench PROPERTIES AUTOMOC ON)
target_link_libraries(test_workbench PRIVATE mpct_widgets Qt6::Test SQLite::SQLite3)
target_compile_definitions(test_workbench PRIVATE MPCT_BINARY_DIR="${PROJECT_BINARY_DIR}" MPCT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_workbench mpctuner mpctuner-workbench)
# Four shards (every fourth test function, WorkbenchTest.cpp's main), each with a folder of its own,
# so that ctest runs them side by side: as one process it was the sanitizer build's longest test
# (300 s), which the others could not fill the second core beside. QtTest 6.4's watchdog
# (QTEST_FUNCTION_TIMEOUT, 300 s) measures a whole run, not a function: ctest's TIMEOUT bounds it.
foreach(shard 0 1 2 3)
  add_test(NAME test_workbench_${shard} COMMAND test_workbench --shard ${shard} 4)
  set_tests_properties(test_workbench_${shard} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QTEST_FUNCTION_TIMEOUT=900000;MPCT_GUI_TMP=gui_tmp_${shard}" TIMEOUT 600)
endforeach()
# Under ThreadSanitizer (make tsan), the tests in which a job's thread runs beside the window's:
# the others only repeat the release build's single-threaded checks, 30 times slower there.
if(MPCT_TSAN)
  add_test(NAME test_workbench_threads
           COMMAND test_workbench smallStudyFillsTheViewsWhileTheWindowStaysResponsive cancelAndResumeFromTheGui
                   oneJobAtATimeAndClosingCancelsAndJoins theSelectionStaysOnItsCandidateWhileAStudyRuns
                   theLiveViewSurvivesTabSwitchesCancelAndResume theTrajectoriesFollowTheRunThenTwoCandidatesOverlay
                   thisMachinesProfileIsCalibratedAsAJobThenTheStudyRuns anIpoptSettingIsRecertifiedAsAJobThenExportsAsCode)
  set_tests_properties(test_workbench_threads PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QTEST_FUNCTION_TIMEOUT=900000" TIMEOUT 600)
endif()
# The widgets that take input (sliders, the job runner's states, the table's selection) once more
# under a real X server (Xvfb), where input and painting go through xcb. Not in the sanitizer
# build: the X libraries' own allocations are not ours to report.
if(NOT MPCT_SANITIZE)
  find_program(XVFB_RUN xvfb-run)
  if(XVFB_RUN)
    add_test(NAME test_workbench_x11
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:test_workbench>
                     boundAndShapeSlidersMoveTheBoxesAndTheChart oneJobAtATimeAndClosingCancelsAndJoins
                     theSelectionStaysOnItsCandidateWhileAStudyRuns aBrushOnTheParallelCoordinatesFiltersTheCandidateTable
                     theTradeOffChartDrawsTheCertifiedFrontAndAClickSelectsItsSetting
                     theLiveViewSurvivesTabSwitchesCancelAndResume theStudyListSwitchesStudiesAndComparesTwo
                     invertedBoundsDisableRunWithTheReason unsavedEditsAskBeforeQuitting)
    set_tests_properties(test_workbench_x11 PROPERTIES
      ENVIRONMENT "QT_QPA_PLATFORM=xcb;MPCT_GUI_TMP=gui_tmp_x11" TIMEOUT 300)
  endif()
endif()
