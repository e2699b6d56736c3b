# Importers (LabChart text, EDF/EDF+, CSV), the EDF+ recorder and its recovery.
set(SARE_STORAGE_IMPORT_SOURCES
  Recording.h Recording.cpp
  ImportError.h ImportError.cpp
  ImportOptions.h ImportOptions.cpp
  LocalFile.h LocalFile.cpp
  TextFile.h TextFile.cpp
  MappedReadWindow.h MappedReadWindow.cpp
  TextFields.h TextFields.cpp
  SampleMemory.h SampleMemory.cpp
  LabChartHeader.h LabChartHeader.cpp
  LabChartTextReader.h LabChartTextReader.cpp
  CsvReader.h CsvReader.cpp
  UniformTimeGrid.h UniformTimeGrid.cpp
  EdfHeader.h EdfHeader.cpp
  EdfReader.h EdfReader.cpp
  EdfLibTable.h EdfLibTable.cpp
  EdfDiscontinuousReader.h EdfDiscontinuousReader.cpp
  RecordingReader.h RecordingReader.cpp
  ImportBenchmark.h ImportBenchmark.cpp)
set(SARE_STORAGE_RECORDER_SOURCES
  EdfChannelSpec.h SuitRecordingChannels.cpp
  EdfFileLayout.h EdfFileLayout.cpp
  EdfAnnotationJournal.h EdfAnnotationJournal.cpp
  EdfRecorderSetup.h EdfRecorderSetup.cpp
  CreatedFile.h CreatedFile.cpp
  EdfJournalHeader.h EdfJournalHeader.cpp
  EdfRecorder.h EdfRecorder.cpp
  EdfRewriter.h EdfRewriter.cpp
  EdfHeaderBytes.h EdfHeaderBytes.cpp
  EdfTal.h EdfTal.cpp
  SafeFileReplace.h SafeFileReplace.cpp
  EdfRecovery.h EdfRecovery.cpp
  WorkerRegistry.h)
# The studio database (issue 10): schema and migrations, workers, fittings, parameter sets, audit trail.
set(SARE_STORAGE_STUDIO_SOURCES
  SqlDialect.h SqlDialect.cpp
  MultiSiteMigration.h MultiSiteMigration.cpp
  SqlSupport.h SqlSupport.cpp
  DatabaseLocation.h DatabaseLocation.cpp
  StudioSchema.h StudioSchema.cpp
  ShamScenarioMigration.h ShamScenarioMigration.cpp
  StudioFileIdentity.h StudioFileIdentity.cpp
  AuditKeyStore.h AuditKeyStore.cpp
  AuditSeal.h AuditSeal.cpp
  AuditTrail.h AuditTrail.cpp
  AuditChainVerifier.h AuditChainVerifier.cpp
  StudioRecords.h StudioRecords.cpp
  StudioDatabase.h StudioDatabase.cpp
  TrialStoreRecords.h TrialStoreRecords.cpp TrialStore.h TrialStore.cpp TrialStoreEmg.cpp
  TrialStoreSensor.h TrialStoreSensor.cpp
  FaultLog.h FaultLog.cpp)

sare_core_library(sare_storage
  SOURCES ${SARE_STORAGE_IMPORT_SOURCES} ${SARE_STORAGE_RECORDER_SOURCES} ${SARE_STORAGE_STUDIO_SOURCES}
  LIBS Qt6::Sql edflib::edflib)
