#include "app/station/logging.h"

namespace nf::runs {

Q_LOGGING_CATEGORY(lcStation, "nf.station", QtWarningMsg)

}  // namespace nf::runs
