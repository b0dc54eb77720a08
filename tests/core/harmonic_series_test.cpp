#include "core/harmonic_series.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/constants.h"
#include "core/units.h"

namespace {

using nf::Harmonic;
using nf::HarmonicSeries;
using nf::kPi;
using nf::kTwoPi;

// Tolerance: 1e-15 relative, weighted by (k + 1) per term. The direct form rounds k*alpha,
// an argument error of up to k*|alpha|*2^-53 (~k * 7e-16 for |alpha| <= 2*pi); the
// recurrence amplifies the input's rounding by a similar factor. A plain 1e-15 of the
// coefficient sum is below the direct form's own error against a long-double reference.
double tolerance(const HarmonicSeries& s) {
    double t = std::abs(s.a0());
    for (const Harmonic& h : s.harmonics()) t += (h.k + 1) * (std::abs(h.sin) + std::abs(h.cos));
    return 1e-15 * t;
}

HarmonicSeries randomSeries(std::mt19937_64& rng, int maxK, double scale) {
    std::uniform_real_distribution<double> u(-scale, scale);
    std::vector<Harmonic> h;
    for (int k = maxK; k >= 1; --k) h.push_back({k, u(rng), u(rng)});  // unsorted on purpose
    return HarmonicSeries(u(rng), h);
}

// f(alpha) in long double, as a reference more accurate than either double form.
long double reference(const HarmonicSeries& s, double alpha) {
    long double f = s.a0();
    for (const Harmonic& h : s.harmonics()) {
        const long double ka = static_cast<long double>(h.k) * alpha;
        f += h.sin * std::sin(ka) + h.cos * std::cos(ka);
    }
    return f;
}

TEST(HarmonicSeries, DirectEvaluationIsTheSeries) {
    const HarmonicSeries s(0.5, {{1, 2.0, 0.0}, {3, 0.0, -1.5}});
    for (double a : {0.0, 0.3, kPi / 2, 2.0, -1.0, 10.0}) {
        EXPECT_NEAR(s(a), 0.5 + 2.0 * std::sin(a) - 1.5 * std::cos(3 * a), 1e-15) << a;
    }
    EXPECT_EQ(s.maxOrder(), 3);
    EXPECT_FALSE(s.empty());
    EXPECT_TRUE(HarmonicSeries().empty());
    EXPECT_EQ(HarmonicSeries()(1.0), 0.0);
}

TEST(HarmonicSeries, RecurrenceAgreesWithDirectForm) {
    std::mt19937_64 rng(20240611);
    std::uniform_real_distribution<double> angle(-kTwoPi, kTwoPi);
    for (int trial = 0; trial < 20; ++trial) {
        const int maxK = 1 + trial % 12;
        // Both rad-sized (arcsec-level, as in real files) and unit-sized coefficients.
        const HarmonicSeries s = randomSeries(rng, maxK, trial % 2 ? nf::units::arcsecToRad(5.0) : 1.0);
        ASSERT_EQ(s.maxOrder(), maxK);
        const double tol = tolerance(s);
        for (int i = 0; i < 20000; ++i) {
            const double a = angle(rng);
            const double direct = s(a);
            const double rec = s.evaluate(std::cos(a), std::sin(a));
            ASSERT_NEAR(rec, direct, tol) << "k<=" << maxK << " alpha=" << a;
            ASSERT_NEAR(rec, static_cast<double>(reference(s, a)), tol) << "k<=" << maxK << " alpha=" << a;
        }
    }
}

TEST(HarmonicSeries, ArrayEvaluationAgreesWithScalarAndDirect) {
    std::mt19937_64 rng(7);
    const HarmonicSeries s = randomSeries(rng, 12, 1.0);
    const double tol = tolerance(s);
    std::uniform_real_distribution<double> angle(-kTwoPi, kTwoPi);
    // Sizes around the internal chunk of 256 and a long run.
    for (std::size_t n : {std::size_t{1}, std::size_t{5}, std::size_t{255}, std::size_t{256}, std::size_t{257},
                          std::size_t{1000}, std::size_t{100000}}) {
        std::vector<double> a(n), c(n), sn(n), f(n, std::numeric_limits<double>::quiet_NaN());
        for (std::size_t i = 0; i < n; ++i) {
            a[i] = angle(rng);
            c[i] = std::cos(a[i]);
            sn[i] = std::sin(a[i]);
        }
        s.evaluate(c.data(), sn.data(), f.data(), n);
        for (std::size_t i = 0; i < n; ++i) {
            ASSERT_NEAR(f[i], s.evaluate(c[i], sn[i]), tol) << "n=" << n << " i=" << i;
            ASSERT_NEAR(f[i], s(a[i]), tol) << "n=" << n << " i=" << i;
        }
    }
    // n = 0 writes nothing.
    double untouched = 42.0;
    const double one = 1.0, zero = 0.0;
    s.evaluate(&one, &zero, &untouched, 0);
    EXPECT_EQ(untouched, 42.0);
}

TEST(HarmonicSeries, EmptyAndConstantSeries) {
    const HarmonicSeries constant(3.5, {});
    EXPECT_EQ(constant.maxOrder(), 0);
    EXPECT_EQ(constant.evaluate(std::cos(1.0), std::sin(1.0)), 3.5);
    double c = 0.2, s = 0.9, f = 0.0;
    constant.evaluate(&c, &s, &f, 1);
    EXPECT_EQ(f, 3.5);
    EXPECT_EQ(HarmonicSeries().evaluate(1.0, 0.0), 0.0);
}

TEST(HarmonicSeries, OnlyHighOrderTerm) {
    // Orders below the highest are absent: the recurrence must still step through them.
    const HarmonicSeries s(0.0, {{12, 1.0, 0.0}});
    for (double a : {0.1, 0.7, 1.3, 2.9, -2.2}) {
        EXPECT_NEAR(s.evaluate(std::cos(a), std::sin(a)), std::sin(12 * a), tolerance(s)) << a;
    }
}

TEST(HarmonicSeries, AmplitudePhaseReproducesEachTerm) {
    std::mt19937_64 rng(99);
    const HarmonicSeries s = randomSeries(rng, 12, 1.0);
    std::uniform_real_distribution<double> angle(-kTwoPi, kTwoPi);
    for (const Harmonic& h : s.harmonics()) {
        double amp = -1.0, psi = -100.0;
        s.amplitudePhase(h.k, amp, psi);
        EXPECT_NEAR(amp, std::hypot(h.sin, h.cos), 1e-15 * amp) << h.k;
        EXPECT_GE(psi, -kPi);
        EXPECT_LE(psi, kPi);
        // Both sides round arguments of size up to k*2*pi (the left one twice: k*alpha, + psi).
        const double tol = 2e-15 * (h.k + 1) * (std::abs(h.sin) + std::abs(h.cos));
        for (int i = 0; i < 1000; ++i) {
            const double a = angle(rng);
            ASSERT_NEAR(amp * std::sin(h.k * a + psi), h.sin * std::sin(h.k * a) + h.cos * std::cos(h.k * a), tol)
                << "k=" << h.k << " alpha=" << a;
        }
    }
}

TEST(HarmonicSeries, AmplitudePhaseSpecialCases) {
    const HarmonicSeries s(1.0, {{1, 2.0, 0.0}, {2, 0.0, 3.0}, {3, -4.0, 0.0}, {5, 0.0, -1.0}});
    double a = 0, psi = 0;
    s.amplitudePhase(1, a, psi);  // 2 sin(alpha)
    EXPECT_DOUBLE_EQ(a, 2.0);
    EXPECT_DOUBLE_EQ(psi, 0.0);
    s.amplitudePhase(2, a, psi);  // 3 cos(2 alpha) = 3 sin(2 alpha + pi/2)
    EXPECT_DOUBLE_EQ(a, 3.0);
    EXPECT_DOUBLE_EQ(psi, kPi / 2);
    s.amplitudePhase(3, a, psi);  // -4 sin(3 alpha) = 4 sin(3 alpha + pi)
    EXPECT_DOUBLE_EQ(a, 4.0);
    EXPECT_DOUBLE_EQ(std::abs(psi), kPi);
    s.amplitudePhase(5, a, psi);  // -cos(5 alpha) = sin(5 alpha - pi/2)
    EXPECT_DOUBLE_EQ(a, 1.0);
    EXPECT_DOUBLE_EQ(psi, -kPi / 2);
    for (int absent : {0, 4, 6, 64, -1}) {
        a = psi = 7.0;
        s.amplitudePhase(absent, a, psi);
        EXPECT_EQ(a, 0.0) << absent;
        EXPECT_EQ(psi, 0.0) << absent;
    }
}

TEST(HarmonicSeries, HarmonicsAreKeptSortedByOrder) {
    const HarmonicSeries s(0.0, {{5, 1, 0}, {1, 2, 0}, {3, 3, 0}});
    ASSERT_EQ(s.harmonics().size(), 3u);
    EXPECT_EQ(s.harmonics()[0].k, 1);
    EXPECT_EQ(s.harmonics()[1].k, 3);
    EXPECT_EQ(s.harmonics()[2].k, 5);
    EXPECT_EQ(s.maxOrder(), 5);
}

void expectRefused(const HarmonicSeries& s, const std::string& mentions) {
    const std::string e = s.validate();
    EXPECT_FALSE(e.empty()) << "accepted; expected a complaint mentioning " << mentions;
    EXPECT_NE(e.find(mentions), std::string::npos) << e;
}

TEST(HarmonicSeries, ValidateRefusesBadEntries) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    expectRefused(HarmonicSeries(0.0, {{0, 1.0, 0.0}}), "k = 0");
    expectRefused(HarmonicSeries(0.0, {{-3, 1.0, 0.0}}), "k = -3");
    expectRefused(HarmonicSeries(0.0, {{1, 1.0, 0.0}, {65, 1.0, 0.0}}), "k = 65");
    expectRefused(HarmonicSeries(0.0, {{2, nan, 0.0}}), "k = 2");
    expectRefused(HarmonicSeries(0.0, {{2, 0.0, inf}}), "not finite");
    expectRefused(HarmonicSeries(nan, {}), "a0");
    expectRefused(HarmonicSeries(0.0, {{3, 1.0, 0.0}, {1, 1.0, 0.0}, {3, 2.0, 0.0}}), "k = 3 appears twice");
}

TEST(HarmonicSeries, ValidateAcceptsTheFullRange) {
    EXPECT_EQ(HarmonicSeries().validate(), "");
    EXPECT_EQ(HarmonicSeries(1e-5, {}).validate(), "");
    EXPECT_EQ(HarmonicSeries(0.0, {{1, 1e-5, -1e-5}, {64, 0.0, 1e-6}}).validate(), "");
}

}  // namespace
