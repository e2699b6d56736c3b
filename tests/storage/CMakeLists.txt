# tests/storage

# Importers: LabChart text, EDF/EDF+, CSV, format detection (importers helper's lines)
sare_add_qtest(tst_labcharttextreader SOURCES tst_labcharttextreader.cpp LIBS sare_storage)
sare_add_qtest(tst_edfreader SOURCES tst_edfreader.cpp LIBS sare_storage)
sare_add_qtest(tst_edfheaderrules SOURCES tst_edfheaderrules.cpp LIBS sare_storage)
# 16-bit EDF samples decoded from the mapped records: EDFlib's values to the bit, on many threads (issue 21)
sare_add_qtest(tst_edfdirectsamples SOURCES tst_edfdirectsamples.cpp EdfBytes.h LIBS sare_storage)
# Linear-time EDF+D: the timeout is the guard (the quadratic reader took 25 s here, this one 1 s).
sare_add_qtest(tst_edfdiscontinuous SOURCES tst_edfdiscontinuous.cpp LIBS sare_storage TIMEOUT 15)
sare_add_qtest(tst_csvreader SOURCES tst_csvreader.cpp LIBS sare_storage)
sare_add_qtest(tst_uniformtimegrid SOURCES tst_uniformtimegrid.cpp LIBS sare_storage)
sare_add_qtest(tst_mappedreadwindow SOURCES tst_mappedreadwindow.cpp LIBS sare_storage)
sare_add_qtest(tst_recordingreader SOURCES tst_recordingreader.cpp LIBS sare_storage)
sare_add_qtest(tst_importstreams SOURCES tst_importstreams.cpp LIBS sare_storage)
sare_add_qtest(tst_textfields SOURCES tst_textfields.cpp LIBS sare_storage)

# EDF+ recorder and recovery (recorder helper's lines)
sare_add_qtest(tst_edfrecorder SOURCES tst_edfrecorder.cpp EdfReadBack.h LIBS sare_storage)
# Every EDFlib open and close through one mutex: the GUI records and reads on two threads
sare_add_qtest(tst_edflibtable SOURCES tst_edflibtable.cpp LIBS sare_storage)
sare_add_qtest(tst_edfrecovery SOURCES tst_edfrecovery.cpp EdfReadBack.h KilledRecording.h LIBS sare_storage)
# Its CLI case skips when sare is not built (the asan preset builds core tests only), as tst_edfrecovery's do.
sare_add_qtest(tst_edfrecoverysafety SOURCES tst_edfrecoverysafety.cpp EdfReadBack.h KilledRecording.h
               LIBS sare_storage)
# The kill test's child: records in (faster than) real time until SIGKILL.
add_executable(recorder_child recorder_child.cpp)
target_link_libraries(recorder_child PRIVATE sare_storage sare_build_flags)
sare_add_qtest(tst_recorderkill SOURCES tst_recorderkill.cpp EdfReadBack.h LIBS sare_storage)
target_compile_definitions(tst_recorderkill PRIVATE RECORDER_CHILD_PATH="$<TARGET_FILE:recorder_child>")
add_dependencies(tst_recorderkill recorder_child)

# The studio database (issue 10, thresholds helper's lines)
sare_add_qtest(tst_studiodatabase SOURCES tst_studiodatabase.cpp LIBS sare_storage Qt6::Sql)
sare_add_qtest(tst_edfannotationcapacity SOURCES tst_edfannotationcapacity.cpp EdfReadBack.h LIBS sare_storage)
sare_add_qtest(tst_edfrecoverynorecord SOURCES tst_edfrecoverynorecord.cpp EdfReadBack.h KilledRecording.h
  LIBS sare_storage)
sare_add_qtest(tst_edfannotationjournallock SOURCES tst_edfannotationjournallock.cpp LIBS sare_storage)
# Output names claimed with O_EXCL, removed only while still ours (issue 23)
sare_add_qtest(tst_createdfile SOURCES tst_createdfile.cpp LIBS sare_storage)
# A damaged header replaced by the journal's copy, the data kept; onsets outside the recording (issue 23).
# Its CLI cases skip when sare is not built (the asan preset), as tst_edfrecovery's do.
sare_add_qtest(tst_edfrecoverydamagedheader SOURCES tst_edfrecoverydamagedheader.cpp EdfReadBack.h
  KilledRecording.h LIBS sare_storage)
# Trial tables (issue 11, trialdb helper's line)
sare_add_qtest(tst_trialstore SOURCES tst_trialstore.cpp LegacyAuditRows.h LIBS sare_storage Qt6::Sql)
# Schema v5: each recording's sensor geometry and strain calibration (issue 17)
sare_add_qtest(tst_trialsensormigration SOURCES tst_trialsensormigration.cpp LIBS sare_storage Qt6::Sql)
# Schema v6: each trial's parameter set, audit trail head and operator (issue 18)
sare_add_qtest(tst_trialprovenancemigration SOURCES tst_trialprovenancemigration.cpp LIBS sare_storage Qt6::Sql)
sare_add_qtest(tst_faultlog SOURCES tst_faultlog.cpp LIBS sare_storage Qt6::Sql)
# Other programs' SQLite files left alone, the read-only open (issue 23, dbopen helper's line)
sare_add_qtest(tst_studiodatabaseopen SOURCES tst_studiodatabaseopen.cpp LIBS sare_storage Qt6::Sql)
target_compile_definitions(tst_studiodatabaseopen PRIVATE SARE_FUZZ_CORPUS_DIR="${PROJECT_SOURCE_DIR}/fuzz/corpus")
# The keyed audit trail (issue 23, audit helper's lines): the tamper cases, the key store, schema 8
sare_add_qtest(tst_audittamper SOURCES tst_audittamper.cpp AuditTamperRig.h LIBS sare_storage Qt6::Sql)
sare_add_qtest(tst_auditkeys SOURCES tst_auditkeys.cpp AuditTamperRig.h LegacyAuditRows.h LIBS sare_storage Qt6::Sql)
# File names that are not UTF-8 and inputs that must be regular files (issue 23, inputs helper)
sare_add_qtest(tst_localfile SOURCES tst_localfile.cpp LIBS sare_storage)
sare_add_qtest(tst_shamscenariomigration SOURCES tst_shamscenariomigration.cpp LIBS sare_storage Qt6::Sql)
# A private PostgreSQL 15 server per test (issue 22, pgserver helper's lines; docs/building.md,
# "PostgreSQL tests"). Every PostgreSQL test links sare_pgtest_support.
add_library(sare_pgtest_support STATIC PostgresTestServer.cpp PostgresTestServer.h
  PostgresClusterAccount.cpp PostgresClusterAccount.h PostgresSuperuser.cpp PostgresSuperuser.h)
target_link_libraries(sare_pgtest_support PUBLIC Qt6::Core Qt6::Sql PRIVATE sare_build_flags)
target_include_directories(sare_pgtest_support PUBLIC ${PROJECT_SOURCE_DIR})
# The crash case's child: a process that dies with its server running.
add_executable(pgserver_child pgserver_child.cpp)
target_link_libraries(pgserver_child PRIVATE sare_pgtest_support sare_build_flags)
sare_add_qtest(tst_postgrestestserver SOURCES tst_postgrestestserver.cpp LIBS sare_pgtest_support)
target_compile_definitions(tst_postgrestestserver PRIVATE PGSERVER_CHILD_PATH="$<TARGET_FILE:pgserver_child>")
add_dependencies(tst_postgrestestserver pgserver_child)
# The studio database on PostgreSQL (issue 22, docs/architecture.md "Studio database on PostgreSQL").
sare_add_qtest(tst_sqldialect SOURCES tst_sqldialect.cpp LIBS sare_storage)
sare_add_qtest(tst_databaselocation SOURCES tst_databaselocation.cpp LIBS sare_storage)
sare_add_qtest(tst_studiodatabasepostgres SOURCES tst_studiodatabasepostgres.cpp LIBS sare_storage sare_pgtest_support)
sare_add_qtest(tst_postgrescredentials SOURCES tst_postgrescredentials.cpp LIBS sare_storage sare_pgtest_support)
