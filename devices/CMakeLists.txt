# devices: Qt SerialBus. CAN codec and suit link (sare_devices), simulated
# suit and virtual subject (sare_sim). Never includes a widget.
add_library(sare_devices STATIC
  DevicesPlaceholder.cpp)
target_include_directories(sare_devices PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sare_devices PUBLIC sare_core sare_resources Qt6::SerialBus Qt6::Network
                                   PRIVATE sare_build_flags)

add_subdirectory(sim)
