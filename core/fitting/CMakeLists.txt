# Fitting the suit to a worker (DESIGN §4 calibration, §9 storage): the pure
# procedure the fitting screen steps with live samples, and its parts.
sare_core_library(sare_fitting
  SOURCES
    FittingSample.h
    WorkerValidation.h WorkerValidation.cpp
    DonningChecklist.h DonningChecklist.cpp
    BaselineCapture.h BaselineCapture.cpp
    StoopDetector.h StoopDetector.cpp
    SksReferenceStrain.h SksReferenceStrain.cpp
    ThresholdSuggestion.h ThresholdSuggestion.cpp
    FittingProcedure.h FittingProcedure.cpp
  LIBS sare_model sare_control)

# A completed fitting stored with its parameter set (the Fitting screen, sare fit).
sare_core_library(sare_fitting_store
  SOURCES FittedWorkerStore.h FittedWorkerStore.cpp
  LIBS sare_fitting sare_storage sare_control)
