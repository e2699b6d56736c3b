#pragma once
// Optional amplitude normalisation of a subject's EMG (DESIGN §8): none, or
// divide by a maximum voluntary contraction (MVC) reference. Efficiency
// (eq. 9) compares an assisted with an unassisted trial, so both must sit on
// one scale: the only way to get an AssistComparison is through one
// SubjectNormalisation, which applies its single reference to both trials.

#include <QString>

#include <span>
#include <vector>

namespace sare::emg {

enum class NormalisationMethod { None, Mvc };

QString normalisationMethodName(NormalisationMethod method); // "none", "mvc"

// Peak (envelope unit) and iEMG (unit x s) of one trial, e.g. the mean over its lifts.
struct TrialAmplitude {
    double peak = 0.0;
    double iemg = 0.0;
};

class SubjectNormalisation;

// Assisted vs unassisted trial of one subject in one load condition, on one scale.
class AssistComparison {
public:
    const TrialAmplitude &assisted() const { return m_assisted; }
    const TrialAmplitude &unassisted() const { return m_unassisted; }
    NormalisationMethod method() const { return m_method; }
    double reference() const { return m_reference; }

private:
    friend class SubjectNormalisation;
    AssistComparison(const TrialAmplitude &assisted, const TrialAmplitude &unassisted,
                     NormalisationMethod method, double reference)
        : m_assisted(assisted), m_unassisted(unassisted), m_method(method), m_reference(reference)
    {
    }
    TrialAmplitude m_assisted;
    TrialAmplitude m_unassisted;
    NormalisationMethod m_method;
    double m_reference;
};

class SubjectNormalisation {
public:
    static SubjectNormalisation none();
    // referenceValue: the subject's MVC amplitude in the signal's unit (> 0, finite),
    // else std::invalid_argument.
    static SubjectNormalisation mvc(double referenceValue);

    NormalisationMethod method() const { return m_method; }
    double reference() const { return m_reference; } // 1 for None

    double apply(double value) const { return value / m_reference; }
    TrialAmplitude apply(const TrialAmplitude &trial) const { return {apply(trial.peak), apply(trial.iemg)}; }
    std::vector<double> apply(std::span<const double> samples) const;

    // Both trials scaled by this subject's one reference.
    AssistComparison compare(const TrialAmplitude &assisted, const TrialAmplitude &unassisted) const;

private:
    SubjectNormalisation(NormalisationMethod method, double reference)
        : m_method(method), m_reference(reference)
    {
    }
    NormalisationMethod m_method;
    double m_reference;
};

} // namespace sare::emg
