// One command in flight at a time, a reply timeout, one retry: the request discipline both
// protocol drivers share. `Command` carries at least `QByteArray text` and `int attempts`.
//
// Reply matching (opt-in, for a device whose every line gets exactly one reply, in order:
// the turntable, docs/protocol.md §2): a command that timed out and was sent again is owed two
// replies. The first to arrive answers it; the other is late, and the next command is held
// back until it has come (and been dropped) or two more timeouts have passed (the two replies
// come one timeout apart, as the two sends went). So a slow reply
// can never be matched to the next command and shift every later reply by one.
#pragma once

#include <QByteArray>
#include <QLoggingCategory>
#include <QObject>
#include <QQueue>
#include <QTimer>

#include "devices/link/link.h"

namespace nf::devices {

template <class Command>
class CommandQueue {
public:
    /// log: the driver's logging category; every line written goes to its debug output.
    using LogCategory = const QLoggingCategory& (*)();
    CommandQueue(Link* link, QTimer* replyTimer, LogCategory log) : link_(link), timer_(replyTimer), log_(log) {
        timer_->setSingleShot(true);
        drainTimer_.setSingleShot(true);
        QObject::connect(&drainTimer_, &QTimer::timeout, [this] { endDrain(); });
    }

    void setTimeout(int ms) { timeoutMs_ = ms; }
    int timeout() const { return timeoutMs_; }
    /// Count the replies owed per line written (see above); the caller then asks matchReply()
    /// for each reply line before complete().
    void setMatchReplies(bool on) { matchReplies_ = on; }

    /// Queue a command and send it if nothing is in flight.
    void enqueue(Command c) {
        c.attempts = 0;
        queue_.enqueue(std::move(c));
        if (!inFlight_) sendNext();
    }
    /// Drop the commands queued behind the one in flight (a STOP must not wait behind them).
    void dropQueued() {
        while (queue_.size() > (inFlight_ ? 1 : 0)) queue_.removeLast();
    }
    bool inFlight() const { return inFlight_ && !queue_.isEmpty(); }
    const Command& current() const { return queue_.head(); }

    enum class ReplyMatch { Current, Late, Unsolicited };
    /// What a reply line that just arrived answers: the command in flight, an earlier write
    /// whose command was already answered or given up (Late: drop it), or nothing at all.
    ReplyMatch matchReply() {
        if (owed_ == 0) return inFlight() ? ReplyMatch::Current : ReplyMatch::Unsolicited;
        --owed_;
        if (inFlight()) return ReplyMatch::Current;
        if (owed_ == 0) endDrain();
        return ReplyMatch::Late;
    }

    /// The reply to the command in flight arrived: take it off and send the next (after the
    /// replies still owed, when matching).
    Command complete() {
        timer_->stop();
        Command c = queue_.dequeue();
        inFlight_ = false;
        if (owed_ > 0) beginDrain();
        return c;
    }
    void sendNext() {
        if (draining_) return;  // endDrain() sends
        if (queue_.isEmpty()) {
            inFlight_ = false;
            return;
        }
        inFlight_ = true;
        Command& c = queue_.head();
        ++c.attempts;
        if (matchReplies_) ++owed_;
        if (c.attempts > 1) qCDebug(log_) << "sent again, after a timeout:" << c.text;
        else qCDebug(log_) << "sent" << c.text;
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
        if (owed_ > 0) beginDrain();
        return false;
    }
    /// Forget the queue; replies still owed are still waited for.
    void clear() {
        timer_->stop();
        queue_.clear();
        inFlight_ = false;
    }
    /// The link was closed or lost: nothing written before can be answered any more.
    void reset() {
        clear();
        owed_ = 0;
        draining_ = false;
        drainTimer_.stop();
    }

private:
    void beginDrain() {
        draining_ = true;
        drainTimer_.start(2 * timeoutMs_);
    }
    void endDrain() {
        drainTimer_.stop();
        owed_ = 0;  // not come in time: lost
        if (!draining_) return;
        draining_ = false;
        sendNext();
    }

    Link* link_;
    QTimer* timer_;
    LogCategory log_;
    QTimer drainTimer_;
    QQueue<Command> queue_;
    int owed_ = 0;  // replies still owed for lines written
    bool matchReplies_ = false;
    bool draining_ = false;
    bool inFlight_ = false;
    int timeoutMs_ = 500;
};

}  // namespace nf::devices
