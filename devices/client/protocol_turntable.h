// The turntable driver for the controller protocol of docs/protocol.md §2, over any Link
// (a serial port, or the simulated controller). One command in flight at a time; a reply
// timeout is retried once, then reported; an unknown reply is reported, not ignored.
#pragma once

#include <QQueue>
#include <QTimer>

#include "devices/client/command_queue.h"
#include "devices/link/link.h"
#include "devices/protocol/turntable_line.h"
#include "devices/turntable.h"

namespace nf::devices {

class ProtocolTurntable : public Turntable {
    Q_OBJECT
public:
    /// Takes ownership of the link.
    explicit ProtocolTurntable(Link* link, QObject* parent = nullptr);

    void connectDevice() override;
    void disconnectDevice() override;
    bool isConnected() const override { return connected_; }
    QString identity() const override { return identity_; }
    void setRate(double rad_s) override;
    void setAcceleration(double rad_s2) override;
    void stop() override;
    void home() override;
    void moveTo(double rad) override;
    void queryStatus() override;
    TurntableStatus status() const override { return status_; }
    void setWatchdog(double seconds) override;

    /// Reply timeout (default 500 ms, docs/protocol.md).
    void setReplyTimeout(int ms) { commands_.setTimeout(ms); }
    Link* link() const { return link_; }

private:
    struct Command {
        protocol::TurntableCommand command;
        QByteArray text;
        int attempts = 0;
    };
    void enqueue(protocol::TurntableCommandKind kind, double value = 0.0);
    void onReadyRead();
    void onTimeout();
    void onLinkLost(const QString& reason);
    void handleLine(const QByteArray& line);
    void feedWatchdog();

    Link* link_;
    QTimer replyTimer_;
    QTimer keepAlive_;  // while the controller's watchdog is armed
    CommandQueue<Command> commands_;
    bool connected_ = false;
    bool connecting_ = false;
    protocol::LineSplitter lines_;
    QString identity_;
    TurntableStatus status_;
};

}  // namespace nf::devices
