sare_core_library(sare_control
  SOURCES
    SuitSignals.h SuitSignals.cpp
    FaultCode.h FaultCode.cpp
    ControllerState.h ControllerState.cpp
    ControllerSettings.h
    SettingsFields.h SettingsFields.cpp
    StrainFunction.h
    StrainTracker.h StrainTracker.cpp
    CommandReference.h CommandReference.cpp
    SafetyMonitor.h SafetyMonitor.cpp
    AssistController.h AssistController.cpp
    ControllerParameters.h ControllerParameters.cpp
    ParameterChangeSet.h ParameterChangeSet.cpp
    ParameterSetJson.h ParameterSetJson.cpp
  LIBS sare_model sare_resources)
