# tests/report
sare_add_qtest(tst_trialresult SOURCES tst_trialresult.cpp SyntheticTrial.h LIBS sare_report LABEL core)
sare_add_qtest(tst_trialresultwriters SOURCES tst_trialresultwriters.cpp SyntheticTrial.h LIBS sare_report LABEL core)
sare_add_qtest(tst_studentt SOURCES tst_studentt.cpp LIBS sare_emg LABEL core)
sare_add_qtest(tst_samplesizeestimate SOURCES tst_samplesizeestimate.cpp LIBS sare_report LABEL core)
sare_add_qtest(tst_liftdetailresult SOURCES tst_liftdetailresult.cpp SyntheticTrial.h SyntheticStrain.h LIBS sare_report LABEL core)
sare_add_qtest(tst_pooledtrialresult SOURCES tst_pooledtrialresult.cpp SyntheticTrial.h LIBS sare_report LABEL core)
sare_add_qtest(tst_trialresultfatigue SOURCES tst_trialresultfatigue.cpp SyntheticTrial.h LIBS sare_report LABEL core)
