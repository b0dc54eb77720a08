// The simulated acquisition board: answers the command lines of docs/protocol.md §1.2 and,
// while streaming, turns the core simulator's samples into real encoded frames, with fault
// knobs. Qt-free, so the in-process simulated backend and the pty emulator share it.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/random.h"
#include "core/simulator.h"
#include "devices/protocol/frame_profile.h"
#include "devices/protocol/gyro_frame.h"
#include "devices/protocol/profile_encoder.h"
#include "devices/protocol/turntable_line.h"

namespace nf::devicesim {

struct BoardFaults {
    double dropFraction = 0.0;     ///< frames silently not sent (sequence gaps)
    double corruptFraction = 0.0;  ///< frames sent with one byte flipped (CRC errors)
    double garbageFraction = 0.0;  ///< chance per frame of a burst of random bytes before it
    bool stalled = false;          ///< produce nothing at all (a hung board)
    /// Frames sent with a wrong gyro counter and a valid CRC (a board fault the link cannot
    /// see): each frame's counter is replaced by 0x80000000 with this probability.
    double gyroSpikeFraction = 0.0;
};

class BoardEngine {
public:
    /// `motion` drives the table (not owned); config supplies site, instrument, gyro errors.
    BoardEngine(const SimulationConfig& config, TableMotion* motion, std::string identity);

    /// Bytes from the host (command lines, possibly split anywhere); replies are appended
    /// (none while faults().stalled: the commands still take effect).
    void receive(std::span<const std::uint8_t> bytes, std::vector<std::uint8_t>& out);
    /// Advance simulated time; while streaming the table moves through the simulator and the
    /// frames due are appended. Returns false when not streaming (the caller moves the table).
    bool advance(double dt, std::vector<std::uint8_t>& out);

    /// Become a board of another kind: frames as `profile` describes, the profile's start and
    /// stop lines the only commands (nothing is answered), streaming at once when it has no
    /// start command. The simulated instrument follows the profile's board constants.
    void setFrameProfile(const protocol::FrameProfile& profile);

    bool streaming() const { return streaming_; }
    BoardFaults& faults() { return faults_; }
    const SimulationConfig& config() const { return config_; }
    /// The site of the streams started from now on (the simulated instrument follows the
    /// operator's site: its gyro sees that latitude's Earth rate).
    void setSite(const Site& site) { config_.site = site; }
    std::uint64_t framesSent() const { return framesSent_; }
    std::uint64_t framesDropped() const { return framesDropped_; }

private:
    void handleCommand(const std::string& line, std::vector<std::uint8_t>& out);
    void handleProfileCommand(const std::string& line);
    void startStream();
    void emitSample(const Sample& s, std::vector<std::uint8_t>& out);

    SimulationConfig config_;
    TableMotion* motion_;
    std::string identity_;
    std::unique_ptr<Simulator> simulator_;
    Random faultRng_;
    BoardFaults faults_;
    protocol::LineSplitter lines_;
    bool streaming_ = false;
    double time_ = 0.0;            // board clock, s
    double streamStart_ = 0.0;     // board clock at START
    std::uint64_t generated_ = 0;  // samples generated since START
    std::uint32_t nextSequence_ = 0;
    std::uint32_t gyroCount_ = 0;
    std::vector<Sample> chunk_;
    std::unique_ptr<protocol::ProfileFrameEncoder> profileEncoder_;  ///< null: the built-in frame
    std::uint64_t framesSent_ = 0, framesDropped_ = 0;
};

}  // namespace nf::devicesim
