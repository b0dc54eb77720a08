// The controller's end of a turntable link, whatever carries the bytes: the in-process
// simulated link and the emulator's pty both answer through one responder. Command lines are
// framed by the protocol's LineSplitter (capped: an over-long line gets its one ERR 2 and the
// next line is intact), each is answered by the model, and the reply is held back by the
// model's reply delay, or withheld entirely while the model is stalled. Plain C++: the
// transport supplies the timer that sends a reply after its delay.
#pragma once

#include <chrono>
#include <string>
#include <string_view>

#include "devices/protocol/turntable_line.h"
#include "devices/sim/turntable_model.h"

namespace nf::devicesim {

class TurntableResponder {
public:
    struct Reply {
        std::string line;                 ///< the reply with its "\r\n"
        std::chrono::milliseconds delay;  ///< wall-clock time to hold it back
    };

    /// timeScale: simulated seconds per wall-clock second (the reply delay is simulated time).
    TurntableResponder(TurntableModel& model, double timeScale);

    /// Bytes from the host, cut anywhere; send(Reply) is called once per line answered, in order.
    template <class Send>
    void receive(std::string_view bytes, Send&& send) {
        lines_.feed(bytes, [&](std::string_view line) {
            // A hung controller: the line is not even heard (its watchdog keeps counting).
            if (model_.stalled()) return;
            send(answer(line));
        });
    }
    /// Forget a partial line (the link was closed).
    void clear() { lines_.clear(); }
    /// Bytes of the incomplete line held (at most protocol::kMaxLineBytes + 1).
    std::size_t pending() const { return lines_.pending(); }

private:
    Reply answer(std::string_view line);

    TurntableModel& model_;
    double timeScale_;
    protocol::LineSplitter lines_;
};

}  // namespace nf::devicesim
