// What a session acquires: the part of a session's plan that the archive keeps with it (its
// `plan` column) and that the controllers run. Written once here, below the archive and the
// session layer, so both speak of the same type.
#pragma once

namespace nf {

/// `duration_s` is the acquisition time of the whole session: for a reversal both directions
/// together, each direction getting half of it (docs/design.md, conventions).
struct AcquisitionPlan {
    double duration_s = 0.0;       ///< acquisition time, both directions together for a reversal
    double sigmaTarget_rad = 0.0;  ///< > 0: stop early once the live sigma reaches it; 0: run the full duration
    double tableRate_rad_s = 0.0;  ///< |Omega|
    int direction = +1;            ///< first direction: +1 encoder-increasing, -1 the other way
    bool reversal = false;         ///< CW then CCW, combined
    bool wholeTurns = false;
    bool compensation = false;  ///< encoder compensation with the loaded calibration
    bool operator==(const AcquisitionPlan&) const = default;
};

}  // namespace nf
