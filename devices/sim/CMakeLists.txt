add_library(sare_sim STATIC
  SimPlaceholder.cpp)
target_link_libraries(sare_sim PUBLIC sare_devices PRIVATE sare_build_flags)
