sare_core_library(sare_emg
  SOURCES
    EmgPlaceholder.cpp
  LIBS Boost::headers)
