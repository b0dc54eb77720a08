// A GNSS receiver as the application sees it: the fix quality, the satellites in use, HDOP and,
// only while there is a fix, the position. The NMEA receiver on a serial port is one
// implementation (nmea_gnss_receiver.h); tests and the GUI's tests use fakes behind the same
// interface.
#pragma once

#include <QObject>
#include <QString>

#include <functional>
#include <memory>
#include <optional>

#include "devices/gnss/nmea.h"

namespace nf::devices {

/// A position older than this is not used: the receiver has stopped reporting its fix.
inline constexpr double kMaxGnssFixAge_s = 5.0;

struct GnssPosition {
    double latitude_rad = 0.0;
    double longitude_rad = 0.0;
    std::optional<double> mslHeight_m;        ///< GGA field 9: above mean sea level (the geoid)
    std::optional<double> geoidSeparation_m;  ///< GGA field 11: ellipsoid minus geoid
    /// h = H + N when the receiver gives both.
    std::optional<double> ellipsoidalHeight_m() const {
        if (mslHeight_m && geoidSeparation_m) return *mslHeight_m + *geoidSeparation_m;
        return std::nullopt;
    }
};

struct GnssState {
    bool receiving = false;  ///< a valid GGA sentence has arrived since open()
    gnss::FixQuality quality = gnss::FixQuality::None;
    int satellites = -1;  ///< in use; -1: not reported
    std::optional<double> hdop;
    std::optional<double> differentialAge_s;  ///< age of the differential corrections (GGA field 13)
    std::optional<GnssPosition> position;     ///< the last position with a fix; cleared when the fix is lost
    std::optional<double> fixAge_s;           ///< seconds since that position arrived

    /// The position if it may be used now: a fix, no older than kMaxGnssFixAge_s.
    std::optional<GnssPosition> usablePosition() const {
        if (!position || !gnss::isFix(quality) || !fixAge_s || *fixAge_s > kMaxGnssFixAge_s) return std::nullopt;
        return position;
    }
};

/// What the receiver refused, so that a bad cable or baud rate shows.
struct GnssCounters {
    long sentences = 0;  ///< valid sentences of any type
    long gga = 0;        ///< valid GGA sentences
    long badChecksum = 0;
    long noChecksum = 0;
    long overlong = 0;
    long malformed = 0;     ///< framed and checked, but a field is unreadable
    long garbageBytes = 0;  ///< bytes outside any sentence, or in one cut short
    QString lastProblem;    ///< empty when there was none
    long problems() const { return badChecksum + noChecksum + overlong + malformed + (garbageBytes > 0 ? 1 : 0); }
};

class GnssReceiver : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;
    ~GnssReceiver() override = default;

    /// Open the port and start reading; false with *error set (naming the port) on failure.
    [[nodiscard]] virtual bool open(QString* error) = 0;
    virtual void close() = 0;
    virtual bool isOpen() const = 0;
    /// The state now (the fix age is computed at the call).
    virtual GnssState state() const = 0;
    virtual GnssCounters counters() const = 0;
    /// "NMEA /dev/ttyUSB0 @ 9600".
    virtual QString description() const = 0;

signals:
    /// The state or the counters changed.
    void updated();
    /// The port went away (unplugged, port error); the receiver is closed when this is emitted.
    void disconnected(const QString& reason);
};

/// How the GUI and the CLI get a receiver for a port and baud rate (tests pass fakes).
using GnssReceiverFactory = std::function<std::unique_ptr<GnssReceiver>(const QString& port, qint32 baud)>;

/// The NMEA receiver (nmea_gnss_receiver.h) on the serial port `port` ("/dev/ttyUSB0", or a
/// pty path) at `baud`: the factory of the GUI and the CLI.
std::unique_ptr<GnssReceiver> makeNmeaGnssReceiver(const QString& port, qint32 baud);

}  // namespace nf::devices
