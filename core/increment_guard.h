// The increment guard: refuses gyro increments no instrument can produce, so that one corrupt
// counter (a CRC-valid frame with a wrong value, a mistyped CSV row, a damaged .nfr block)
// never reaches the fit. The gyro turns with the table, so its pulses follow the encoder:
//   r = pulses*Q - d_alpha*sin(theta)
// is only the horizontal Earth rate, the gyro bias, noise and a reading error of the two
// counters. The tolerance on |r| (docs/algorithm.md, "Implausible increments") is
//   (w_ie + kMaxBias)*dt + kMaxRelative*|d_alpha|*sin(theta) + kReadingPulses*Q
//   + kEncoderReading*sin(theta) + kNoiseSigmas*N*sqrt(dt) + kNoiseSigmas*s_d*sin(theta)
// with N the instrument's nominal ARW (at least kMinArw) and s_d the reading noise of an
// encoder difference as the angle record shows it: a noisy or coarse encoder (2" per reading,
// 2^16 counts per turn) differences its reading noise into every r, and a fixed allowance
// would refuse thousands of clean increments there (each one a gap that costs the fit an
// untapered boundary). s_d comes from the angle's second differences, which a corrupt gyro
// counter does not touch. A refused increment is a gap: the
// epoch after it is marked `restart`, so no increment spans it, and it is counted.
#pragma once

#include <cstdint>
#include <numbers>
#include <span>
#include <vector>

#include "core/params.h"
#include "core/recording/csv_recording.h"
#include "core/sample.h"

namespace nf {

class IncrementGuard {
public:
    explicit IncrementGuard(const Instrument& instrument);

    /// Allowance besides the Earth rate (gyro bias), rad/s: 100 deg/h, far above any gyro
    /// that can find north.
    static constexpr double kMaxBias_rad_s = 100.0 * std::numbers::pi / 180.0 / 3600.0;
    /// Relative error of the gyro's view of the table rate: scale factor and encoder slope.
    static constexpr double kMaxRelative = 1e-3;
    /// Two counter readings, each within one pulse, plus one pulse of margin.
    static constexpr double kReadingPulses = 3.0;
    /// Reading error of the encoder difference (noise, latency), rad: 5 arcsec.
    static constexpr double kEncoderReading_rad = 5.0 * std::numbers::pi / (180.0 * 3600.0);
    static constexpr double kNoiseSigmas = 8.0;
    /// The encoder's reading noise is a running mean over about this many steps...
    static constexpr std::uint64_t kLearnSpan = 1024;
    /// ...whose first steps are taken unclipped, so that the mean can start.
    static constexpr std::uint64_t kLearnFree = 16;
    /// Until then the encoder is assumed as noisy as the quality check allows (20" per
    /// reading, a step noise of sqrt(2) times that), rad.
    static constexpr double kStartStepNoise_rad = 1.4142135623730951 * 20.0 * std::numbers::pi / (180.0 * 3600.0);
    /// ARW assumed when the profile gives none (0.01 deg/sqrt(h)), rad/sqrt(s).
    static constexpr double kMinArw_rad_sqrt_s = 0.01 * std::numbers::pi / 180.0 / 60.0;

    /// The largest |r| an increment of this length and table angle can show, rad.
    double tolerance(double dAngle_rad, double dt_s) const;
    /// The reading noise of one encoder difference seen so far (s_d above; kStartStepNoise
    /// while it is being learnt), rad.
    double encoderDifferenceNoise() const;
    /// |r| of an increment, rad.
    double misfit(double dAngle_rad, std::int64_t pulses) const;

    /// Check the increment into `e` (from the previous epoch seen); an implausible one marks
    /// `e.restart`. Returns false when it was refused.
    bool check(Epoch& e);
    void apply(std::span<Epoch> epochs) {
        for (Epoch& e : epochs) check(e);
    }
    /// Forget the previous epoch (a new stream: the next epoch is not checked).
    void reset() { havePrev_ = false; }
    std::uint64_t refused() const { return refused_; }

private:
    /// Learn the encoder's reading noise from the difference of two consecutive angle steps.
    void learnEncoderNoise(double dAngle_rad, double dt_s);

    double q_, sinTheta_, arw_;
    bool havePrev_ = false;
    Epoch prev_{};
    std::uint64_t refused_ = 0;
    // Running mean square of the angle's second difference (6 s_e^2 for white reading noise
    // s_e), the previous step it is formed from, and how many went into the mean.
    double secondDiffMs_ = 0.0;
    double prevDAngle_ = 0.0, prevDt_ = 0.0;
    bool havePrevStep_ = false;
    std::uint64_t learned_ = 0;
};

/// An EpochSink that guards the epochs before handing them on (the recording readers).
class GuardedSink : public EpochSink {
public:
    GuardedSink(const Instrument& instrument, EpochSink& next) : guard_(instrument), next_(next) {}
    void consume(std::span<const Epoch> epochs) override;
    const IncrementGuard& guard() const { return guard_; }

private:
    IncrementGuard guard_;
    EpochSink& next_;
    std::vector<Epoch> buffer_;
};

}  // namespace nf
