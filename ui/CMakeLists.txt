# ui: Qt Widgets + Qwt. Windows, plots, editors, report rendering.
# Every plot lives behind ui/plot/ so the plotting library stays swappable.
add_library(sare_ui STATIC
  MainWindow.h MainWindow.cpp MainWindowBusy.cpp
  AboutDialog.h AboutDialog.cpp
  BuildInfo.h BuildInfo.cpp
  WindowCapture.h WindowCapture.cpp
  screens/LiveScreen.h screens/LiveScreen.cpp
  SuitConnection.h SuitConnection.cpp
  LiveHistory.h LiveHistory.cpp
  SuitStateText.h SuitStateText.cpp
  SafetyStrip.h SafetyStrip.cpp
  EmergencyStopFilter.h EmergencyStopFilter.cpp
  AssistGuard.h AssistGuard.cpp
  screens/ConnectionChoices.h screens/ConnectionChoices.cpp
  screens/ConnectionScreen.h screens/ConnectionScreen.cpp
  screens/FaultHistoryScreen.h screens/FaultHistoryScreen.cpp)
target_sources(sare_ui PRIVATE
  screens/FittingScreen.h screens/FittingScreen.cpp screens/FittingScreenPages.cpp screens/FittingScreenSave.cpp
  fitting/CalibrationPlot.h fitting/CalibrationPlot.cpp
  plot/PlotTrackerPicker.h plot/PlotTrackerPicker.cpp
  plot/PlotWidgetLook.h plot/PlotWidgetLook.cpp
  plot/CategoryScaleDraw.h plot/CategoryScaleDraw.cpp
  fitting/WorkerPicker.h fitting/WorkerPicker.cpp
  fitting/SuggestionTable.h fitting/SuggestionTable.cpp
  screens/ParameterEditor.h screens/ParameterEditor.cpp
  screens/ParameterTableModel.h screens/ParameterTableModel.cpp
  screens/ParameterValueDelegate.h screens/ParameterValueDelegate.cpp
  screens/ParameterSetBar.h screens/ParameterSetBar.cpp
  screens/AuditTrailView.h screens/AuditTrailView.cpp
  screens/PendingChangesPanel.h screens/PendingChangesPanel.cpp
  screens/ThresholdsScreen.h screens/ThresholdsScreen.cpp screens/ThresholdsScreenApply.cpp
  plot/TimePlotStack.h plot/TimePlotStack.cpp plot/TimePlotStackLook.cpp plot/TimePlotStackBand.cpp
  plot/TimePlotStackAxes.cpp plot/TimePlotStackSides.h
  plot/SampleSeriesData.h plot/SampleSeriesData.cpp plot/TimeScaleDraw.h plot/ScrollingCanvas.h plot/ScrollingCanvas.cpp plot/LiveTraceCurve.h
  screens/LiveScreenTimeline.h screens/LiveScreenTimeline.cpp
  screens/LiveScreenCharts.h screens/LiveScreenCharts.cpp
  widgets/NumericReadout.h widgets/NumericReadout.cpp
  widgets/ReservedLines.h
  widgets/SpineGauge.h widgets/SpineGauge.cpp
  widgets/LinePressureThermo.h widgets/LinePressureThermo.cpp
  UiBenchmark.h UiBenchmark.cpp)
target_include_directories(sare_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sare_ui PUBLIC sare_runtime sare_devices Eigen3::Eigen edflib::edflib Qt6::Widgets Qt6::PrintSupport Qwt::Qwt
                              PRIVATE sare_build_flags)
target_link_libraries(sare_ui PUBLIC sare_fitting sare_fitting_store)
# The trial report (issue 11): tables, figures and the PDF from core/report's TrialResult.
# Qt Gui only (no widgets), so the `sare` command line can print the PDF offscreen.
add_library(sare_report_pdf STATIC
  report/ReportTables.h report/ReportTables.cpp report/ReportSampleSizeTable.cpp report/ReportShamTable.cpp
  report/LiftDetailTables.h report/LiftDetailTables.cpp
  report/ReportFigureData.h report/ReportFigureData.cpp
  report/ChartAxes.h report/ChartAxes.cpp
  report/ReportPainting.h report/ReportPainting.cpp
  report/FatigueTables.h report/FatigueTables.cpp
  report/FatigueFigure.h report/FatigueFigure.cpp
  report/PdfPageFlow.h report/PdfPageFlow.cpp
  report/EfficiencyReportPdf.h report/EfficiencyReportPdf.cpp
  report/PooledReportTables.h report/PooledReportTables.cpp)
target_include_directories(sare_report_pdf PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sare_report_pdf PUBLIC sare_report Qt6::Gui PRIVATE sare_build_flags)
target_link_libraries(sare_ui PUBLIC sare_report_pdf)
target_sources(sare_ui PRIVATE
  report/ReportTableModel.h report/ReportTableModel.cpp
  report/LiftDetailPanel.h report/LiftDetailPanel.cpp
  report/FatiguePanel.h report/FatiguePanel.cpp
  report/EfficiencyBarPlot.h report/EfficiencyBarPlot.cpp
  report/StoredSessionPicker.h report/StoredSessionPicker.cpp
  report/StoredRunEmgPanel.h report/StoredRunEmgPanel.cpp
  report/StoredLiftExclusionPanel.h report/StoredLiftExclusionPanel.cpp
  screens/ReportsScreen.h screens/ReportsScreen.cpp screens/ReportsScreenAnalysis.cpp
  report/StudyReportDialog.h report/StudyReportDialog.cpp screens/ReportsScreenStudy.cpp)
target_link_libraries(sare_ui PUBLIC sare_study_report)
# Trials screen (issue 11): the live trial driver and its screen.
target_sources(sare_ui PRIVATE
  trial/LiveTrialDriver.h trial/LiveTrialDriver.cpp
  trial/TrialSetupPanel.h trial/TrialSetupPanel.cpp
  trial/TrialSubjectPicker.h trial/TrialSubjectPicker.cpp
  trial/TrialCuePanel.h trial/TrialCuePanel.cpp
  trial/TrialRunTable.h trial/TrialRunTable.cpp
  trial/InterruptedTrialsPanel.h trial/InterruptedTrialsPanel.cpp
  trial/TrialLivePlot.h trial/TrialLivePlot.cpp
  screens/TrialScreen.h screens/TrialScreen.cpp screens/TrialDialogs.cpp)
target_link_libraries(sare_ui PUBLIC sare_trial sare_trialdb sare_trial_service)
# External EMG per scenario run: attach the lab amplifier's file and check its alignment.
target_sources(sare_ui PRIVATE
  trial/RecordingLoader.h trial/RecordingLoader.cpp
  trial/EmgAttachDialog.h trial/EmgAttachDialog.cpp trial/EmgAttachDialogUi.cpp
  plot/EmgAlignmentPlot.h plot/EmgAlignmentPlot.cpp plot/EmgDisplayTrace.h plot/EmgDisplayTrace.cpp
  plot/AlignmentPlotItems.h plot/AlignmentPlotItems.cpp plot/AlignmentPlotTools.h plot/AlignmentPlotTools.cpp)
# What-if preview of staged or edited parameters over recorded lifts (issue 21, docs/replay.md)
target_sources(sare_ui PRIVATE
  preview/LiveHistorySession.h preview/LiveHistorySession.cpp
  preview/WhatIfComputation.h preview/WhatIfComputation.cpp
  preview/WhatIfPlot.h preview/WhatIfPlot.cpp
  preview/WhatIfLiftTable.h preview/WhatIfLiftTable.cpp
  preview/WhatIfPreview.h preview/WhatIfPreview.cpp
  preview/ThresholdsPreviewFeed.h preview/ThresholdsPreviewFeed.cpp
  report/WhatIfParameterFields.h report/WhatIfParameterFields.cpp
  report/StoredRecordingPreview.h report/StoredRecordingPreview.cpp)
target_link_libraries(sare_ui PUBLIC Qt6::Concurrent sare_replay)
# File > Push to study database… (issue 22, docs/architecture.md "Pushing from the GUI")
target_sources(sare_ui PRIVATE
  StudyPushJob.h StudyPushJob.cpp
  StudyPushDialog.h StudyPushDialog.cpp StudyPushDialogUi.cpp)
target_link_libraries(sare_ui PUBLIC sare_study)
