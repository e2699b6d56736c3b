# Multi-site studies (docs/multisite.md): a study server's catalogue, the push of a site's
# database to it (audit chain, rows with global ids, recordings by content hash).
sare_core_library(sare_study
  SOURCES
  StudyCatalog.h StudyCatalog.cpp
  SiteAuditChain.h SiteAuditChain.cpp
  StudyFileStore.h StudyFileStore.cpp
  PushedRows.h PushedRows.cpp
  StudyPush.h StudyPush.cpp
  LIBS sare_storage Qt6::Sql)
# The sessions of a study with their stored results, for a pooled report (docs/reports.md).
sare_core_library(sare_study_report
  SOURCES
  StudyReportSource.h StudyReportSource.cpp
  LIBS sare_study sare_report)
