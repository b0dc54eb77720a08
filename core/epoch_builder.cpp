#include "core/epoch_builder.h"

#include "core/constants.h"

namespace nf {

EpochBuilder::EpochBuilder(std::int64_t countsPerTurn) : radPerCount_(kTwoPi / static_cast<double>(countsPerTurn)) {}

bool EpochBuilder::push(const Sample& s, Epoch& out) {
    if (!started_) {
        started_ = true;
        last_ = s;
        timeUs_ = s.time_us;
        // The board homes its encoder counter to 0 at the zero index, so the first raw value
        // read as a signed count is the absolute angle.
        encoder_ = static_cast<std::int32_t>(s.encoder_count);
        out = {static_cast<double>(timeUs_) * 1e-6, static_cast<double>(encoder_) * radPerCount_, 0};
        ++stats_.samples;
        return true;
    }
    // Modular differences: correct across 32-bit wrap-around as long as fewer than 2^31
    // counts elapse between two accepted samples.
    const std::uint32_t seqStep = s.sequence - last_.sequence;
    const std::uint32_t timeStep = s.time_us - last_.time_us;
    if (seqStep == 0 || seqStep > kMaxGap || timeStep == 0 || timeStep >= 0x80000000u) {
        ++stats_.rejected;
        const bool followsCandidate = candidateRun_ > 0 && s.sequence - candidate_.sequence == 1 &&
                                      s.time_us - candidate_.time_us - 1u < 0x7FFFFFFFu;
        candidateRun_ = followsCandidate ? candidateRun_ + 1 : 1;
        candidate_ = s;
        if (candidateRun_ < kResyncRun) return false;
        // A consistent new stream: the board restarted. Start again on it; the time axis
        // skips the outage (1 us), and no increment spans it.
        candidateRun_ = 0;
        ++stats_.restarts;
        --stats_.rejected;
        last_ = s;
        timeUs_ += 1;
        encoder_ = static_cast<std::int32_t>(s.encoder_count);
        out = {static_cast<double>(timeUs_) * 1e-6, static_cast<double>(encoder_) * radPerCount_, 0, true};
        ++stats_.samples;
        return true;
    }
    candidateRun_ = 0;
    if (seqStep > 1) {
        stats_.dropped += seqStep - 1;
        ++stats_.gaps;
    }
    timeUs_ += timeStep;
    encoder_ += static_cast<std::int32_t>(s.encoder_count - last_.encoder_count);
    const auto pulses = static_cast<std::int32_t>(s.gyro_count - last_.gyro_count);
    last_ = s;
    out = {static_cast<double>(timeUs_) * 1e-6, static_cast<double>(encoder_) * radPerCount_, pulses};
    ++stats_.samples;
    return true;
}

std::vector<Epoch> EpochBuilder::convert(std::span<const Sample> samples) {
    std::vector<Epoch> epochs;
    epochs.reserve(samples.size());
    Epoch e;
    for (const Sample& s : samples)
        if (push(s, e)) epochs.push_back(e);
    return epochs;
}

}  // namespace nf
