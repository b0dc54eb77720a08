// The protocol drivers against a scripted link: what they send, and how they take odd,
// late, missing and unknown replies.
#include <gtest/gtest.h>

#include <QTimer>

#include <functional>

#include "core/constants.h"
#include "devices/client/protocol_acquisition.h"
#include "devices/client/protocol_turntable.h"
#include "devices/protocol/gyro_frame.h"
#include "qt_wait.h"

namespace nf::devices {
namespace {

using test::waitFor;

// A link whose device is a function from each written chunk to the reply bytes.
class ScriptedLink : public Link {
public:
    std::function<QByteArray(const QByteArray&)> device;
    QList<QByteArray> written;
    bool open(QString*) override { return open_ = true; }
    void close() override { open_ = false; }
    bool isOpen() const override { return open_; }
    void write(const QByteArray& bytes) override {
        written << bytes;
        const QByteArray reply = device ? device(bytes) : QByteArray();
        if (!reply.isEmpty()) QTimer::singleShot(0, this, [this, reply] { push(reply); });
    }
    QByteArray readAll() override {
        QByteArray out;
        out.swap(rx_);
        return out;
    }
    QString description() const override { return "scripted"; }
    void push(const QByteArray& bytes) {
        rx_ += bytes;
        emit readyRead();
    }
    void vanish() {
        open_ = false;
        emit disconnected("device disconnected (test)");
    }

private:
    QByteArray rx_;
    bool open_ = false;
};

struct TurntableRig {
    ScriptedLink* link = new ScriptedLink;
    ProtocolTurntable turntable{link};
    QStringList errors, completed;
    TurntableRig() {
        test::qtApp();
        turntable.setReplyTimeout(100);
        QObject::connect(&turntable, &Turntable::errorOccurred, [this](const QString& m) { errors << m; });
        QObject::connect(&turntable, &Turntable::commandCompleted, [this](const QString& c) { completed << c; });
    }
};

TEST(ProtocolTurntable, SendsCommandsInOrderAndParsesStatus) {
    TurntableRig r;
    r.link->device = [](const QByteArray& b) -> QByteArray {
        if (b == "ID?\n") return "ID TT-9 sn 7\r\n";
        if (b.startsWith("STAT?")) return "STAT RUN -10.000 123.456 0\r\n";
        return "OK\r\n";
    };
    r.turntable.connectDevice();
    ASSERT_TRUE(waitFor([&] { return r.turntable.isConnected(); }, 1000));
    EXPECT_EQ(r.turntable.identity(), "TT-9 sn 7");
    r.turntable.setAcceleration(20.0 * kDegToRad);
    r.turntable.setRate(-10.0 * kDegToRad);
    r.turntable.queryStatus();
    ASSERT_TRUE(waitFor([&] { return r.completed.size() == 4; }, 1000)) << r.errors.join("; ").toStdString();
    EXPECT_TRUE(r.link->written[1].startsWith("ACC 20"));
    EXPECT_TRUE(r.link->written[2].startsWith("RATE -10"));
    EXPECT_EQ(r.turntable.status().state, TurntableStatus::State::Running);
    EXPECT_NEAR(r.turntable.status().rate_rad_s, -10.0 * kDegToRad, 1e-12);
    EXPECT_NEAR(r.turntable.status().angle_rad, 123.456 * kDegToRad, 1e-12);
    EXPECT_TRUE(r.errors.isEmpty());
}

TEST(ProtocolTurntable, UnknownReplyIsReportedNotIgnored) {
    TurntableRig r;
    r.link->device = [](const QByteArray& b) -> QByteArray { return b == "ID?\n" ? "ID x\r\n" : "WHAT?\r\n"; };
    r.turntable.connectDevice();
    ASSERT_TRUE(waitFor([&] { return r.turntable.isConnected(); }, 1000));
    r.turntable.stop();
    ASSERT_TRUE(waitFor([&] { return !r.errors.isEmpty(); }, 1000));
    EXPECT_TRUE(r.errors.first().contains("unknown reply")) << r.errors.first().toStdString();
    EXPECT_TRUE(r.errors.first().contains("WHAT")) << r.errors.first().toStdString();
}

// One line framing with a cap (LineSplitter): an over-long reply, however it is cut, is one
// unknown reply to the command it answers, and the next reply answers the next command. (The
// driver's own buffer used to drop the first 256 bytes and take the tail for another reply.)
TEST(ProtocolTurntable, OverlongReplyIsOneUnknownReplyAndTheNextReplyMatches) {
    TurntableRig r;
    r.link->device = [](const QByteArray& b) -> QByteArray {
        if (b == "ID?\n") return "ID x\r\n";
        if (b == "STAT?\n") return "STAT IDLE 0.000 1.000 0\r\n";
        return {};  // STOP: answered by hand below
    };
    r.turntable.connectDevice();
    ASSERT_TRUE(waitFor([&] { return r.turntable.isConnected(); }, 1000));
    r.turntable.stop();
    ASSERT_TRUE(waitFor([&] { return r.link->written.contains("STOP\n"); }, 1000));
    const QByteArray babble = QByteArray(1000, 'K') + "\r\n";
    for (qsizetype at = 0; at < babble.size(); at += 100) r.link->push(babble.mid(at, 100));
    r.turntable.queryStatus();
    ASSERT_TRUE(waitFor([&] { return r.completed.contains("STAT?"); }, 1000)) << r.errors.join("; ").toStdString();
    ASSERT_EQ(r.errors.size(), 1) << r.errors.join("; ").toStdString();
    EXPECT_TRUE(r.errors[0].contains("unknown reply to 'STOP'")) << r.errors[0].toStdString();
    EXPECT_TRUE(r.errors[0].contains("longer than 256 bytes")) << r.errors[0].toStdString();
    EXPECT_NEAR(r.turntable.status().angle_rad, 1.0 * kDegToRad, 1e-12);
}

TEST(ProtocolTurntable, TimeoutIsRetriedOnceThenReported) {
    TurntableRig r;
    r.link->device = [](const QByteArray& b) -> QByteArray { return b == "ID?\n" ? "ID x\r\n" : QByteArray(); };
    r.turntable.connectDevice();
    ASSERT_TRUE(waitFor([&] { return r.turntable.isConnected(); }, 1000));
    r.turntable.home();
    ASSERT_TRUE(waitFor([&] { return !r.errors.isEmpty(); }, 1000));
    EXPECT_TRUE(r.errors.first().contains("not answering"));
    EXPECT_EQ(r.link->written.count("HOME\n"), 2);  // sent, then retried once
    // The driver is not stuck: the next command goes out.
    r.link->device = [](const QByteArray&) -> QByteArray { return "OK\r\n"; };
    r.turntable.stop();
    ASSERT_TRUE(waitFor([&] { return r.completed.contains("STOP"); }, 1000));
}

TEST(ProtocolTurntable, RefusalAndUnsolicitedAndLostLink) {
    TurntableRig r;
    r.link->device = [](const QByteArray& b) -> QByteArray {
        return b == "ID?\n" ? "ID x\r\n" : "ERR 3 not allowed in this state: coasting down\r\n";
    };
    r.turntable.connectDevice();
    ASSERT_TRUE(waitFor([&] { return r.turntable.isConnected(); }, 1000));
    r.turntable.stop();
    ASSERT_TRUE(waitFor([&] { return !r.errors.isEmpty(); }, 1000));
    EXPECT_TRUE(r.errors.last().contains("refused 'STOP': error 3")) << r.errors.last().toStdString();
    r.link->push("OK\r\n");  // nobody asked
    ASSERT_TRUE(waitFor([&] { return r.errors.size() == 2; }, 1000));
    EXPECT_TRUE(r.errors.last().contains("unsolicited"));
    bool gone = false;
    QObject::connect(&r.turntable, &Turntable::disconnected, [&](const QString&) { gone = true; });
    r.link->vanish();
    EXPECT_TRUE(gone);
    EXPECT_FALSE(r.turntable.isConnected());
}

// A controller that answers every line correctly but later than the driver's timeout (as
// with a 700 ms delay against the 500 ms timeout): every command is sent twice, the first
// reply answers it, the second is recognised as late and dropped, and nothing shifts.
TEST(ProtocolTurntable, ReplyAfterItsTimeoutIsDroppedNotMatchedToTheNextCommand) {
    TurntableRig r;
    QStringList late;
    QObject::connect(&r.turntable, &Turntable::lateReplyDropped, [&](const QString& l) { late << l; });
    r.link->device = [&r](const QByteArray& b) -> QByteArray {
        QByteArray reply = "OK\r\n";
        if (b == "ID?\n") reply = "ID slow\r\n";
        if (b == "STAT?\n") reply = "STAT RUN 10.000 1.000 0\r\n";
        QTimer::singleShot(140, r.link, [&r, reply] { r.link->push(reply); });  // timeout: 100 ms
        return {};
    };
    r.turntable.connectDevice();
    r.turntable.setAcceleration(20.0 * kDegToRad);
    r.turntable.setRate(10.0 * kDegToRad);
    r.turntable.queryStatus();
    r.turntable.home();
    r.turntable.queryStatus();
    ASSERT_TRUE(waitFor([&] { return r.completed.size() == 6 || !r.errors.isEmpty(); }, 5000));
    EXPECT_TRUE(r.errors.isEmpty()) << r.errors.join("; ").toStdString();
    EXPECT_EQ(r.completed, (QStringList{"ID?", "ACC 20.000", "RATE 10.000", "STAT?", "HOME", "STAT?"}));
    EXPECT_TRUE(r.turntable.isConnected());
    ASSERT_TRUE(waitFor([&] { return late.size() == 6; }, 1000)) << late.join("; ").toStdString();
    EXPECT_EQ(late[1], "OK");
}

TEST(ProtocolTurntable, StopGoesNextNotBehindTheQueuedCommands) {
    TurntableRig r;
    r.link->device = [&r](const QByteArray& b) -> QByteArray {
        if (b == "ID?\n") return "ID x\r\n";
        QTimer::singleShot(30, r.link, [&r] { r.link->push("OK\r\n"); });
        return {};
    };
    r.turntable.connectDevice();
    ASSERT_TRUE(waitFor([&] { return r.turntable.isConnected(); }, 1000));
    r.turntable.setRate(10.0 * kDegToRad);  // in flight
    r.turntable.home();
    r.turntable.moveTo(1.0);
    r.turntable.stop();
    ASSERT_TRUE(waitFor([&] { return r.completed.contains("STOP"); }, 1000));
    EXPECT_EQ(r.link->written, (QList<QByteArray>{"ID?\n", "RATE 10.000\n", "STOP\n"}));
}

TEST(ProtocolTurntable, ArmedWatchdogIsFedWhileTheLinkIsQuiet) {
    TurntableRig r;
    r.link->device = [](const QByteArray& b) -> QByteArray {
        if (b == "ID?\n") return "ID x\r\n";
        if (b == "STAT?\n") return "STAT IDLE 0.000 0.000 0\r\n";
        return "OK\r\n";
    };
    r.turntable.connectDevice();
    ASSERT_TRUE(waitFor([&] { return r.turntable.isConnected(); }, 1000));
    r.turntable.setWatchdog(0.2);
    waitFor([] { return false; }, 400);
    ASSERT_GE(r.link->written.size(), 2);
    EXPECT_EQ(r.link->written[1], "WDOG 0.200\n");
    // A line at least every 50 ms (a quarter of the watchdog time), none missed by a loaded
    // machine by more than the watchdog time itself.
    EXPECT_GE(r.link->written.count("STAT?\n"), 3);
    r.turntable.setWatchdog(0);
    ASSERT_TRUE(waitFor([&] { return r.link->written.last() == "WDOG 0.000\n"; }, 500));
    const qsizetype before = r.link->written.size();
    waitFor([] { return false; }, 200);
    EXPECT_EQ(r.link->written.size(), before);  // disarmed: quiet
}

TEST(ProtocolAcquisition, ConnectsStreamsAndDecodesWhateverTheChunking) {
    test::qtApp();
    auto* link = new ScriptedLink;
    ProtocolAcquisition board(link);
    QStringList errors;
    QVector<Sample> samples;
    QObject::connect(&board, &Acquisition::errorOccurred, [&](const QString& m) { errors << m; });
    QObject::connect(&board, &Acquisition::samplesReceived, [&](const QVector<Sample>& v) { samples += v; });
    link->device = [](const QByteArray& b) -> QByteArray {
        std::vector<std::uint8_t> out;
        if (b == "ID?\n") protocol::appendIdentityFrame(out, "ACQ-7");
        if (b == "CONFIG?\n") protocol::appendConfigFrame(out, {1u << 20, 0.5, 2000.0});
        if (b == "START\n" || b == "STOP\n") protocol::appendAckFrame(out, b.trimmed().toStdString());
        return QByteArray(reinterpret_cast<const char*>(out.data()), static_cast<qsizetype>(out.size()));
    };
    board.connectDevice();
    ASSERT_TRUE(waitFor([&] { return board.isConnected(); }, 1000)) << errors.join("; ").toStdString();
    EXPECT_EQ(board.info().identity, "ACQ-7");
    EXPECT_EQ(board.info().countsPerTurn, 1u << 20);
    EXPECT_NEAR(board.info().sampleRate_hz, 2000.0, 0);
    board.startStreaming();
    ASSERT_TRUE(waitFor([&] { return board.isStreaming(); }, 1000));
    std::vector<std::uint8_t> stream;
    for (std::uint32_t i = 0; i < 500; ++i) {
        Sample s;
        s.sequence = 0xFFFFFF00u + i;  // the sequence counter wraps on the way
        s.time_us = i * 500;
        s.gyro_count = i * 7;
        s.encoder_count = i * 100;
        protocol::appendSampleFrame(stream, s);
    }
    // Odd chunk sizes, as a USB adapter delivers them.
    for (std::size_t at = 0; at < stream.size();) {
        const std::size_t n = std::min<std::size_t>(stream.size() - at, 1 + (at * 7919) % 97);
        link->push(QByteArray(reinterpret_cast<const char*>(stream.data() + at), static_cast<qsizetype>(n)));
        at += n;
    }
    ASSERT_TRUE(waitFor([&] { return samples.size() == 500; }, 1000));
    for (int i = 0; i < 500; ++i) ASSERT_EQ(samples[i].gyro_count, static_cast<std::uint32_t>(i) * 7);
    EXPECT_EQ(board.statistics().frames, 500u);
    EXPECT_EQ(board.statistics().lostFrames, 0u);
    EXPECT_TRUE(errors.isEmpty()) << errors.join("; ").toStdString();
    board.stopStreaming();
    ASSERT_TRUE(waitFor([&] { return !board.isStreaming(); }, 1000));
}

TEST(ProtocolAcquisition, BoardErrorAndSilenceAreReported) {
    test::qtApp();
    auto* link = new ScriptedLink;
    ProtocolAcquisition board(link);
    board.setReplyTimeout(100);
    QStringList errors;
    QObject::connect(&board, &Acquisition::errorOccurred, [&](const QString& m) { errors << m; });
    link->device = [](const QByteArray& b) -> QByteArray {
        std::vector<std::uint8_t> out;
        if (b == "ID?\n") protocol::appendErrorFrame(out, 4, "laser current low");
        return QByteArray(reinterpret_cast<const char*>(out.data()), static_cast<qsizetype>(out.size()));
    };
    board.connectDevice();
    ASSERT_TRUE(waitFor([&] { return errors.size() >= 2; }, 1000));
    EXPECT_TRUE(errors[0].contains("refused 'ID?': error 4 laser current low")) << errors[0].toStdString();
    EXPECT_TRUE(errors[1].contains("not answering")) << errors[1].toStdString();  // CONFIG? got nothing
    EXPECT_FALSE(board.isConnected());
}

}  // namespace
}  // namespace nf::devices
