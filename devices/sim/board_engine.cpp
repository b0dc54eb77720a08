#include "devices/sim/board_engine.h"

#include <cmath>

namespace nf::devicesim {

using protocol::BoardCommandKind;

BoardEngine::BoardEngine(const SimulationConfig& config, TableMotion* motion, std::string identity)
    : config_(config), motion_(motion), identity_(std::move(identity)), faultRng_(config.seed ^ 0xB0A2Dull) {}

void BoardEngine::receive(std::span<const std::uint8_t> bytes, std::vector<std::uint8_t>& out) {
    const std::size_t before = out.size();
    lines_.feed(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                [&](std::string_view line) {
                    if (profileEncoder_) handleProfileCommand(std::string(line));
                    else handleCommand(std::string(line), out);
                });
    // A hung board still acts on what it hears but answers nothing.
    if (faults_.stalled) out.resize(before);
}

void BoardEngine::handleCommand(const std::string& line, std::vector<std::uint8_t>& out) {
    if (line.size() > protocol::kMaxCommandLineBytes) {
        protocol::appendErrorFrame(out, static_cast<std::uint16_t>(protocol::BoardError::BadArgument),
                                   "command line too long");
        return;
    }
    const protocol::BoardCommandParse parsed = protocol::parseBoardCommand(line);
    if (!parsed.ok()) {
        protocol::appendErrorFrame(out, static_cast<std::uint16_t>(parsed.error), parsed.errorText);
        return;
    }
    const protocol::BoardCommand& c = *parsed.command;
    switch (c.kind) {
    case BoardCommandKind::Identify: protocol::appendIdentityFrame(out, identity_); break;
    case BoardCommandKind::QueryConfig:
        protocol::appendConfigFrame(
            out, {static_cast<std::uint32_t>(config_.instrument.counts_per_turn),
                  config_.instrument.scale_factor_rad * kRadToArcsec, config_.instrument.sample_rate_hz});
        break;
    case BoardCommandKind::Start:
        protocol::appendAckFrame(out, line);
        startStream();
        break;
    case BoardCommandKind::Stop:
        protocol::appendAckFrame(out, line);
        streaming_ = false;
        break;
    case BoardCommandKind::SetRate:
        if (streaming_) {
            protocol::appendErrorFrame(out, static_cast<std::uint16_t>(protocol::BoardError::NotAllowedNow),
                                       "RATE is not allowed while streaming");
        } else {
            config_.instrument.sample_rate_hz = c.rateHz;
            protocol::appendAckFrame(out, line);
        }
        break;
    }
}

void BoardEngine::setFrameProfile(const protocol::FrameProfile& profile) {
    profileEncoder_ = std::make_unique<protocol::ProfileFrameEncoder>(profile);
    config_.instrument.counts_per_turn = profile.countsPerTurn;
    config_.instrument.scale_factor_rad = profile.scaleFactorArcsecPerPulse * kArcsecToRad;
    config_.instrument.sample_rate_hz = profile.sampleRateHz;
    if (profile.startCommand.empty()) startStream();
}

void BoardEngine::handleProfileCommand(const std::string& line) {
    const std::string& start = profileEncoder_->profile().startCommand;
    const std::string& stop = profileEncoder_->profile().stopCommand;
    if (!start.empty() && line == start) startStream();
    if (!stop.empty() && line == stop) streaming_ = false;
}

void BoardEngine::startStream() {
    if (streaming_) return;
    // A fresh simulator from where the board is: its counters and clock continue.
    SimulationConfig c2 = config_;
    c2.sequence_start = nextSequence_;
    c2.gyro_counter_start = gyroCount_;
    c2.board_time_start_s = time_;
    c2.seed = config_.seed + generated_ + nextSequence_;
    simulator_ = std::make_unique<Simulator>(c2, motion_);
    streaming_ = true;
    streamStart_ = time_;
    generated_ = 0;
}

void BoardEngine::emitSample(const Sample& s, std::vector<std::uint8_t>& out) {
    nextSequence_ = s.sequence + 1;
    gyroCount_ = s.gyro_count;
    if (faults_.dropFraction > 0 && faultRng_.uniform() < faults_.dropFraction) {
        ++framesDropped_;
        return;
    }
    if (faults_.garbageFraction > 0 && faultRng_.uniform() < faults_.garbageFraction) {
        const int n = 1 + static_cast<int>(faultRng_.uniform() * 40);
        for (int i = 0; i < n; ++i) out.push_back(static_cast<std::uint8_t>(faultRng_.next()));
    }
    const std::size_t at = out.size();
    Sample sent = s;
    if (faults_.gyroSpikeFraction > 0 && faultRng_.uniform() < faults_.gyroSpikeFraction) sent.gyro_count = 0x80000000u;
    if (profileEncoder_) profileEncoder_->append(sent, out);
    else protocol::appendSampleFrame(out, sent);
    if (faults_.corruptFraction > 0 && faultRng_.uniform() < faults_.corruptFraction) {
        const std::size_t k = at + static_cast<std::size_t>(faultRng_.uniform() * static_cast<double>(out.size() - at));
        out[std::min(k, out.size() - 1)] ^= static_cast<std::uint8_t>(1u << (faultRng_.next() & 7));
    }
    ++framesSent_;
}

bool BoardEngine::advance(double dt, std::vector<std::uint8_t>& out) {
    time_ += dt;
    if (!streaming_ || !simulator_) return false;
    // Samples due: one at START and one per interval since.
    const double rate = config_.instrument.sample_rate_hz;
    const auto due = static_cast<std::uint64_t>(std::floor((time_ - streamStart_) * rate + 1e-9)) + 1;
    while (generated_ < due) {
        const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(due - generated_, 4096));
        chunk_.resize(n);
        simulator_->generate(chunk_);
        generated_ += n;
        if (faults_.stalled) continue;  // the table still moves; nothing leaves the board
        for (const Sample& s : chunk_) emitSample(s, out);
    }
    if (faults_.stalled && !chunk_.empty()) {
        nextSequence_ = chunk_.back().sequence + 1;
        gyroCount_ = chunk_.back().gyro_count;
    }
    return true;
}

}  // namespace nf::devicesim
