// devices::GnssEmulator in process, read through its real pseudo-terminal: one epoch (RMC then
// GGA) per simulated second, so time-scale 20 gives about twenty a second, with consecutive
// UTC seconds; every sentence it writes passes the checksum, and --gnss-garbage adds exactly
// the refused kinds.
#include "devices/emulator/gnss_emulator.h"

#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QTemporaryDir>

#include "devices/link/serial_link.h"
#include "qt_wait.h"

namespace nf::devices {
namespace {

using test::waitFor;

struct Reader {
    std::vector<std::string> sentences;
    long garbageBytes = 0, overlong = 0;
    gnss::SentenceFramer framer{[this](std::string_view l) { sentences.emplace_back(l); },
                                [this](gnss::SentenceFramer::Problem p, std::size_t n) {
                                    if (p == gnss::SentenceFramer::Problem::Overlong) ++overlong;
                                    else garbageBytes += static_cast<long>(n);
                                }};
};

// The emulator on its pty, and a reader at the other end collecting what it writes.
struct Bench {
    GnssEmulator emulator;
    SerialLink link;
    Reader reader;
    explicit Bench(const GnssEmulatorOptions& o) : emulator(o), link(o.link, 9600) {
        EXPECT_EQ(emulator.start(), QString());
        QString error;
        EXPECT_TRUE(link.open(&error)) << error.toStdString();
        QObject::connect(&link, &Link::readyRead, [this] { reader.framer.feed(link.readAll().toStdString()); });
    }
};

GnssEmulatorOptions optionsIn(const QTemporaryDir& dir) {
    test::qtApp();
    GnssEmulatorOptions o;
    o.link = dir.filePath("gnss");
    o.timeScale = 20.0;
    return o;
}

std::vector<std::string> ggaOf(const std::vector<std::string>& sentences) {
    std::vector<std::string> out;
    for (const std::string& s : sentences)
        if (gnss::sentenceType(s) == "GGA" && gnss::checkSentence(s) == gnss::SentenceError::None) out.push_back(s);
    return out;
}

TEST(GnssEmulator, WritesOneEpochPerSimulatedSecondAtTheTimeScale) {
    QTemporaryDir dir;
    GnssEmulatorOptions o = optionsIn(dir);
    o.receiver.latitude_deg = 30.51;
    o.receiver.longitude_deg = 114.305;
    Bench bench(o);
    const Reader& r = bench.reader;
    QElapsedTimer wall;
    wall.start();
    waitFor([] { return false; }, 1000);
    const double seconds = static_cast<double>(wall.elapsed()) * 1e-3;
    const std::vector<std::string> gga = ggaOf(r.sentences);
    // 20 epochs per wall second; a loaded machine may fire the timer late, never early.
    EXPECT_LE(static_cast<double>(gga.size()), 20.0 * seconds + 2.0);
    EXPECT_GE(gga.size(), 8u);
    for (const std::string& s : r.sentences) EXPECT_EQ(gnss::checkSentence(s), gnss::SentenceError::None) << s;
    std::optional<int> last;
    for (const std::string& s : gga) {
        std::string e;
        const std::optional<gnss::GgaFields> f = gnss::parseGga(s, &e);
        ASSERT_TRUE(f) << e;
        EXPECT_EQ(f->quality, gnss::FixQuality::Gps);
        if (last) EXPECT_EQ((*f->utcMillisecond - *last + 86400000) % 86400000, 1000) << s;
        last = f->utcMillisecond;
    }
}

TEST(GnssEmulator, GarbageModeAddsOnlyWhatAReaderMustRefuse) {
    QTemporaryDir dir;
    GnssEmulatorOptions o = optionsIn(dir);
    o.receiver.quality = gnss::FixQuality::None;
    o.garbage = true;
    Bench bench(o);
    const Reader& r = bench.reader;
    ASSERT_TRUE(waitFor([&] { return r.overlong >= 3; }, 3000));
    long bad = 0, missing = 0;
    for (const std::string& s : r.sentences) {
        const gnss::SentenceError e = gnss::checkSentence(s);
        bad += e == gnss::SentenceError::BadChecksum;
        missing += e == gnss::SentenceError::NoChecksum;
        if (e != gnss::SentenceError::None) continue;
        std::string why;
        const std::optional<gnss::GgaFields> f = gnss::parseGga(s, &why);
        if (gnss::sentenceType(s) == "GGA") EXPECT_TRUE(f && !gnss::isFix(f->quality)) << s;  // all valid ones: no fix
    }
    EXPECT_GE(bad, 2);
    EXPECT_GE(missing, 2);
    EXPECT_GT(r.garbageBytes, 0);
}

}  // namespace
}  // namespace nf::devices
