// nf::sinCos against the C library, and nf::Random (core/random.h), which uses it.
#include "core/fast_trig.h"
#include "core/random.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace {

using nf::kPi;

double sinCosError(double x) {
    double s = 0, c = 0;
    nf::sinCos(x, s, c);
    return std::max(std::abs(s - std::sin(x)), std::abs(c - std::cos(x)));
}

TEST(FastTrig, DenseOverEightPi) {
    // Two ulp of 1: the kernels are fdlibm's and the reduction is exact in this range.
    constexpr double kLimit = 4e-16;
    constexpr int kSteps = 2'000'000;
    double worst = 0.0, at = 0.0;
    for (int i = -kSteps; i <= kSteps; ++i) {
        const double x = 8.0 * kPi * static_cast<double>(i) / kSteps;
        const double e = sinCosError(x);
        if (e > worst) worst = e, at = x;
    }
    EXPECT_LE(worst, kLimit) << "at x = " << at;
}

TEST(FastTrig, MultiplesOfQuarterPiAndTheirNeighbours) {
    // pi/4 multiples are where the reduction switches quadrant (odd) or where one of the
    // results is near zero (even); a few ulp either side catch an off-by-one quadrant.
    for (int k = -32; k <= 32; ++k) {
        double x = k * (kPi / 4);
        for (int step = 0; step < 4; ++step) x = std::nextafter(x, -1e300);
        for (int step = 0; step < 9; ++step, x = std::nextafter(x, 1e300)) {
            ASSERT_LE(sinCosError(x), 4e-16) << "k = " << k << ", x = " << x;
        }
    }
}

TEST(FastTrig, LargeArguments) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(-1e4, 1e4);
    double worst = 0.0, at = 0.0;
    for (int i = 0; i < 1'000'000; ++i) {
        const double x = u(rng);
        const double e = sinCosError(x);
        if (e > worst) worst = e, at = x;
    }
    EXPECT_LE(worst, 1e-14) << "at x = " << at;
    // Ten minutes at 10 deg/s with a 12th harmonic is ~1300 rad; the edges of the range too.
    for (double x : {1e4, -1e4, 9999.999, 1300.0, 4.0 * 1024 * kPi}) EXPECT_LE(sinCosError(x), 1e-14) << x;
}

TEST(FastTrig, SignsAtQuadrantBoundaries) {
    // The double nearest k*pi/2 is not exactly k*pi/2: the result that should be zero is a
    // tiny number whose sign says which side of the boundary x is. It must match libm.
    for (int k = -6400; k <= 6400; ++k) {
        const double x = k * (kPi / 2);
        double s = 0, c = 0;
        nf::sinCos(x, s, c);
        const double small = (k % 2 == 0) ? s : c;
        const double stdSmall = (k % 2 == 0) ? std::sin(x) : std::cos(x);
        if (k == 0) {
            EXPECT_EQ(s, 0.0);
            EXPECT_EQ(c, 1.0);
            continue;
        }
        ASSERT_EQ(std::signbit(s), std::signbit(std::sin(x))) << "sin, k = " << k;
        ASSERT_EQ(std::signbit(c), std::signbit(std::cos(x))) << "cos, k = " << k;
        // x is within 2^-52*|x| of the true boundary (double(pi/2) and the product rounded).
        ASSERT_LE(std::abs(small), 0x1.0p-52 * std::abs(x)) << "k = " << k;
        ASSERT_NEAR(small, stdSmall, 1e-3 * std::abs(stdSmall)) << "k = " << k;
        ASSERT_EQ(std::abs((k % 2 == 0) ? c : s), 1.0) << "k = " << k;
    }
    double s = 0, c = 0;
    nf::sinCos(kPi, s, c);
    EXPECT_GT(s, 0.0);  // double(pi) < pi
    EXPECT_LT(s, 1e-15);
    EXPECT_EQ(c, -1.0);
    nf::sinCos(kPi / 2, s, c);
    EXPECT_EQ(s, 1.0);
    EXPECT_GT(c, 0.0);
    EXPECT_LT(c, 1e-15);
    nf::sinCos(-kPi / 2, s, c);
    EXPECT_EQ(s, -1.0);
    EXPECT_GT(c, 0.0);
}

// ---- Random -------------------------------------------------------------------------

// xoshiro256** and splitmix64 as published by Blackman and Vigna (prng.di.unimi.it),
// written out independently: the generator must be exactly this algorithm, or recordings
// made with "seed N" would not be what the documentation says.
struct ReferenceXoshiro {
    std::array<std::uint64_t, 4> s;
    explicit ReferenceXoshiro(std::uint64_t seed) {
        for (auto& w : s) {
            seed += 0x9e3779b97f4a7c15ull;
            std::uint64_t z = seed;
            z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
            z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
            w = z ^ (z >> 31);
        }
    }
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    std::uint64_t next() {
        const std::uint64_t result = rotl(s[1] * 5, 7) * 9;
        const std::uint64_t t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = rotl(s[3], 45);
        return result;
    }
};

TEST(Random, ReferenceSplitMixKnownAnswer) {
    // splitmix64 from seed 0 starts 0xe220a8397b1dcdaf (the published test vector): checks
    // that the reference above is itself right.
    ReferenceXoshiro r(0);
    EXPECT_EQ(r.s[0], 0xe220a8397b1dcdafull);
}

TEST(Random, IsXoshiro256StarStarSeededBySplitMix) {
    for (std::uint64_t seed : {0ull, 1ull, 7ull, 0xFFFFFFFFFFFFFFFFull}) {
        nf::Random rng(seed);
        ReferenceXoshiro ref(seed);
        for (int i = 0; i < 1000; ++i) ASSERT_EQ(rng.next(), ref.next()) << "seed " << seed << ", draw " << i;
    }
}

TEST(Random, SameSeedSameSequence) {
    nf::Random a(12345), b(12345);
    for (int i = 0; i < 10000; ++i) {
        ASSERT_EQ(a.next(), b.next());
        ASSERT_EQ(a.uniform(), b.uniform());
        ASSERT_EQ(a.normal(), b.normal());
    }
}

TEST(Random, DifferentSeedsDiffer) {
    const std::uint64_t seeds[] = {0, 1, 2, 3, 1000, 1001};
    std::vector<std::vector<std::uint64_t>> streams;
    for (std::uint64_t seed : seeds) {
        nf::Random r(seed);
        std::vector<std::uint64_t> v(64);
        for (auto& x : v) x = r.next();
        streams.push_back(v);
    }
    for (std::size_t i = 0; i < streams.size(); ++i)
        for (std::size_t j = i + 1; j < streams.size(); ++j) {
            int equal = 0;
            for (std::size_t n = 0; n < 64; ++n) equal += streams[i][n] == streams[j][n];
            EXPECT_EQ(equal, 0) << "seeds " << seeds[i] << " and " << seeds[j];
        }
}

TEST(Random, UniformIsInsideTheOpenIntervalAndFlat) {
    nf::Random r(2024);
    constexpr int kN = 1'000'000;
    constexpr int kBins = 100;
    std::array<int, kBins> hist{};
    double sum = 0.0;
    for (int i = 0; i < kN; ++i) {
        const double u = r.uniform();
        ASSERT_GT(u, 0.0);
        ASSERT_LT(u, 1.0);
        sum += u;
        ++hist[static_cast<std::size_t>(u * kBins)];
    }
    const double se = std::sqrt(1.0 / 12.0 / kN);
    EXPECT_NEAR(sum / kN, 0.5, 4 * se);
    // Chi-square with 99 degrees of freedom: mean 99, sd sqrt(198).
    double chi2 = 0.0;
    const double expected = static_cast<double>(kN) / kBins;
    for (int h : hist) chi2 += (h - expected) * (h - expected) / expected;
    EXPECT_LT(std::abs(chi2 - (kBins - 1)), 4 * std::sqrt(2.0 * (kBins - 1))) << chi2;
}

TEST(Random, NormalMoments) {
    nf::Random r(77);
    constexpr int kN = 1'000'000;
    double m1 = 0, m2 = 0, m4 = 0;
    int beyond2 = 0;
    for (int i = 0; i < kN; ++i) {
        const double x = r.normal();
        ASSERT_TRUE(std::isfinite(x));
        m1 += x;
        m2 += x * x;
        m4 += x * x * x * x;
        beyond2 += std::abs(x) > 2.0;
    }
    m1 /= kN;
    m2 /= kN;
    m4 /= kN;
    // Standard errors of the sample moments of N(0, 1): sqrt(1/n), sqrt(2/n), sqrt(96/n).
    EXPECT_NEAR(m1, 0.0, 4 * std::sqrt(1.0 / kN));
    EXPECT_NEAR(m2 - m1 * m1, 1.0, 4 * std::sqrt(2.0 / kN));
    EXPECT_NEAR(m4, 3.0, 4 * std::sqrt(96.0 / kN));
    // P(|x| > 2) = erfc(sqrt(2)): checks the tails, which a wrong radius would distort.
    const double p = std::erfc(std::sqrt(2.0));
    EXPECT_NEAR(static_cast<double>(beyond2) / kN, p, 4 * std::sqrt(p * (1 - p) / kN));
}

TEST(Random, NormalPairsAreUncorrelated) {
    // Box-Muller returns its deviates in pairs (cos, then the spare sin).
    nf::Random r(3);
    constexpr int kPairs = 500'000;
    double sxy = 0;
    for (int i = 0; i < kPairs; ++i) {
        const double x = r.normal();
        const double y = r.normal();
        sxy += x * y;
    }
    EXPECT_NEAR(sxy / kPairs, 0.0, 4 * std::sqrt(1.0 / kPairs));
}

}  // namespace
