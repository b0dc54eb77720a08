// An acquisition board that is not ours, described by a frame profile: samples through the
// profile-driven decoder over any Link, the board constants from the profile (such a board
// has no config frame), the profile's start and stop lines as the only commands. Detects a
// stalled stream and a vanished device like the built-in driver.
#pragma once

#include <QTimer>

#include <vector>

#include "devices/acquisition.h"
#include "devices/gyro_profile.h"
#include "devices/link/link.h"
#include "devices/protocol/profile_decoder.h"

namespace nf::devices {

class ProfileAcquisition : public Acquisition {
    Q_OBJECT
public:
    /// Takes ownership of the link.
    ProfileAcquisition(Link* link, GyroProfile profile, QObject* parent = nullptr);

    void connectDevice() override;
    void disconnectDevice() override;
    bool isConnected() const override { return connected_; }
    BoardInfo info() const override { return info_; }
    void startStreaming() override;
    void stopStreaming() override;
    bool isStreaming() const override { return streaming_; }
    LinkStatistics statistics() const override;
    std::vector<protocol::DecodedField> lastFrameFields() const override { return decoder_.lastFrameFields(); }

    void setStallTimeout(int ms) { stallTimer_.setInterval(ms); }
    const GyroProfile& profile() const { return profile_; }

private:
    void onReadyRead();
    void onStall();
    void onLinkLost(const QString& reason);
    void sendLine(const std::string& line);

    Link* link_;
    GyroProfile profile_;
    protocol::ProfileFrameDecoder decoder_;
    std::vector<Sample> samples_;
    QTimer stallTimer_;
    bool connected_ = false, streaming_ = false, stalled_ = false;
    BoardInfo info_;
};

}  // namespace nf::devices
