// The archive browser's date range: calendar days as the user picks them (in the local time
// zone), turned into the UTC bounds the database filters by. A day range includes both its
// days whole: from the first day's midnight up to, not including, the midnight after the last.
//
// Error convention: "" on success, otherwise a sentence in the UI language naming the problem;
// the filter is then left as it was.
#pragma once

#include <QDate>
#include <QString>
#include <QTimeZone>

#include "app/archive/session_query.h"

namespace nf::op {

struct DayRange {
    QDate first;  ///< invalid: no lower bound
    QDate last;   ///< invalid: no upper bound
};

/// Sets filter.fromUtc and filter.toUtc from the days of `range` in `zone`.
[[nodiscard]] QString setCreatedDays(const DayRange& range, const QTimeZone& zone, archive::SessionFilter& filter);

}  // namespace nf::op
