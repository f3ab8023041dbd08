# The workbench's views: one class per file, each a thin client of core/.
qt_add_library(mpct_widgets STATIC
  CandidateModel.cpp
  ConditionStyle.cpp
  ExportDialog.cpp
  MainWindow.cpp
  MainWindowMenus.cpp
  ProblemEditor.cpp
  ProblemHighlighter.cpp
  ProjectController.cpp
  Shown.cpp
  ResultsPanel.cpp
  CandidateSelection.cpp
  CandidatesView.cpp
  Charts.cpp
  CodeEditor.cpp
  ExclusionsView.cpp
  TradeOffView.cpp
  TrajectoriesView.cpp
  ParallelCoordinates.cpp
  ImportanceView.cpp
  SearchSpacePanel.cpp
  StudiesPanel.cpp
  StudyPanel.cpp
  JobRunner.cpp
  Language.cpp
)
set_target_properties(mpct_widgets PROPERTIES AUTOMOC ON)
mpct_client_includes(mpct_widgets widgets)
target_include_directories(mpct_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mpct_widgets PUBLIC mpct_core Qt6::Widgets Qt6::Charts)
