sare_core_library(sare_model
  SOURCES
    ModelPlaceholder.cpp
  LIBS Eigen3::Eigen)
