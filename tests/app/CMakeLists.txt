sare_add_qtest(tst_commandline SOURCES tst_commandline.cpp LIBS sare_cli_support LABEL app)
sare_add_qtest(tst_channelscli SOURCES tst_channelscli.cpp LIBS Qt6::Core LABEL app)
sare_add_qtest(tst_emgsummarycli SOURCES tst_emgsummarycli.cpp LIBS Qt6::Core LABEL app)
sare_add_qtest(tst_simulatecli SOURCES tst_simulatecli.cpp LIBS Qt6::Network LABEL app)
sare_add_qtest(tst_modelcli SOURCES tst_modelcli.cpp LIBS Qt6::Core LABEL app)
sare_add_qtest(tst_cancli SOURCES tst_cancli.cpp LIBS sare_devices LABEL app)
sare_add_qtest(tst_emgfiltercli SOURCES tst_emgfiltercli.cpp LIBS sare_emg LABEL app)
# The class itself, compiled in: it lives in the sare executable's sources.
sare_add_qtest(tst_safeoutputfile
  SOURCES tst_safeoutputfile.cpp ${PROJECT_SOURCE_DIR}/app/cli/SafeOutputFile.cpp LIBS Qt6::Core LABEL app)
# A kill while writing leaves nothing; --force keeps mode and owner (issue 23)
sare_add_qtest(tst_safeoutputreplace
  SOURCES tst_safeoutputreplace.cpp ${PROJECT_SOURCE_DIR}/app/cli/SafeOutputFile.cpp LIBS Qt6::Core LABEL app)
sare_add_qtest(tst_emgsummaryselection SOURCES tst_emgsummaryselection.cpp LIBS Qt6::Core LABEL app)
# sare emg summary over many files: --input repeated, a directory, stdin; --jobs (issue 21, part 3)
sare_add_qtest(tst_emgbatchsummarycli SOURCES tst_emgbatchsummarycli.cpp LIBS Qt6::Core LABEL app)
# MDF/MNF per channel and lift, --fatigue, and their reasons when absent (issue 24, parts 2 and 5)
sare_add_qtest(tst_emgsummaryspectralcli SOURCES tst_emgsummaryspectralcli.cpp LIBS sare_emg LABEL app)
# Per-lift phases, strain bins, MSAM force at the EMG peak and flags on simulated recordings (issue 19)
sare_add_qtest(tst_emgliftdetailcli SOURCES tst_emgliftdetailcli.cpp LIBS Qt6::Core LABEL app)
sare_add_qtest(tst_trialliftdetailcli SOURCES tst_trialliftdetailcli.cpp LIBS Qt6::Core LABEL app)
# Two real-time `sare simulate` and an offscreen `sare-studio --simulate` at once: no cross-talk.
if(SARE_BUILD_GUI)
  # Qt6::Network: the port probe that skips a port some other program holds.
  sare_add_qtest(tst_crosstalk SOURCES tst_crosstalk.cpp LIBS Qt6::Network LABEL ui NEEDS_CLI)
  target_compile_definitions(tst_crosstalk PRIVATE SARE_STUDIO_PATH="$<TARGET_FILE:sare-studio>")
  add_dependencies(tst_crosstalk sare-studio)
  # The real sare-studio (issue 23): signals take its quit path (exit 128 + N, database
  # checkpointed), and arguments it cannot honour end it with 1 and a sentence.
  sare_add_qtest(tst_studiosignals SOURCES tst_studiosignals.cpp StudioProcess.h LIBS Qt6::Sql LABEL ui)
  target_compile_definitions(tst_studiosignals PRIVATE SARE_STUDIO_PATH="$<TARGET_FILE:sare-studio>")
  add_dependencies(tst_studiosignals sare-studio)
  sare_add_qtest(tst_studioarguments SOURCES tst_studioarguments.cpp StudioProcess.h LIBS Qt6::Gui LABEL ui)
  target_compile_definitions(tst_studioarguments PRIVATE SARE_STUDIO_PATH="$<TARGET_FILE:sare-studio>")
  add_dependencies(tst_studioarguments sare-studio)
endif()
# The loaded real-time soak (scripts/soak-realtime.sh), short, so CI runs its path.
add_test(NAME soak_realtime_short
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/soak-realtime.sh 20 ${CMAKE_BINARY_DIR})
# RUN_SERIAL: its two busy loops would skew the timing of tests running beside it.
set_tests_properties(soak_realtime_short PROPERTIES LABELS app TIMEOUT 120 RUN_SERIAL TRUE)

if(SARE_BUILD_GUI)
  # The .deb as an operator's laptop installs it: built by CPack, linted, unpacked into a
  # temporary root and run from there (scripts/ci-package-test.sh), with every other test.
  add_test(NAME package_installed COMMAND ${PROJECT_SOURCE_DIR}/scripts/ci-package-test.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(package_installed PROPERTIES LABELS package TIMEOUT 600 RUN_SERIAL TRUE)
endif()
# sare emulate + sare record as two processes on one virtualcan bus (issue 17)
sare_add_qtest(tst_recordcli SOURCES tst_recordcli.cpp LIBS sare_storage sare_sim Qt6::Network LABEL app TIMEOUT 180)
# sare trial run --connect sim: the trial service from the command line (issue 17)
sare_add_qtest(tst_connectedtrialcli SOURCES tst_connectedtrialcli.cpp LIBS sare_trial sare_storage sare_sim Qt6::Network LABEL app TIMEOUT 400)
# Real-time trials: on the in-process simulated suit with the suit's own 20 ms sensor timeout,
# and with `sare emulate` as the suit in another process over virtualcan. Alone, as the soak, it
# measures the program. Even alone, CI once saw the emulator's SKS frames stop for over 20 ms; that
# case now runs with a stored engineer's set of 200 ms timeouts (the test says why).
set_tests_properties(tst_connectedtrialcli PROPERTIES RUN_SERIAL TRUE)
sare_add_qtest(tst_simulateoutput SOURCES tst_simulateoutput.cpp LIBS Qt6::Core LABEL app)
# sare simulate --scenario *-sham, --msam-decoupled, --muscles N (issue 19, sham helper's line)
sare_add_qtest(tst_simulatemsamcli SOURCES tst_simulatemsamcli.cpp LIBS Qt6::Core LABEL app TIMEOUT 300)
# Two `sare simulate` on one --out, 50 times: one wins, intact; the other is refused (issue 23)
sare_add_qtest(tst_simulaterace SOURCES tst_simulaterace.cpp LIBS sare_storage Qt6::Core LABEL app TIMEOUT 900)
# sare trial run --db killed mid-trial, then list, recover and resume (issue 11, trialdb helper's line)
sare_add_qtest(tst_trialcrash SOURCES tst_trialcrash.cpp LIBS sare_trial sare_storage Qt6::Sql LABEL app TIMEOUT 600)
if(SARE_BUILD_GUI)
  # sare report (issue 11, report helper's lines): the PDF needs the GUI build's ui/report.
  sare_add_qtest(tst_reportcli SOURCES tst_reportcli.cpp LIBS sare_report LABEL app)
  # sare report prints E_sham of a trial with sham runs, in its text and the PDF (issue 19)
  sare_add_qtest(tst_reportshamcli SOURCES tst_reportshamcli.cpp LIBS Qt6::Core LABEL app TIMEOUT 900)
  # sare report --study: the report pooled across a multi-site study's sessions (issue 22, pooled helper)
  sare_add_qtest(tst_pooledreportcli SOURCES tst_pooledreportcli.cpp LIBS sare_trial Qt6::Sql LABEL app TIMEOUT 600)
endif()
if(SARE_BUILD_GUI)
  # sare trial resume writes report.pdf only where it has the report (the GUI build's ui/report);
  # tst_reportcli runs a short trial through the protocol resource for `sare report --db`.
  target_compile_definitions(tst_trialcrash PRIVATE SARE_HAS_REPORT_PDF)
  target_link_libraries(tst_reportcli PRIVATE sare_trial)
endif()
# sare fit: the Fitting screen's procedure headless, on the lockstep simulated suit (issue 18)
sare_add_qtest(tst_fitcli SOURCES tst_fitcli.cpp LIBS sare_storage Qt6::Network Qt6::Sql LABEL app TIMEOUT 120)
# sare fit's captures (app/cli/HeadlessFitting, compiled in) on a lockstep simulated suit: its refusals
sare_add_qtest(tst_headlessfitting
  SOURCES tst_headlessfitting.cpp ${PROJECT_SOURCE_DIR}/app/cli/HeadlessFitting.cpp
  LIBS sare_session_composition sare_fitting_run LABEL app TIMEOUT 120)
# Another program's SQLite file given to every --db command, read-only commands (issue 23, dbopen helper's lines)
sare_add_qtest(tst_foreigndbcli SOURCES tst_foreigndbcli.cpp LIBS Qt6::Sql LABEL app TIMEOUT 400)
if(SARE_BUILD_GUI)
  target_compile_definitions(tst_foreigndbcli PRIVATE SARE_HAS_REPORT_PDF)
endif()
# sare db verify: the keyed audit trail from the command line (issue 23, audit helper's line)
sare_add_qtest(tst_dbverifycli SOURCES tst_dbverifycli.cpp LIBS sare_storage Qt6::Sql LABEL app TIMEOUT 600)
# Input files checked where they enter (issue 23, inputs helper): the subject-model file, a
# --dbc that is not a DBC, names that are not UTF-8, FIFOs, SIGHUP under nohup, bench emg's
# memory, trial resume --realtime.
sare_add_qtest(tst_subjectmodelcli SOURCES tst_subjectmodelcli.cpp LIBS sare_sim LABEL app)
sare_add_qtest(tst_candecodecli SOURCES tst_candecodecli.cpp LIBS sare_resources LABEL app)
sare_add_qtest(tst_inputfilescli SOURCES tst_inputfilescli.cpp LIBS sare_resources LABEL app)
sare_add_qtest(tst_stopsignalscli SOURCES tst_stopsignalscli.cpp LIBS Qt6::Core LABEL app)
sare_add_qtest(tst_trialresumecli SOURCES tst_trialresumecli.cpp LIBS Qt6::Core LABEL app)
sare_add_qtest(tst_benchemgcli SOURCES tst_benchemgcli.cpp LIBS Qt6::Core LABEL app)
# sare model sensitivity: E over each subject-model parameter's sourced range (issue 19)
sare_add_qtest(tst_modelsensitivitycli SOURCES tst_modelsensitivitycli.cpp LIBS sare_sim LABEL app)
# sare replay on recordings of sare simulate: reproduction, what-if sets, bad inputs (issue 21)
sare_add_qtest(tst_replaycli SOURCES tst_replaycli.cpp LABEL app)
