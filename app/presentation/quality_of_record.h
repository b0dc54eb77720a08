// The quality checks of an archived result: the same judgement (op::qualityChecks, one home
// for the thresholds) applied to what the archive keeps of a session, for the reports.
#pragma once

#include <QList>

#include "app/archive/records.h"
#include "app/presentation/quality.h"
#include "app/report/report.h"

namespace nf::op {

/// The checks of `result` of `session`. The residual check uses the instrument profile's ARW
/// (the archive does not keep the noise the fit found).
QList<QaCheck> qualityChecks(const archive::SessionRecord& session, const archive::ResultRecord& result);

/// The checks as the report prints them.
QList<report::QaMark> qaMarks(const QList<QaCheck>& checks);

}  // namespace nf::op
