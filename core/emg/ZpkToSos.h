#pragma once
// Zeros/poles/gain of a digital filter -> cascade of second-order sections,
// following scipy.signal.zpk2sos with its default digital pairing ('nearest'):
// poles closest to the unit circle go into the last sections, each paired with
// the nearest zeros; the gain goes into the first section.

#include "core/emg/SecondOrderSections.h"
#include "core/emg/Zpk.h"

namespace sare::emg {

SosCascade zpkToSos(const Zpk &digital);

} // namespace sare::emg
