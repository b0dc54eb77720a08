// Seeded, platform-independent random numbers for the simulator: xoshiro256** seeded by
// splitmix64, and normal deviates by the Box-Muller transform. std::normal_distribution is
// not used because its output differs between standard libraries, which would make a
// "seed 7" recording differ from machine to machine.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/constants.h"
#include "core/fast_trig.h"

namespace nf {

class Random {
public:
    explicit Random(std::uint64_t seed) {
        for (auto& s : state_) s = splitMix(seed);
    }

    std::uint64_t next() {
        const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
        const std::uint64_t t = state_[1] << 17;
        state_[2] ^= state_[0];
        state_[3] ^= state_[1];
        state_[1] ^= state_[2];
        state_[0] ^= state_[3];
        state_[2] ^= t;
        state_[3] = rotl(state_[3], 45);
        return result;
    }

    /// Uniform in (0, 1): never 0 (log() is safe) and never 1 (52 bits plus a half keep
    /// the sum exact).
    double uniform() { return (static_cast<double>(next() >> 12) + 0.5) * 0x1.0p-52; }

    /// Standard normal deviate.
    double normal() {
        if (hasSpare_) {
            hasSpare_ = false;
            return spare_;
        }
        const double radius = std::sqrt(-2.0 * std::log(uniform()));
        double s, c;
        sinCos(kTwoPi * uniform(), s, c);
        spare_ = radius * s;
        hasSpare_ = true;
        return radius * c;
    }

private:
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    static std::uint64_t splitMix(std::uint64_t& x) {
        std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    std::uint64_t state_[4];
    double spare_ = 0.0;
    bool hasSpare_ = false;
};

}  // namespace nf
