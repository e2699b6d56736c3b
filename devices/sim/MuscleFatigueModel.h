#pragma once
// Myoelectric fatigue of the lumbar erector spinae (docs/architecture.md,
// "Muscle fatigue in the synthetic EMG"; issue 24): the muscle-fibre conduction
// velocity relative to fresh, S = CV/CV0, driven by the activation history.
//
//   dS/dt = -k a S + (1 - S) / tau
//
// Decline proportional to activation a (0..1 of maximal) while the muscle works,
// first-order recovery towards fresh with time constant tau. For constant a the
// step is exact: S -> S_inf + (S - S_inf) exp(-(k a + 1/tau) dt), with
// S_inf = 1 / (1 + k a tau), so S stays within [1 / (1 + k tau), 1].
//
// The parameters are the sources' own numbers, not tuned to any simulated result:
//  - recovery: median-frequency (MDF) recovery half-time 32-39 s on four lumbar
//    sites (L1, L5) after 45 s of isometric back extension at 80 % MVC
//    (Elfving, Liljequist, Dedering & Nemeth 2002, Eur J Appl Physiol,
//    doi:10.1007/s00421-002-0685-2);
//  - decline: normalised MDF slope -0.44 %/s at L5 (-0.36 %/s at L1) in the same
//    test, 45 s at 80 % MVC (Elfving, Nemeth & Arvidsson 2000, J Rehabil Med
//    32:117-123, doi:10.2340/1650197732117123; 55 healthy subjects).
// The slope is an MDF slope; in the spectral scaling model MDF is proportional to
// CV (Lindstrom & Magnusson 1977, Proc IEEE 65:653-662; Stulen & De Luca 1981,
// IEEE Trans Biomed Eng 28:515-523), so S carries all of the MDF decline: CV
// itself is reported to fall less than MDF (MUAP shape changes add to the shift;
// Merletti, Knaflitz & De Luca 1990, J Appl Physiol 69:1810-1820, not verified
// here), so read S as the effective spectral scale.
// k is derived from the protocol, not chosen: the model, run through the source's
// test (reference activation for reference duration from fresh), must give the
// source's least-squares slope; recovery during the contraction is part of the
// model, so k exceeds slope / activation. That the decline rate is linear in
// activation is the model's assumption (MDF slopes grow with force level,
// Nanthavanil & Deivanayagam 1989, Int J Ind Ergon 4:213-224; the form of that
// growth is not verified here). The numbers are read from the papers' abstracts;
// the scaling-model papers are cited for the form, not read here.

namespace sare::sim {

struct MuscleFatigueParameters {
    double referenceActivation = 0.8;   // 80 % MVC (Elfving et al. 2000, 2002)
    double referenceDurationS = 45.0;   // the sustained contraction's length
    double referenceSlopePerS = 0.0044; // MDF decline, fraction of initial per s (0.44 %/s, L5)
    double recoveryHalfTimeS = 35.0;    // mid of the 32-39 s half-times (Elfving et al. 2002)

    // Throws std::invalid_argument naming the parameter that cannot work.
    void validate() const;
};

class MuscleFatigueModel {
public:
    explicit MuscleFatigueModel(const MuscleFatigueParameters &parameters = {});

    // dtS of activation `activation` (clamped to 0..1), exactly for a constant activation.
    void advance(double activation, double dtS);
    void reset() { m_ratio = 1.0; }

    // CV/CV0: 1 fresh, lower when fatigued, never below minimumRatio().
    double conductionVelocityRatio() const { return m_ratio; }
    double minimumRatio() const { return 1.0 / (1.0 + m_declinePerS * m_recoveryTauS); }
    double declinePerS() const { return m_declinePerS; } // k, per unit activation
    double recoveryTimeConstantS() const { return m_recoveryTauS; }
    const MuscleFatigueParameters &parameters() const { return m_parameters; }

    // Least-squares slope of S over [0, durationS] of a constant activation from fresh (per s),
    // in closed form: what a sustained-contraction study's regression of normalised MDF measures.
    static double sustainedSlopePerS(double declinePerS, double recoveryTauS, double activation,
                                     double durationS);

private:
    MuscleFatigueParameters m_parameters;
    double m_declinePerS = 0.0;
    double m_recoveryTauS = 1.0;
    double m_ratio = 1.0;
};

} // namespace sare::sim
