# What-if replay of recorded sessions (docs/replay.md): recorded SKS pressure through the assist
# controller and the simulator's actuator node. No bus, no thread, no widget.
add_library(sare_replay STATIC
  RecordedSession.h RecordedSession.cpp
  RecordedSessionFile.h RecordedSessionFile.cpp
  EdfSessionReader.cpp
  FrameLogSessionReader.cpp
  SessionReplay.h SessionReplay.cpp
  ReplayLifts.h ReplayLifts.cpp
  LesForceEstimate.h LesForceEstimate.cpp
  TransitionComparison.h TransitionComparison.cpp)
target_link_libraries(sare_replay PUBLIC sare_sim sare_runtime PRIVATE sare_build_flags)
