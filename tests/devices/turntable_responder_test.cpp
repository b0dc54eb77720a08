// The one responder behind the simulated turntable link and the emulator's pty: line framing
// with its cap, one reply per line in order, the reply delay in wall time, the stall.
#include "devices/sim/turntable_responder.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/constants.h"

namespace {

using nf::devicesim::TurntableModel;
using nf::devicesim::TurntableResponder;

struct Recorder {
    std::vector<TurntableResponder::Reply> replies;
    void operator()(const TurntableResponder::Reply& r) { replies.push_back(r); }
};

TEST(TurntableResponder, EveryLineGetsOneReplyInOrderWhateverTheCuts) {
    const std::string stream = "ID?\nRATE 10\r\n  STAT?\r\nFOO\n\nERR?\n";
    for (std::size_t chunk : {std::size_t{1}, std::size_t{2}, std::size_t{7}, stream.size()}) {
        TurntableModel model;
        TurntableResponder responder(model, 1.0);
        Recorder rec;
        for (std::size_t at = 0; at < stream.size(); at += chunk)
            responder.receive(std::string_view(stream).substr(at, chunk), std::ref(rec));
        ASSERT_EQ(rec.replies.size(), 6u) << chunk;
        EXPECT_EQ(rec.replies[0].line, "ID NF-TT-1 sn 0001 fw 1.0 sim\r\n");
        EXPECT_EQ(rec.replies[1].line, "OK\r\n");
        EXPECT_EQ(rec.replies[2].line, "STAT ACCEL 0.000 0.000 0\r\n");
        EXPECT_EQ(rec.replies[3].line, "ERR 1 unknown command: FOO\r\n");
        EXPECT_EQ(rec.replies[4].line, "ERR 1 unknown command: empty line\r\n");
        EXPECT_EQ(rec.replies[5].line, "ERR 1 unknown command: empty line\r\n");  // ERR? reports the last one
        EXPECT_DOUBLE_EQ(model.commandedRate(), 10.0 * nf::kDegToRad);
        EXPECT_EQ(responder.pending(), 0u);
    }
}

TEST(TurntableResponder, AnOverlongLineIsRefusedOnceAndTheNextLineIsServed) {
    TurntableModel model;
    TurntableResponder responder(model, 1.0);
    Recorder rec;
    // A megabyte with no line end: what is held stays at the cap.
    const std::string babble(1 << 20, 'A');
    for (std::size_t at = 0; at < babble.size(); at += 4096) {
        responder.receive(std::string_view(babble).substr(at, 4096), std::ref(rec));
        ASSERT_LE(responder.pending(), nf::protocol::kMaxLineBytes + 1);
    }
    EXPECT_TRUE(rec.replies.empty());  // no reply before the line has ended
    responder.receive("\nRATE 5\n", std::ref(rec));
    ASSERT_EQ(rec.replies.size(), 2u);
    EXPECT_EQ(rec.replies[0].line, "ERR 2 bad argument: line longer than 256 bytes\r\n");
    EXPECT_EQ(rec.replies[1].line, "OK\r\n");
    EXPECT_DOUBLE_EQ(model.commandedRate(), 5.0 * nf::kDegToRad);
    // The longest line that is allowed is still served.
    responder.receive("STAT?" + std::string(251, ' ') + "\r\n", std::ref(rec));
    ASSERT_EQ(rec.replies.size(), 3u);
    EXPECT_EQ(rec.replies[2].line.rfind("STAT ", 0), 0u);
}

TEST(TurntableResponder, TheReplyDelayIsSimulatedTimeScaledToTheWallClock) {
    TurntableModel model;
    model.setReplyDelay(0.7);
    Recorder rec;
    TurntableResponder realTime(model, 1.0);
    realTime.receive("STAT?\n", std::ref(rec));
    TurntableResponder accelerated(model, 10.0);
    accelerated.receive("STAT?\n", std::ref(rec));
    ASSERT_EQ(rec.replies.size(), 2u);
    EXPECT_EQ(rec.replies[0].delay.count(), 700);
    EXPECT_EQ(rec.replies[1].delay.count(), 70);
}

TEST(TurntableResponder, AStalledControllerNeitherHearsNorAnswers) {
    TurntableModel model;
    TurntableResponder responder(model, 1.0);
    Recorder rec;
    model.setStalled(true);
    responder.receive("RATE 10\nSTAT?\n", std::ref(rec));
    EXPECT_TRUE(rec.replies.empty());
    EXPECT_EQ(model.commandedRate(), 0.0);  // the command was not heard, so not executed
    model.setStalled(false);
    responder.receive("RATE 10\n", std::ref(rec));
    ASSERT_EQ(rec.replies.size(), 1u);
    EXPECT_EQ(rec.replies[0].line, "OK\r\n");
}

TEST(TurntableResponder, ClearForgetsAPartialLine) {
    TurntableModel model;
    TurntableResponder responder(model, 1.0);
    Recorder rec;
    responder.receive("RATE 1", std::ref(rec));
    EXPECT_EQ(responder.pending(), 6u);
    responder.clear();  // the link closed mid-line
    responder.receive("STAT?\n", std::ref(rec));
    ASSERT_EQ(rec.replies.size(), 1u);
    EXPECT_EQ(rec.replies[0].line, "STAT IDLE 0.000 0.000 0\r\n");
}

}  // namespace
