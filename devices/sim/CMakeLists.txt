add_library(sare_sim STATIC
  ActuatorNode.cpp
  ClosedLoopRecorder.cpp
  ClosedLoopRun.cpp
  ControlLoopHost.cpp
  FaultInjection.cpp
  LatencyHistogram.cpp
  LiftTrajectory.cpp
  Scenario.cpp
  SimulatedSuit.cpp
  SksSensorNode.cpp
  SubjectProfile.cpp
  SyntheticEmg.cpp
  VirtualSubject.cpp)
target_link_libraries(sare_sim PUBLIC sare_devices PRIVATE sare_build_flags)
