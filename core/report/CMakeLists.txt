# The trial result model and its JSON / CSV writers (DESIGN §9).
sare_core_library(sare_report
  SOURCES
    TrialResult.h ReportProvenance.h
    TrialResultBuilder.h TrialResultBuilder.cpp
    TrialGroupStatistics.h TrialGroupStatistics.cpp
    FatigueComparison.h FatigueComparison.cpp FatigueJson.h FatigueJson.cpp
    PooledTrialResult.h PooledTrialResult.cpp PooledTrialResultWriters.h PooledTrialResultWriters.cpp
    TrialResultJson.h TrialResultJson.cpp TrialResultJsonReader.cpp
    TrialResultCsv.h TrialResultCsv.cpp
    SampleSizeEstimate.h SampleSizeEstimate.cpp
    JsonFields.h SampleSummaryJson.h SampleSummaryJson.cpp LiftDetailJson.h LiftDetailJson.cpp
    RecordedSuitTraces.h RecordedSuitTraces.cpp
    ShamEfficiency.h ShamEfficiency.cpp
  LIBS sare_emg sare_trial Boost::headers)
