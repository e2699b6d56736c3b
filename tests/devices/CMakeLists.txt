# tests/devices
sare_add_qtest(tst_livesignalbuffer SOURCES tst_livesignalbuffer.cpp LIBS sare_devices LABEL devices)
sare_add_qtest(tst_crc8j1850 SOURCES tst_crc8j1850.cpp LIBS sare_devices LABEL devices)
sare_add_qtest(tst_framecodec SOURCES tst_framecodec.cpp LIBS sare_devices LABEL devices)
sare_add_qtest(tst_dbcagreement SOURCES tst_dbcagreement.cpp LIBS sare_devices LABEL devices)
sare_add_qtest(tst_syntheticemg SOURCES tst_syntheticemg.cpp LIBS sare_sim sare_emg LABEL devices)
# The EMG's fatigue model: its sources' protocol, recovery, bounds (issue 24)
sare_add_qtest(tst_musclefatiguemodel SOURCES tst_musclefatiguemodel.cpp LIBS sare_sim LABEL devices)
sare_add_qtest(tst_virtualsubject SOURCES tst_virtualsubject.cpp LIBS sare_sim LABEL devices)
sare_add_qtest(tst_cuedlifts SOURCES tst_cuedlifts.cpp LIBS sare_sim LABEL devices)
sare_add_qtest(tst_simulatedsuit SOURCES tst_simulatedsuit.cpp LIBS sare_sim LABEL devices)
sare_add_qtest(tst_closedloop SOURCES tst_closedloop.cpp LIBS sare_sim LABEL devices)
sare_add_qtest(tst_suitlink SOURCES tst_suitlink.cpp LIBS sare_devices LABEL devices)
# devices/runtime: rings, the in-process bus, the frame log format, the control loop and the session
sare_add_qtest(tst_spscqueue SOURCES tst_spscqueue.cpp LIBS sare_runtime LABEL devices)
sare_add_qtest(tst_inprocesscanbus SOURCES tst_inprocesscanbus.cpp LIBS sare_devices LABEL devices)
sare_add_qtest(tst_candumplog SOURCES tst_candumplog.cpp LIBS sare_runtime LABEL devices)
sare_add_qtest(tst_controlloop SOURCES tst_controlloop.cpp LIBS sare_runtime LABEL devices)
sare_add_qtest(tst_suitsession SOURCES tst_suitsession.cpp LIBS sare_sim LABEL devices TIMEOUT 400)
sare_add_qtest(tst_sessionrecorder SOURCES tst_sessionrecorder.cpp LIBS sare_runtime LABEL devices)
# Physics over long simulated runs (issue 9, ~80 s in Release): label "physics", so the
# sanitizer presets (core, devices) leave it to the release build; tst_closedloop runs the
# same closed loop under ASan and TSan.
sare_add_qtest(tst_emergentefficiency SOURCES tst_emergentefficiency.cpp EfficiencyRuns.h LIBS sare_sim sare_emg LABEL physics)
# MDF per lift falls over a long unassisted run, less with the assist: from activation (issue 24)
sare_add_qtest(tst_simulatedfatigue SOURCES tst_simulatedfatigue.cpp LIBS sare_sim sare_emg LABEL physics)
sare_add_qtest(tst_subjectmodel SOURCES tst_subjectmodel.cpp LIBS sare_sim LABEL devices)
# The subject-model file checked where it enters: each kind of bad file, ranges, corners (issue 23)
sare_add_qtest(tst_subjectmodelfile SOURCES tst_subjectmodelfile.cpp LIBS sare_sim LABEL devices)
# parseDbc refuses a file that is not a DBC (issue 23)
sare_add_qtest(tst_dbcparser SOURCES tst_dbcparser.cpp LIBS sare_devices LABEL devices)
# Counts every heap allocation on the control path (replaces operator new and malloc in its
# own executable only).
sare_add_qtest(tst_controlpathallocations SOURCES tst_controlpathallocations.cpp CountingAllocator.h
               CountingAllocator.cpp LIBS sare_runtime LABEL devices)
sare_add_qtest(tst_realtimescheduling SOURCES tst_realtimescheduling.cpp LIBS sare_runtime LABEL devices)
# devices/runtime/FittingRun: live pressure into the fitting procedure (sare fit, issue 18)
sare_add_qtest(tst_fittingrun SOURCES tst_fittingrun.cpp LIBS sare_fitting_run LABEL devices)
# What-if replay of recorded sessions, on recordings of the real closed loop (issue 21)
sare_add_qtest(tst_sessionreplay SOURCES tst_sessionreplay.cpp LIBS sare_replay LABEL devices)
sare_add_qtest(tst_recordedsessionfile SOURCES tst_recordedsessionfile.cpp LIBS sare_replay LABEL devices)
