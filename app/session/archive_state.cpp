#include "app/session/archive_state.h"

namespace nf::op {

archive::SessionState archiveStateOf(session::SessionState state) {
    switch (state) {
    case session::SessionState::Done: return archive::SessionState::Done;
    case session::SessionState::Aborted: return archive::SessionState::Aborted;
    default: return archive::SessionState::Failed;
    }
}

archive::SessionState archiveStateOf(session::CalibrationState state) {
    switch (state) {
    case session::CalibrationState::Done: return archive::SessionState::Done;
    case session::CalibrationState::Aborted: return archive::SessionState::Aborted;
    default: return archive::SessionState::Failed;
    }
}

}  // namespace nf::op
