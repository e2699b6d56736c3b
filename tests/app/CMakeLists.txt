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
sare_add_qtest(tst_emgsummaryselection SOURCES tst_emgsummaryselection.cpp LIBS Qt6::Core LABEL app)
