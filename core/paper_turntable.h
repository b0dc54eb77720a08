// The paper's turntable: its encoder angle error as the paper's eq. 12 gives it, in one place
// for the simulator presets, the tests and the benchmarks.
#pragma once

#include "core/harmonic_series.h"

namespace nf {

/// f(alpha) = 2.0549" - 2.2607" sin(alpha) - 0.8042" cos(alpha) + ... (five harmonics), rad.
HarmonicSeries paperTurntableError();

}  // namespace nf
