#include "devices/sim/turntable_responder.h"

#include <cmath>

namespace nf::devicesim {

TurntableResponder::TurntableResponder(TurntableModel& model, double timeScale)
    : model_(model), timeScale_(timeScale > 0.0 ? timeScale : 1.0) {}

TurntableResponder::Reply TurntableResponder::answer(std::string_view line) {
    Reply r;
    r.line = model_.handleLine(line);
    r.line += protocol::kReplyTerminator;
    r.delay = std::chrono::milliseconds(std::lround(model_.replyDelay() * 1000.0 / timeScale_));
    return r;
}

}  // namespace nf::devicesim
