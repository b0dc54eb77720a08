// sin and cos together, branch-free, for the hot loops (estimator, simulator).
// Accurate to a few ulp for |x| < 1e6 rad: Cody-Waite reduction by pi/2 and fdlibm's
// minimax kernels on [-pi/4, pi/4]. Branch-free so that loops over arrays vectorise.
#pragma once

#include <cstdint>
#include <cstring>

namespace nf {

inline void sinCos(double x, double& sinOut, double& cosOut) {
    constexpr double kTwoOverPi = 6.36619772367581382433e-01;
    constexpr double kPio2Hi = 1.57079632673412561417e+00;  // first 33 bits of pi/2
    constexpr double kPio2Lo = 6.07710050650619224932e-11;  // pi/2 - kPio2Hi
    constexpr double kRoundMagic = 6755399441055744.0;      // 1.5 * 2^52: rounds to integer
    const double shifted = x * kTwoOverPi + kRoundMagic;
    const double k = shifted - kRoundMagic;
    std::uint64_t bits;
    std::memcpy(&bits, &shifted, sizeof bits);
    const unsigned quadrant = static_cast<unsigned>(bits) & 3u;  // k mod 4 (two's complement)
    const double r = (x - k * kPio2Hi) - k * kPio2Lo;
    const double z = r * r;
    const double sinR = r + r * z *
                                (-1.66666666666666324348e-01 +
                                 z * (8.33333333332248946124e-03 +
                                      z * (-1.98412698298579493134e-04 +
                                           z * (2.75573137070700676789e-06 +
                                                z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))));
    const double cosR = 1.0 - 0.5 * z +
                        z * z *
                            (4.16666666666666019037e-02 +
                             z * (-1.38888888888741095749e-03 +
                                  z * (2.48015872894767294178e-05 +
                                       z * (-2.75573143513906633035e-07 +
                                            z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))));
    const bool swap = quadrant & 1u;
    const double s = swap ? cosR : sinR;
    const double c = swap ? sinR : cosR;
    sinOut = (quadrant & 2u) ? -s : s;
    cosOut = ((quadrant + 1u) & 2u) ? -c : c;
}

}  // namespace nf
