# Importers (LabChart text, EDF/EDF+, CSV), the EDF+ recorder and its recovery.
set(SARE_STORAGE_IMPORT_SOURCES
  Recording.h Recording.cpp)
set(SARE_STORAGE_RECORDER_SOURCES)

sare_core_library(sare_storage
  SOURCES ${SARE_STORAGE_IMPORT_SOURCES} ${SARE_STORAGE_RECORDER_SOURCES}
  LIBS Qt6::Sql edflib::edflib)
