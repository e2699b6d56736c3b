# Multi-site studies (issue 22, docs/multisite.md): pushes to a study on a private PostgreSQL
# server of the test's own.
sare_add_qtest(tst_studypush SOURCES tst_studypush.cpp LIBS sare_storage sare_study sare_trial sare_pgtest_support
  LABEL app TIMEOUT 600)
sare_add_qtest(tst_serverdatabasecli SOURCES tst_serverdatabasecli.cpp LIBS sare_trial sare_pgtest_support LABEL app)
# sare report --study from the server and from a study file: the same pooled report (pooled helper)
sare_add_qtest(tst_studyreportserver SOURCES tst_studyreportserver.cpp LIBS sare_trial sare_pgtest_support LABEL app)
