#include "core/params.h"

#include <cmath>
#include <cstdio>

#include "core/constants.h"
#include "core/simulation_config.h"

namespace nf {
namespace {

// "field: value unit is outside [lo, hi] unit" in the units a person typed.
std::string outOfRange(const char* field, double value, double lo, double hi, const char* unit) {
    char buf[200];
    if (!std::isfinite(value)) std::snprintf(buf, sizeof buf, "%s: not a finite number", field);
    else std::snprintf(buf, sizeof buf, "%s: %g %s is outside [%g, %g] %s", field, value, unit, lo, hi, unit);
    return buf;
}

bool within(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

}  // namespace

std::string validate(const Site& site) {
    const double latDeg = site.latitude_rad * kRadToDeg;
    // At the poles the horizontal Earth rate vanishes and north is undefined.
    if (!within(latDeg, -89.0, 89.0)) return outOfRange("latitude", latDeg, -89.0, 89.0, "deg");
    return {};
}

std::string validate(const Instrument& in) {
    const double tiltDeg = in.tilt_rad * kRadToDeg;
    if (!within(tiltDeg, 0.0, 89.0)) return outOfRange("tilt", tiltDeg, 0.0, 89.0, "deg");
    const double q = in.scale_factor_rad * kRadToArcsec;
    if (!within(q, 1e-6, 1e3)) return outOfRange("scale factor", q, 1e-6, 1e3, "arcsec/pulse");
    if (!within(in.sample_rate_hz, 1.0, 100000.0))
        return outOfRange("sample rate", in.sample_rate_hz, 1.0, 100000.0, "Hz");
    if (in.counts_per_turn < 360 || in.counts_per_turn > (std::int64_t{1} << 31))
        return outOfRange("encoder counts per turn", static_cast<double>(in.counts_per_turn), 360.0, 2147483648.0,
                          "counts");
    const double rateDeg = in.table_rate_rad_s * kRadToDeg;
    if (!within(rateDeg, 0.01, 360.0)) return outOfRange("table rate", rateDeg, 0.01, 360.0, "deg/s");
    // One sample interval must advance the table by well under half a turn, or the angle
    // difference between samples is ambiguous.
    if (rateDeg / in.sample_rate_hz > 90.0)
        return "table rate / sample rate: more than 90 deg per sample interval; raise the sample rate";
    const double arw = in.arw_rad_sqrt_s * kRadToDeg * 60.0;
    if (!within(arw, 0.0, 10.0)) return outOfRange("ARW", arw, 0.0, 10.0, "deg/sqrt(h)");
    return {};
}

std::string validate(const GyroErrors& g) {
    const double biasDegH = g.bias_rad_s * kRadToDeg * 3600.0;
    if (!within(biasDegH, -3600.0, 3600.0)) return outOfRange("gyro bias", biasDegH, -3600.0, 3600.0, "deg/h");
    const double arw = g.arw_rad_sqrt_s * kRadToDeg * 60.0;
    if (!within(arw, 0.0, 10.0)) return outOfRange("ARW", arw, 0.0, 10.0, "deg/sqrt(h)");
    const double bi = g.bias_instability_rad_s * kRadToDeg * 3600.0;
    if (!within(bi, 0.0, 100.0)) return outOfRange("bias instability", bi, 0.0, 100.0, "deg/h");
    if (!within(g.bias_correlation_s, 1e-3, 1e7))
        return outOfRange("bias correlation time", g.bias_correlation_s, 1e-3, 1e7, "s");
    const double rrw = g.rate_random_walk_rad_s_sqrt_s * kRadToDeg * 3600.0 * 60.0;
    if (!within(rrw, 0.0, 100.0)) return outOfRange("rate random walk", rrw, 0.0, 100.0, "deg/h/sqrt(h)");
    const double ppm = g.scale_factor_error * 1e6;
    if (!within(ppm, -1e5, 1e5)) return outOfRange("scale-factor error", ppm, -1e5, 1e5, "ppm");
    return {};
}

std::string validate(const TableErrors& t) {
    if (std::string e = t.periodic.validate(); !e.empty()) return "encoder periodic error: " + e;
    for (const Harmonic& h : t.periodic.harmonics()) {
        if (std::hypot(h.sin, h.cos) * kRadToArcsec > 3600.0)
            return "encoder periodic error: harmonic amplitude above 3600 arcsec";
    }
    const double xi = t.encoder_noise_rad * kRadToArcsec;
    if (!within(xi, 0.0, 3600.0)) return outOfRange("encoder noise", xi, 0.0, 3600.0, "arcsec");
    if (!within(t.rate_ripple_relative, 0.0, 0.5))
        return outOfRange("rate ripple", t.rate_ripple_relative, 0.0, 0.5, "(relative)");
    if (!within(t.rate_ripple_hz, 0.0, 1000.0))
        return outOfRange("rate ripple frequency", t.rate_ripple_hz, 0.0, 1000.0, "Hz");
    if (!within(t.latency_s * 1e3, -1000.0, 1000.0))
        return outOfRange("latency", t.latency_s * 1e3, -1000.0, 1000.0, "ms");
    const double tx = t.level_tilt_x_rad * kRadToDeg, ty = t.level_tilt_y_rad * kRadToDeg;
    if (!within(tx, -10.0, 10.0)) return outOfRange("level tilt x", tx, -10.0, 10.0, "deg");
    if (!within(ty, -10.0, 10.0)) return outOfRange("level tilt y", ty, -10.0, 10.0, "deg");
    const double acc = t.acceleration_rad_s2 * kRadToDeg;
    if (!within(acc, 0.01, 1e5)) return outOfRange("acceleration", acc, 0.01, 1e5, "deg/s^2");
    return {};
}

std::string validate(const FlickerBias& f) {
    const double degH = f.instability_rad_s * kRadToDeg * 3600.0;
    if (!within(degH, 0.0, 100.0)) return outOfRange("flicker bias instability", degH, 0.0, 100.0, "deg/h");
    if (!within(f.shortest_s, 1e-3, 1e7))
        return outOfRange("flicker shortest correlation time", f.shortest_s, 1e-3, 1e7, "s");
    if (!within(f.longest_s, f.shortest_s, 1e7))
        return outOfRange("flicker longest correlation time", f.longest_s, f.shortest_s, 1e7, "s");
    return {};
}

std::string validate(const SimulationConfig& c) {
    for (std::string e :
         {validate(c.site), validate(c.instrument), validate(c.gyro), validate(c.flicker), validate(c.table)})
        if (!e.empty()) return e;
    if (!std::isfinite(c.azimuth_rad)) return "azimuth: not a finite number";
    if (!within(c.duration_s, 0.001, 86400.0)) return outOfRange("duration", c.duration_s, 0.001, 86400.0, "s");
    if (!std::isfinite(c.start_angle_rad)) return "start angle: not a finite number";
    if (c.direction != 1 && c.direction != -1) return "direction: must be +1 or -1";
    if (!within(c.temperature_c, -60.0, 120.0)) return outOfRange("temperature", c.temperature_c, -60.0, 120.0, "degC");
    return {};
}

}  // namespace nf
