add_library(sare_sim STATIC
  ActuatorNode.cpp
  SimulatedRunMonitor.cpp
  ClosedLoopRun.cpp
  FaultInjection.cpp
  LiftTrajectory.cpp
  MuscleFatigueModel.cpp
  Scenario.cpp
  SimulatedSuit.cpp
  SksSensorNode.cpp
  SubjectModel.cpp
  SubjectModelParameters.cpp
  SubjectProfile.cpp
  SyntheticEmg.cpp
  VirtualSubject.cpp)
target_link_libraries(sare_sim PUBLIC sare_runtime PRIVATE sare_build_flags)
