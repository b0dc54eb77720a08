// The gyro characterisation stored with the instrument profile (Tools ▸ Characterise gyro ▸
// Store in instrument profile): the fitted noise figures with their 95 % intervals, when and
// from which recording(s) they were measured. Kept in the settings under characterisation/...
// in the units a person reads (deg/sqrt(h), deg/h, deg/h/sqrt(s)); SI here.
#pragma once

#include <QDateTime>
#include <QString>

#include "core/allan_deviation.h"

namespace nf::op {

struct StoredCharacterisation {
    nf::AllanFit fit;         ///< ARW, bias instability, rate random walk (SI, with intervals)
    double duration_s = 0.0;  ///< of the recording(s)
    QDateTime date;           ///< when it was measured (UTC)
    QString sha256;           ///< of the recording(s), hex
};

/// "" or what is wrong, naming the field (an interval that does not hold its value, an ARW
/// without a positive upper bound, a checksum that is not 64 hex digits, no date).
[[nodiscard]] QString validate(const StoredCharacterisation& c);

}  // namespace nf::op
