sare_core_library(sare_model
  SOURCES
    Units.h
    TwoLinkBody.h
    MsamModel.h
    MsamModel.cpp
    SksSensorModel.h
    SksSensorModel.cpp
    SksCalibration.h
    SksCalibration.cpp
    SpineCurvature.h
    SpineCurvature.cpp
    Anthropometrics.h
    Anthropometrics.cpp
    LinkedSegmentModel.h
    LinkedSegmentModel.cpp
  LIBS Eigen3::Eigen)
