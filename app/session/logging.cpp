#include "app/session/logging.h"

namespace nf::session {

Q_LOGGING_CATEGORY(lcSession, "nf.session", QtWarningMsg)
Q_LOGGING_CATEGORY(lcCalibration, "nf.calibration", QtWarningMsg)

}  // namespace nf::session
