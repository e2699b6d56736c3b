sare_core_library(sare_control
  SOURCES
    SuitSignals.h SuitSignals.cpp
  LIBS sare_model sare_resources)
