# devices: Qt SerialBus. CAN codec and suit link (sare_devices), simulated
# suit and virtual subject (sare_sim). Never includes a widget.
add_library(sare_devices STATIC
  Crc8J1850.h Crc8J1850.cpp
  SuitMessages.h SuitMessages.cpp
  SuitProtocol.h SuitProtocol.cpp
  FrameLayout.h FrameLayout.cpp
  FrameCodec.h FrameCodec.cpp
  DbcParser.h DbcParser.cpp
  DbcFrameDecoder.h DbcFrameDecoder.cpp
  MonotonicClock.h MonotonicClock.cpp
  PiMutex.h
  InProcessCanBus.h InProcessCanBus.cpp
  LinkSettings.h LinkSettings.cpp
  LinkStatistics.h LinkStatistics.cpp
  SampleSink.h
  LinkLog.h
  SocketCanInterface.h SocketCanInterface.cpp
  SuitLink.h SuitLink.cpp
  SuitLinkThread.h SuitLinkThread.cpp)
target_include_directories(sare_devices PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sare_devices PUBLIC sare_core sare_resources Qt6::SerialBus Qt6::Network
                                   PRIVATE sare_build_flags ${CMAKE_DL_LIBS})

add_subdirectory(runtime)
add_subdirectory(sim)
add_subdirectory(replay)
