# A trial as the studio database follows it (docs/trials.md): registration as it
# runs, and a stored session's report inputs read back from its files.
sare_core_library(sare_trialdb
  SOURCES
    TrialRegistration.h TrialRegistration.cpp
    ExternalEmg.h ExternalEmg.cpp
    SessionReanalysis.h SessionReanalysis.cpp
    TrialResume.h TrialResume.cpp
    TrialDatabaseLink.h TrialDatabaseLink.cpp
    TrialSubject.h TrialSubject.cpp
    SessionProvenance.h SessionProvenance.cpp
    LiftExclusion.h LiftExclusion.cpp
  LIBS sare_report sare_storage sare_trial sare_control)
