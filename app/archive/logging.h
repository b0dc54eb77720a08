// The archive's logging category, "nf.archive" (warnings by default): opens, creations,
// migrations, SQL failures and session ownership, for a field engineer to trace with
// QT_LOGGING_RULES="nf.archive.debug=true" (docs/logging-archive.md).
#pragma once

#include <QLoggingCategory>

namespace nf::archive {

Q_DECLARE_LOGGING_CATEGORY(lcArchive)

}  // namespace nf::archive
