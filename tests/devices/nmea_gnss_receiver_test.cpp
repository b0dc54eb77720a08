// devices::NmeaGnssReceiver over an in-memory link: a position only with a fix, lost with it,
// and every refused byte counted. Expected positions are worked from the sentences' ddmm.mmmm
// fields by hand (degrees + minutes / 60), not by the emulator's formatter.
#include "devices/gnss/nmea_gnss_receiver.h"

#include <gtest/gtest.h>

#include "core/units.h"
#include "qt_wait.h"

namespace nf::devices {
namespace {

using test::waitFor;

// The receiver's side of a cable: what a test pushes arrives as if from the port.
class CableLink : public Link {
public:
    bool open(QString*) override { return open_ = true; }
    void close() override { open_ = false; }
    bool isOpen() const override { return open_; }
    void write(const QByteArray&) override {}
    QByteArray readAll() override { return std::exchange(pending_, {}); }
    QString description() const override { return "cable"; }
    void arrive(const QByteArray& bytes) {
        pending_ += bytes;
        emit readyRead();
    }
    void unplug() {
        open_ = false;
        emit disconnected("unplugged (test)");
    }

private:
    bool open_ = false;
    QByteArray pending_;
};

QByteArray sentence(const std::string& body) { return QByteArray::fromStdString(gnss::withChecksum(body)) + "\r\n"; }

// One epoch as a receiver writes it: RMC (the date) then GGA.
QByteArray epoch(const char* time, const char* gga) {
    return sentence(std::string("GPRMC,") + time + ",A,3030.600000,N,11418.300000,E,0.0,0.0,171226,,,A") +
           sentence(std::string("GPGGA,") + time + gga);
}

constexpr const char* kFix = ",3030.600000,N,11418.300000,E,1,09,0.9,23.500,M,-11.2,M,,";
constexpr const char* kNoFix = ",,,,,0,02,,,M,,M,,";
const double kLatitude_deg = 30.0 + 30.6 / 60.0;    // 30°30.6' = 30.51°
const double kLongitude_deg = 114.0 + 18.3 / 60.0;  // 114°18.3' = 114.305°

struct Fixture {
    CableLink* cable = new CableLink;
    NmeaGnssReceiver receiver{std::unique_ptr<Link>(cable)};
    Fixture() {
        test::qtApp();
        QString error;
        EXPECT_TRUE(receiver.open(&error)) << error.toStdString();
    }
    bool waitForPosition(int ms = 2000) {
        return waitFor([&] { return receiver.state().usablePosition().has_value(); }, ms);
    }
};

TEST(NmeaGnssReceiver, AFixGivesThePositionQualitySatellitesHdopAndHeights) {
    Fixture f;
    f.cable->arrive(epoch("120000.00", kFix));
    ASSERT_TRUE(f.waitForPosition());
    const GnssState s = f.receiver.state();
    const GnssPosition p = *s.usablePosition();
    EXPECT_NEAR(units::radToDeg(p.latitude_rad), kLatitude_deg, 1e-9);
    EXPECT_NEAR(units::radToDeg(p.longitude_rad), kLongitude_deg, 1e-9);
    EXPECT_DOUBLE_EQ(*p.mslHeight_m, 23.5);
    EXPECT_DOUBLE_EQ(*p.geoidSeparation_m, -11.2);
    EXPECT_NEAR(*p.ellipsoidalHeight_m(), 12.3, 1e-12);  // h = H + N
    EXPECT_EQ(s.quality, gnss::FixQuality::Gps);
    EXPECT_EQ(s.satellites, 9);
    EXPECT_DOUBLE_EQ(*s.hdop, 0.9);
    EXPECT_LT(*s.fixAge_s, 2.0);
    EXPECT_EQ(f.receiver.counters().gga, 1);
    EXPECT_EQ(f.receiver.counters().problems(), 0);
}

TEST(NmeaGnssReceiver, NoFixSentencesGiveNoPositionEvenWhenRmcClaimsOne) {
    Fixture f;
    // RMC says 'A' (valid) but GGA's quality is 0: the GGA decides.
    for (const char* t : {"120000.00", "120001.00", "120002.00"}) f.cable->arrive(epoch(t, kNoFix));
    EXPECT_FALSE(f.waitForPosition(300));
    const GnssState s = f.receiver.state();
    EXPECT_TRUE(s.receiving);
    EXPECT_EQ(s.quality, gnss::FixQuality::None);
    EXPECT_EQ(s.satellites, 2);
    EXPECT_FALSE(s.position);
}

TEST(NmeaGnssReceiver, TheFixIsLostWithTheFirstNoFixEpoch) {
    Fixture f;
    f.cable->arrive(epoch("120000.00", kFix));
    ASSERT_TRUE(f.waitForPosition());
    f.cable->arrive(epoch("120001.00", kNoFix));
    EXPECT_FALSE(f.receiver.state().position);
    // and the late push of the fix epoch (Qt holds an epoch a few ms) does not bring it back
    EXPECT_FALSE(f.waitForPosition(300));
}

TEST(NmeaGnssReceiver, DeadReckoningIsNotAFix) {
    Fixture f;
    f.cable->arrive(epoch("120000.00", ",3030.600000,N,11418.300000,E,6,00,,23.5,M,,M,,"));
    EXPECT_FALSE(f.waitForPosition(300));
    EXPECT_EQ(f.receiver.state().quality, gnss::FixQuality::Estimated);
}

TEST(NmeaGnssReceiver, GarbageBadChecksumsAndOverlongLinesAreCountedAndNeverBelieved) {
    Fixture f;
    QByteArray bad = sentence("GPGGA,120000.00,3130.600000,N,11418.300000,E,1,09,0.9,23.5,M,,M,,");
    bad[bad.size() - 3] = bad[bad.size() - 3] == '0' ? '1' : '0';  // a wrong checksum digit
    QByteArray noChecksum = "$GPGGA,120000.00,3130.600000,N,11418.300000,E,1,09,0.9,23.5,M,,M,,\r\n";
    f.cable->arrive("\x01\xff garbage \r\n" + bad + noChecksum + "$GPGGA," + QByteArray(300, '7') + "\r\n");
    EXPECT_FALSE(f.waitForPosition(300));
    GnssCounters c = f.receiver.counters();
    EXPECT_EQ(c.badChecksum, 1);
    EXPECT_EQ(c.noChecksum, 1);
    EXPECT_EQ(c.overlong, 1);
    EXPECT_EQ(c.garbageBytes, 11);
    EXPECT_EQ(c.gga, 0);
    EXPECT_FALSE(c.lastProblem.isEmpty());
    // the stream is still read: a good epoch after all that gives the true position
    f.cable->arrive(epoch("120001.00", kFix));
    ASSERT_TRUE(f.waitForPosition());
    EXPECT_NEAR(units::radToDeg(f.receiver.state().position->latitude_rad), kLatitude_deg, 1e-9);
}

TEST(NmeaGnssReceiver, AMalformedGgaIsCountedWithItsField) {
    Fixture f;
    f.cable->arrive(epoch("120000.00", ",3030.600000,N,11418.300000,E,1,x9,0.9,23.5,M,,M,,"));
    EXPECT_FALSE(f.waitForPosition(300));
    EXPECT_EQ(f.receiver.counters().malformed, 1);
    EXPECT_TRUE(f.receiver.counters().lastProblem.contains("satellites"))
        << f.receiver.counters().lastProblem.toStdString();
}

TEST(NmeaGnssReceiver, UnpluggingClosesTheReceiverAndSaysWhy) {
    Fixture f;
    QString reason;
    QObject::connect(&f.receiver, &GnssReceiver::disconnected, [&](const QString& r) { reason = r; });
    f.cable->unplug();
    EXPECT_EQ(reason, "unplugged (test)");
    EXPECT_FALSE(f.receiver.isOpen());
}

TEST(GnssState, AStaleOrNoFixPositionIsNotUsable) {
    GnssState s;
    s.quality = gnss::FixQuality::RtkFixed;
    s.position = GnssPosition{};
    s.fixAge_s = 1.0;
    EXPECT_TRUE(s.usablePosition());
    s.fixAge_s = kMaxGnssFixAge_s + 0.1;
    EXPECT_FALSE(s.usablePosition());
    s.fixAge_s = 1.0;
    s.quality = gnss::FixQuality::None;
    EXPECT_FALSE(s.usablePosition());
}

}  // namespace
}  // namespace nf::devices
