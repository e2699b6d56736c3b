#pragma once
// How far two pipeline results for the same channel lie apart, relative to
// the reference's RMS: how `sare bench emg` checks the fast pipeline against
// the plain one.

#include "core/emg/EmgChannelResult.h"

namespace sare::emg {

struct EmgResultDifference {
    double bandpassedRelative = 0.0; // max |a - b| / RMS(reference.bandpassed); also rectified, moving RMS
    double envelopeRelative = 0.0;   // max |a - b| / RMS(reference.envelope)
    double iemgRelative = 0.0;       // |a - b| / |reference|
    double peakRelative = 0.0;       // |a - b| / RMS(reference.envelope)

    double worst() const;
};

EmgResultDifference compareResults(const EmgChannelResult &candidate, const EmgChannelResult &reference);

} // namespace sare::emg
