#include "core/paper_turntable.h"

#include "core/constants.h"

namespace nf {

HarmonicSeries paperTurntableError() {
    // The paper's figures, arcsec.
    const double k = kArcsecToRad;
    return HarmonicSeries(2.0549 * k, {{1, -2.2607 * k, -0.8042 * k},
                                       {2, 0.0953 * k, -1.6863 * k},
                                       {3, -0.2602 * k, 0.9975 * k},
                                       {4, 0.0083 * k, 0.0769 * k},
                                       {5, 0.0693 * k, -0.0006 * k}});
}

}  // namespace nf
