// The acquisition-board driver for docs/protocol.md §1 over any Link: commands as lines,
// replies and samples as frames through the real incremental decoder, fed whatever chunks
// the link delivers. Detects a stalled stream and a vanished device.
#pragma once

#include <QQueue>
#include <QTimer>

#include <optional>
#include <vector>

#include "devices/acquisition.h"
#include "devices/client/command_queue.h"
#include "devices/link/link.h"
#include "devices/protocol/gyro_decoder.h"

namespace nf::devices {

class ProtocolAcquisition : public Acquisition {
    Q_OBJECT
public:
    /// Takes ownership of the link.
    explicit ProtocolAcquisition(Link* link, QObject* parent = nullptr);

    void connectDevice() override;
    void disconnectDevice() override;
    bool isConnected() const override { return connected_; }
    BoardInfo info() const override { return info_; }
    void startStreaming() override;
    void stopStreaming() override;
    bool isStreaming() const override { return streaming_; }
    LinkStatistics statistics() const override;
    std::vector<protocol::DecodedField> lastFrameFields() const override;

    /// Reply timeout (default 500 ms) and the silence that counts as a stall (default 500 ms).
    void setReplyTimeout(int ms) { commands_.setTimeout(ms); }
    void setStallTimeout(int ms) { stallTimer_.setInterval(ms); }
    Link* link() const { return link_; }

private:
    enum class Expect { Identity, Config, Ack };
    struct Command {
        QByteArray text;
        Expect expect;
        int attempts = 0;
    };
    void enqueue(const QByteArray& text, Expect expect);
    void complete(Expect got);
    void onReadyRead();
    void logChunk(const protocol::GyroDecoderStats& before) const;
    void onControl(const protocol::ControlFrame& frame);
    void onTimeout();
    void onStall();
    void onLinkLost(const QString& reason);

    Link* link_;
    protocol::GyroFrameDecoder decoder_;
    std::vector<Sample> samples_;
    std::optional<Sample> lastSample_;
    QTimer replyTimer_, stallTimer_;
    CommandQueue<Command> commands_;
    bool connected_ = false, connecting_ = false, streaming_ = false, stalled_ = false;
    bool haveIdentity_ = false, haveConfig_ = false;
    BoardInfo info_;
};

}  // namespace nf::devices
