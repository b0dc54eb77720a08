// One command in flight at a time, a reply timeout, one retry: the request discipline both
// protocol drivers share. `Command` carries at least `QByteArray text` and `int attempts`.
#pragma once

#include <QByteArray>
#include <QQueue>
#include <QTimer>

#include "devices/link/link.h"

namespace nf::devices {

template <class Command>
class CommandQueue {
public:
    CommandQueue(Link* link, QTimer* replyTimer) : link_(link), timer_(replyTimer) { timer_->setSingleShot(true); }

    void setTimeout(int ms) { timeoutMs_ = ms; }
    int timeout() const { return timeoutMs_; }

    /// Queue a command and send it if nothing is in flight.
    void enqueue(Command c) {
        c.attempts = 0;
        queue_.enqueue(std::move(c));
        if (!inFlight_) sendNext();
    }
    bool inFlight() const { return inFlight_ && !queue_.isEmpty(); }
    const Command& current() const { return queue_.head(); }

    /// The reply to the command in flight arrived: take it off and send the next.
    Command complete() {
        timer_->stop();
        Command c = queue_.dequeue();
        inFlight_ = false;
        return c;
    }
    void sendNext() {
        if (queue_.isEmpty()) {
            inFlight_ = false;
            return;
        }
        inFlight_ = true;
        Command& c = queue_.head();
        ++c.attempts;
        link_->write(c.text + "\n");
        timer_->start(timeoutMs_);
    }
    /// On a timeout: resend once (true), or give up on everything queued (false; the
    /// command that timed out is returned in *failed).
    bool retry(Command* failed) {
        if (queue_.isEmpty()) return true;
        if (queue_.head().attempts < 2) {
            sendNext();
            return true;
        }
        if (failed) *failed = queue_.head();
        clear();
        return false;
    }
    void clear() {
        timer_->stop();
        queue_.clear();
        inFlight_ = false;
    }

private:
    Link* link_;
    QTimer* timer_;
    QQueue<Command> queue_;
    bool inFlight_ = false;
    int timeoutMs_ = 500;
};

}  // namespace nf::devices
