// The emulator's GNSS port: a receiver at a fixed position on a pseudo-terminal, writing RMC
// then GGA once a simulated second (faster when the emulator's time is accelerated), with a
// fix or without one, and optionally garbage around each epoch (random bytes, a sentence with
// a bad checksum and one without, an over-long line), so that the receiver's refusals are
// exercised end to end. `northfinder-cli emulate --gnss-link PATH --position LAT,LON,H`.
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>

#include <random>

#include "devices/gnss/nmea.h"
#include "devices/pty/pty_endpoint.h"

namespace nf::devices {

struct GnssEmulatorOptions {
    QString link;  ///< symlink to create for the receiver's pty
    /// Position, heights, fix quality (None: no-fix sentences only), satellites, HDOP; the
    /// emulator sets the date and time.
    gnss::ReceiverReport receiver;
    bool garbage = false;    ///< garbage and refused sentences around every epoch
    double timeScale = 1.0;  ///< simulated seconds per wall-clock second
};

class GnssEmulator : public QObject {
    Q_OBJECT
public:
    explicit GnssEmulator(const GnssEmulatorOptions& options, QObject* parent = nullptr);
    ~GnssEmulator() override;

    /// Create the pty and its symlink and start writing. "" or an error naming the path.
    [[nodiscard]] QString start();
    void stop();
    QString ptyPath() const { return pty_.slavePath(); }

private:
    void epoch();
    QByteArray garbage();

    GnssEmulatorOptions options_;
    PtyEndpoint pty_;
    QTimer timer_;
    std::mt19937 random_{20261217};
};

}  // namespace nf::devices
