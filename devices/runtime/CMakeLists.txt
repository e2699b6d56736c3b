# devices/runtime: the suit session every composition root uses (docs/architecture.md).
add_library(sare_runtime STATIC
  TimeSource.h SpscQueue.h SessionRecords.h SuitPeer.h
  LatencyHistogram.h LatencyHistogram.cpp
  ControlLoop.h ControlLoop.cpp
  CandumpLog.h CandumpLog.cpp
  FrameLogWriter.h FrameLogWriter.cpp
  RecordingSetup.h RecordingSetup.cpp
  SessionRecorder.h SessionRecorder.cpp
  SessionWriter.h SessionWriter.cpp
  VirtualCanPortClaim.h VirtualCanPortClaim.cpp
  RealTimeScheduling.h RealTimeScheduling.cpp
  SuitSession.h SuitSession.cpp SuitSessionRecording.cpp
  FaultHistoryRecorder.h FaultHistoryRecorder.cpp)
target_link_libraries(sare_runtime PUBLIC sare_devices PRIVATE sare_build_flags)

# The one trial service both front ends drive (the Trials screen, sare trial run --connect).
add_library(sare_trial_service STATIC TrialService.h TrialService.cpp TrialServiceCommands.cpp
                                      TrialServiceResult.cpp)
target_link_libraries(sare_trial_service PUBLIC sare_runtime sare_trialdb PRIVATE sare_build_flags)

# A fitting fed from a suit's live pressure, for the headless `sare fit` (and any front end).
add_library(sare_fitting_run STATIC FittingRun.h FittingRun.cpp)
target_link_libraries(sare_fitting_run PUBLIC sare_devices sare_fitting PRIVATE sare_build_flags)
