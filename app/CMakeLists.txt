# Composition roots only: build the objects, parse the command line, print.
add_library(sare_cli_support STATIC cli/CommandLine.h cli/CommandLine.cpp cli/Output.h cli/Output.cpp)
target_include_directories(sare_cli_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sare_cli_support PUBLIC Qt6::Core PRIVATE sare_build_flags)

# How a connection string becomes a suit session, for the GUI and the CLI alike.
add_library(sare_session_composition STATIC session/ComposedSuitSession.h session/ComposedSuitSession.cpp)
target_include_directories(sare_session_composition PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sare_session_composition PUBLIC sare_runtime sare_sim PRIVATE sare_trial_service sare_build_flags)

add_executable(sare
  cli/main.cpp
  cli/Commands.h
  cli/ModelCommands.cpp
  cli/ModelSensitivityCommand.h cli/ModelSensitivityCommand.cpp
  cli/ModelSensitivity.h cli/ModelSensitivity.cpp
  cli/CohortEfficiency.h cli/CohortEfficiency.cpp
  cli/EmgCommands.cpp
  cli/EmgSummaryCommand.cpp
  cli/EmgSummaryOptions.h cli/EmgSummaryOptions.cpp
  cli/EmgFileSummary.h cli/EmgFileSummary.cpp
  cli/EmgSummaryOutput.h cli/EmgSummaryOutput.cpp
  cli/EmgSpectralOutput.h cli/EmgSpectralOutput.cpp
  cli/EmgSummaryRows.h cli/EmgSummaryRows.cpp
  cli/EmgSummaryInputs.h cli/EmgSummaryInputs.cpp
  cli/EmgBatchSummary.h cli/EmgBatchSummary.cpp
  cli/EmgLiftDetailOutput.h cli/EmgLiftDetailOutput.cpp
  cli/BenchEmgCommand.cpp
  cli/SafeOutputFile.h
  cli/SafeOutputFile.cpp
  cli/ImportCommands.cpp
  cli/CanCommands.cpp
  cli/CanDecodeCommand.cpp
  cli/SimulateCommand.cpp
  cli/SimulateSuitOptions.h cli/SimulateSuitOptions.cpp
  cli/StopSignals.h cli/StopSignals.cpp
  cli/RecoverCommand.cpp
  cli/SimulatedTrial.h cli/SimulatedTrial.cpp
  cli/TrialCommand.cpp
  cli/LargeAllocations.cpp
  cli/TrialOutput.h cli/TrialOutput.cpp
  cli/TrialDbCommands.h cli/TrialDbCommands.cpp cli/TrialResumeCommand.cpp
  cli/TrialAttachCommand.cpp
  cli/SessionReport.h cli/SessionReport.cpp
  cli/RecordCommand.cpp
  cli/EmulateCommand.cpp
  cli/TerminalKeys.h cli/TerminalKeys.cpp
  cli/ConnectedTrialCommand.cpp
  cli/HeadlessFitting.h cli/HeadlessFitting.cpp
  cli/FitOutput.h cli/FitOutput.cpp
  cli/FitCommand.cpp
  cli/DbCommand.cpp
  cli/DbPushCommand.cpp
  cli/DbVerifyCommand.cpp
  cli/ReplayRun.h cli/ReplayCommand.cpp cli/ReplayOutput.cpp
  cli/TrialWorker.h cli/TrialWorker.cpp
  cli/TrialCuePrinter.h)
target_link_libraries(sare PRIVATE sare_cli_support sare_session_composition sare_trial_service sare_core sare_sim sare_replay
                           sare_fitting_run sare_build_flags)

if(SARE_BUILD_GUI)
  # The GUI's composition, as a library so the UI tests connect the way the program does.
  add_library(sare_studio_composition STATIC
    studio/StudioSuitSession.h studio/StudioSuitSession.cpp
    studio/StudioSessionFactory.h studio/StudioSessionFactory.cpp
    studio/StudioWorkstation.h studio/StudioWorkstation.cpp
    studio/QuitSignals.h studio/QuitSignals.cpp
    studio/StartupConnection.h studio/StartupConnection.cpp)
  target_include_directories(sare_studio_composition PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(sare_studio_composition PUBLIC sare_ui sare_session_composition PRIVATE sare_build_flags)
  add_executable(sare-studio studio/main.cpp)
  target_link_libraries(sare-studio PRIVATE sare_studio_composition sare_build_flags)
  install(TARGETS sare-studio RUNTIME DESTINATION bin)
endif()
install(TARGETS sare RUNTIME DESTINATION bin)
if(SARE_BUILD_GUI)
  # sare report: the PDF through ui/report (Qt Gui, offscreen; no widgets).
  target_sources(sare PRIVATE cli/ReportCommand.cpp cli/EfficiencyText.h cli/EfficiencyText.cpp
    cli/PooledReport.h cli/PooledReportCommand.cpp)
  target_link_libraries(sare PRIVATE sare_report_pdf sare_study_report)
  target_compile_definitions(sare PRIVATE SARE_HAS_REPORT_PDF)
endif()
