sare_add_qtest(tst_commandline SOURCES tst_commandline.cpp LIBS sare_cli_support LABEL app)
