// The GNSS receiver on a serial port speaking NMEA 0183: the position through Qt Positioning
// (QNmeaPositionInfoSource in real-time mode), the fix quality, satellites, HDOP and
// geoid separation from GGA, which Qt Positioning does not expose (QGeoPositionInfo has no
// fix quality nor satellite count, and drops field 11), so those fields are read by
// gnss::parseGga. Every line is framed and its checksum checked here first: only valid
// sentences reach Qt, and everything refused is counted (GnssCounters) and logged under
// nf.devices.gnss.
#pragma once

#include <QElapsedTimer>

#include <array>
#include <memory>

#include "devices/gnss/gnss_receiver.h"
#include "devices/link/link.h"

class QGeoPositionInfo;
class QNmeaPositionInfoSource;

namespace nf::devices {

class SentenceFeed;

class NmeaGnssReceiver : public GnssReceiver {
    Q_OBJECT
public:
    /// Reads NMEA from `link` (a SerialLink for a receiver; any Link in tests).
    explicit NmeaGnssReceiver(std::unique_ptr<Link> link, QObject* parent = nullptr);
    ~NmeaGnssReceiver() override;

    [[nodiscard]] bool open(QString* error) override;
    void close() override;
    bool isOpen() const override;
    GnssState state() const override;
    GnssCounters counters() const override { return counters_; }
    QString description() const override;

private:
    struct GgaRecord {
        gnss::GgaFields fields;
        long sequence = 0;
    };
    void onBytes();
    void onSentence(std::string_view line);
    void onGga(std::string_view line);
    void onPosition(const QGeoPositionInfo& info);
    void onFramingProblem(gnss::SentenceFramer::Problem problem, std::size_t bytes);
    void noteProblem(const QString& problem);

    std::unique_ptr<Link> link_;
    std::unique_ptr<SentenceFeed> feed_;
    std::unique_ptr<QNmeaPositionInfoSource> source_;
    gnss::SentenceFramer framer_;
    GnssState state_;
    GnssCounters counters_;
    // Qt Positioning merges the sentences of one epoch and emits its position a little later,
    // so the last few GGA are kept to pair a position with the fix quality of its epoch.
    std::array<GgaRecord, 8> recent_{};
    long ggaSequence_ = 0;
    long lastNoFixSequence_ = 0;
    QElapsedTimer fixClock_;
};

}  // namespace nf::devices
