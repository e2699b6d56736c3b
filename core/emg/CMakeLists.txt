# EMG signal processing (DESIGN §8): Butterworth/notch design as SciPy, SOS
# filtering, zero-phase filtering, the EMG pipeline (plain and fast), measures,
# Welch PSD and the spectral fatigue indices (Eigen's FFT).
sare_core_library(sare_emg
  SOURCES
    SecondOrderSections.h
    Zpk.h Zpk.cpp
    ZpkToSos.h ZpkToSos.cpp
    ButterworthDesign.h ButterworthDesign.cpp
    SosFilter.h SosFilter.cpp
    ZeroPhaseFilter.h ZeroPhaseFilter.cpp
    EmgChannelResult.h
    SampleVector.h
    EmgMeasures.h EmgMeasures.cpp
    EmgPipelineSettings.h EmgPipelineSettings.cpp
    EmgPipeline.h EmgPipeline.cpp
    LargeBuffer.h LargeBuffer.cpp
    InterleavedCascade.h
    FastEmgPipeline.h FastEmgPipeline.cpp
    EmgTestSignal.h EmgTestSignal.cpp
    EmgResultComparison.h EmgResultComparison.cpp
    OnsetDetector.h OnsetDetector.cpp
    SampleRange.h
    LiftWindow.h LiftWindow.cpp
    LiftSegmenter.h LiftSegmenter.cpp
    LiftMetrics.h LiftMetrics.cpp
    SampleStatistics.h SampleStatistics.cpp
    AmplitudeNormalisation.h AmplitudeNormalisation.cpp
    Efficiency.h Efficiency.cpp
    GroupEfficiency.h GroupEfficiency.cpp
    EmgLiftAnalysis.h EmgLiftAnalysis.cpp
    ParallelChannelAnalysis.h ParallelChannelAnalysis.cpp
    EmgChannelSelection.h EmgChannelSelection.cpp
    EmgBenchmark.h EmgBenchmark.cpp
    LiftSettingsJson.h LiftSettingsJson.cpp
    SuitTraces.h SuitTraces.cpp
    LiftPhases.h LiftPhases.cpp
    MsamForceAtPeak.h MsamForceAtPeak.cpp
    LiftQualityFlags.h LiftQualityFlags.cpp
    LiftDetail.h LiftDetail.cpp
    LiftPhaseEfficiency.h LiftPhaseEfficiency.cpp
    Lanes.h
    LaneFft.h LaneFft.cpp
    ComplexDft.h ComplexDft.cpp
    WelchPsd.h WelchPsd.cpp
    BandpassedSignal.h BandpassedSignal.cpp
    SpectralFatigue.h SpectralFatigue.cpp
    FatigueTrend.h FatigueTrend.cpp
  LIBS Boost::headers sare_model Eigen3::Eigen)
# No FMA contraction anywhere (also on AArch64, where GCC would contract by
# default): results stay those of the written operation order, as SciPy's.
# -O3 for the filter loops outside Debug; never -ffast-math (it breaks exactness)
# and no -march (CI machines differ).
# -fno-math-errno only drops errno updates from sqrt, so its loops vectorise.
target_compile_options(sare_emg PRIVATE -ffp-contract=off -fno-math-errno $<$<NOT:$<CONFIG:Debug>>:-O3>)
