#include "app/archive/logging.h"

namespace nf::archive {

Q_LOGGING_CATEGORY(lcArchive, "nf.archive", QtWarningMsg)

}  // namespace nf::archive
