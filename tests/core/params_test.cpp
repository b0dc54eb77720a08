#include "core/params.h"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>

#include "core/simulation_config.h"
#include "core/units.h"

namespace {

using namespace nf;
using nf::units::arcsecToRad;
using nf::units::degToRad;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A message is only useful if it is one line and says which field is wrong.
void expectNames(const std::string& message, const std::string& field) {
    EXPECT_FALSE(message.empty()) << "accepted, expected a complaint about " << field;
    EXPECT_NE(message.find(field), std::string::npos) << "message \"" << message << "\" does not name " << field;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

// Each case mutates a valid default configuration; the full SimulationConfig validation
// must report the same field as the validator of the part it belongs to.
struct Case {
    const char* what;
    const char* field;
    std::function<void(SimulationConfig&)> spoil;
};

std::string validatePart(const Case& c) {
    SimulationConfig cfg;
    c.spoil(cfg);
    // Whichever part was touched; the others are still defaults and validate empty.
    std::string e = validate(cfg.site);
    if (e.empty()) e = validate(cfg.instrument);
    if (e.empty()) e = validate(cfg.gyro);
    if (e.empty()) e = validate(cfg.flicker);
    if (e.empty()) e = validate(cfg.table);
    return e;
}

TEST(Params, DefaultsAreValid) {
    EXPECT_EQ(validate(Site{}), "");
    EXPECT_EQ(validate(Instrument{}), "");
    EXPECT_EQ(validate(GyroErrors{}), "");
    EXPECT_EQ(validate(TableErrors{}), "");
    EXPECT_EQ(validate(SimulationConfig{}), "");
}

TEST(Params, TypicalSessionIsValid) {
    SimulationConfig c;
    c.site.latitude_rad = degToRad(-45.5);
    c.instrument.arw_rad_sqrt_s = units::degPerSqrtHourToRadPerSqrtSec(0.003);
    c.gyro.arw_rad_sqrt_s = units::degPerSqrtHourToRadPerSqrtSec(0.003);
    c.gyro.bias_rad_s = units::degPerHourToRadPerSec(0.5);
    c.gyro.bias_instability_rad_s = units::degPerHourToRadPerSec(0.01);
    c.gyro.scale_factor_error = -20e-6;
    c.table.periodic = HarmonicSeries(
        arcsecToRad(2.05), {{1, arcsecToRad(-2.26), arcsecToRad(-0.80)}, {2, arcsecToRad(0.095), arcsecToRad(-1.69)}});
    c.table.encoder_noise_rad = arcsecToRad(0.3);
    c.table.latency_s = -2e-3;
    c.table.level_tilt_x_rad = arcsecToRad(30);
    c.azimuth_rad = degToRad(226.54);
    c.direction = -1;
    c.reverse = true;
    EXPECT_EQ(validate(c), "");
}

TEST(Params, DocumentedLimitsAreInclusive) {
    Site s;
    s.latitude_rad = degToRad(89.0);
    EXPECT_EQ(validate(s), "");
    s.latitude_rad = degToRad(-89.0);
    EXPECT_EQ(validate(s), "");

    Instrument in;
    in.tilt_rad = 0.0;
    EXPECT_EQ(validate(in), "");
    in = Instrument{};
    in.counts_per_turn = 360;
    EXPECT_EQ(validate(in), "");
    in.counts_per_turn = std::int64_t{1} << 31;
    EXPECT_EQ(validate(in), "");
    in = Instrument{};
    in.table_rate_rad_s = degToRad(360.0);
    EXPECT_EQ(validate(in), "");
    // Exactly 90 deg per sample interval is still unambiguous.
    in.sample_rate_hz = 4.0;
    EXPECT_EQ(validate(in), "");

    TableErrors t;
    t.level_tilt_y_rad = degToRad(-10.0);
    EXPECT_EQ(validate(t), "");
}

const Case kCases[] = {
    {"latitude 89.5 deg", "latitude", [](SimulationConfig& c) { c.site.latitude_rad = degToRad(89.5); }},
    {"latitude -90 deg", "latitude", [](SimulationConfig& c) { c.site.latitude_rad = degToRad(-90.0); }},
    {"latitude NaN", "latitude", [](SimulationConfig& c) { c.site.latitude_rad = kNaN; }},
    {"latitude inf", "latitude", [](SimulationConfig& c) { c.site.latitude_rad = kInf; }},
    {"tilt 90 deg", "tilt", [](SimulationConfig& c) { c.instrument.tilt_rad = degToRad(90.0); }},
    {"tilt negative", "tilt", [](SimulationConfig& c) { c.instrument.tilt_rad = degToRad(-1.0); }},
    {"tilt NaN", "tilt", [](SimulationConfig& c) { c.instrument.tilt_rad = kNaN; }},
    {"scale factor negative", "scale factor",
     [](SimulationConfig& c) { c.instrument.scale_factor_rad = -arcsecToRad(0.466); }},
    {"scale factor 0", "scale factor", [](SimulationConfig& c) { c.instrument.scale_factor_rad = 0.0; }},
    {"scale factor NaN", "scale factor", [](SimulationConfig& c) { c.instrument.scale_factor_rad = kNaN; }},
    {"sample rate 0", "sample rate", [](SimulationConfig& c) { c.instrument.sample_rate_hz = 0.0; }},
    {"sample rate NaN", "sample rate", [](SimulationConfig& c) { c.instrument.sample_rate_hz = kNaN; }},
    {"sample rate 1 MHz", "sample rate", [](SimulationConfig& c) { c.instrument.sample_rate_hz = 1e6; }},
    {"counts per turn 100", "counts per turn", [](SimulationConfig& c) { c.instrument.counts_per_turn = 100; }},
    {"counts per turn 0", "counts per turn", [](SimulationConfig& c) { c.instrument.counts_per_turn = 0; }},
    {"counts per turn 2^31+1", "counts per turn",
     [](SimulationConfig& c) { c.instrument.counts_per_turn = (std::int64_t{1} << 31) + 1; }},
    {"table rate 0", "table rate", [](SimulationConfig& c) { c.instrument.table_rate_rad_s = 0.0; }},
    {"table rate negative", "table rate", [](SimulationConfig& c) { c.instrument.table_rate_rad_s = -degToRad(10); }},
    {"table rate NaN", "table rate", [](SimulationConfig& c) { c.instrument.table_rate_rad_s = kNaN; }},
    {"table rate 400 deg/s", "table rate", [](SimulationConfig& c) { c.instrument.table_rate_rad_s = degToRad(400); }},
    {"100 deg per sample", "table rate / sample rate",
     [](SimulationConfig& c) {
         c.instrument.table_rate_rad_s = degToRad(100.0);
         c.instrument.sample_rate_hz = 1.0;
     }},
    {"instrument ARW negative", "ARW",
     [](SimulationConfig& c) { c.instrument.arw_rad_sqrt_s = -units::degPerSqrtHourToRadPerSqrtSec(0.003); }},
    {"gyro ARW negative", "ARW",
     [](SimulationConfig& c) { c.gyro.arw_rad_sqrt_s = -units::degPerSqrtHourToRadPerSqrtSec(0.003); }},
    {"gyro ARW NaN", "ARW", [](SimulationConfig& c) { c.gyro.arw_rad_sqrt_s = kNaN; }},
    {"gyro bias 1e4 deg/h", "gyro bias",
     [](SimulationConfig& c) { c.gyro.bias_rad_s = units::degPerHourToRadPerSec(1e4); }},
    {"bias instability negative", "bias instability",
     [](SimulationConfig& c) { c.gyro.bias_instability_rad_s = -1e-9; }},
    {"bias correlation 0", "bias correlation time", [](SimulationConfig& c) { c.gyro.bias_correlation_s = 0.0; }},
    {"flicker negative", "flicker bias instability", [](SimulationConfig& c) { c.flicker.instability_rad_s = -1e-9; }},
    {"flicker NaN", "flicker bias instability", [](SimulationConfig& c) { c.flicker.instability_rad_s = kNaN; }},
    {"flicker shortest 0", "flicker shortest correlation time",
     [](SimulationConfig& c) { c.flicker.shortest_s = 0.0; }},
    {"flicker longest below shortest", "flicker longest correlation time",
     [](SimulationConfig& c) { c.flicker.longest_s = 0.5 * c.flicker.shortest_s; }},
    {"rate random walk negative", "rate random walk",
     [](SimulationConfig& c) { c.gyro.rate_random_walk_rad_s_sqrt_s = -1e-12; }},
    {"scale-factor error 100 %", "scale-factor error", [](SimulationConfig& c) { c.gyro.scale_factor_error = 1.0; }},
    {"harmonic k = 0", "encoder periodic error",
     [](SimulationConfig& c) {
         c.table.periodic = HarmonicSeries(0.0, {{0, arcsecToRad(1), 0.0}});
     }},
    {"harmonic k = 65", "encoder periodic error",
     [](SimulationConfig& c) {
         c.table.periodic = HarmonicSeries(0.0, {{65, arcsecToRad(1), 0.0}});
     }},
    {"harmonic NaN", "encoder periodic error",
     [](SimulationConfig& c) {
         c.table.periodic = HarmonicSeries(0.0, {{1, kNaN, 0.0}});
     }},
    {"harmonic amplitude 1 deg+", "encoder periodic error",
     [](SimulationConfig& c) {
         c.table.periodic = HarmonicSeries(0.0, {{1, arcsecToRad(3000), arcsecToRad(3000)}});
     }},
    {"encoder noise negative", "encoder noise", [](SimulationConfig& c) { c.table.encoder_noise_rad = -1e-6; }},
    {"rate ripple 60 %", "rate ripple", [](SimulationConfig& c) { c.table.rate_ripple_relative = 0.6; }},
    {"ripple frequency negative", "rate ripple frequency", [](SimulationConfig& c) { c.table.rate_ripple_hz = -1.0; }},
    {"latency 2 s", "latency", [](SimulationConfig& c) { c.table.latency_s = 2.0; }},
    {"level tilt x 11 deg", "level tilt x", [](SimulationConfig& c) { c.table.level_tilt_x_rad = degToRad(11.0); }},
    {"level tilt y -11 deg", "level tilt y", [](SimulationConfig& c) { c.table.level_tilt_y_rad = degToRad(-11.0); }},
    {"acceleration 0", "acceleration", [](SimulationConfig& c) { c.table.acceleration_rad_s2 = 0.0; }},
    {"acceleration NaN", "acceleration", [](SimulationConfig& c) { c.table.acceleration_rad_s2 = kNaN; }},
};

TEST(Params, EachOutOfRangeFieldIsNamed) {
    for (const Case& c : kCases) {
        SCOPED_TRACE(c.what);
        expectNames(validatePart(c), c.field);
        SimulationConfig cfg;
        c.spoil(cfg);
        expectNames(validate(cfg), c.field);
    }
}

TEST(Params, MessageGivesTheValueInTheUnitsAPersonTyped) {
    Site s;
    s.latitude_rad = degToRad(89.5);
    const std::string e = validate(s);
    EXPECT_NE(e.find("89.5"), std::string::npos) << e;
    EXPECT_NE(e.find("deg"), std::string::npos) << e;

    Instrument in;
    in.tilt_rad = degToRad(90.0);
    EXPECT_NE(validate(in).find("90"), std::string::npos) << validate(in);

    TableErrors t;
    t.level_tilt_x_rad = degToRad(11.0);
    EXPECT_NE(validate(t).find("11"), std::string::npos) << validate(t);

    s.latitude_rad = kNaN;
    EXPECT_NE(validate(s).find("not a finite number"), std::string::npos) << validate(s);
}

TEST(Params, SessionFieldsAreNamed) {
    const Case cases[] = {
        {"duration 0", "duration", [](SimulationConfig& c) { c.duration_s = 0.0; }},
        {"duration negative", "duration", [](SimulationConfig& c) { c.duration_s = -60.0; }},
        {"duration 2 days", "duration", [](SimulationConfig& c) { c.duration_s = 2 * 86400.0; }},
        {"duration NaN", "duration", [](SimulationConfig& c) { c.duration_s = kNaN; }},
        {"direction 0", "direction", [](SimulationConfig& c) { c.direction = 0; }},
        {"direction 2", "direction", [](SimulationConfig& c) { c.direction = 2; }},
        {"azimuth NaN", "azimuth", [](SimulationConfig& c) { c.azimuth_rad = kNaN; }},
        {"azimuth inf", "azimuth", [](SimulationConfig& c) { c.azimuth_rad = kInf; }},
        {"start angle NaN", "start angle", [](SimulationConfig& c) { c.start_angle_rad = kNaN; }},
        {"temperature 200 C", "temperature", [](SimulationConfig& c) { c.temperature_c = 200.0; }},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.what);
        SimulationConfig cfg;
        c.spoil(cfg);
        expectNames(validate(cfg), c.field);
    }
}

TEST(Params, AzimuthNeedNotBeWrapped) {
    // Any finite azimuth is a valid truth; it is reported modulo 360 deg.
    SimulationConfig c;
    c.azimuth_rad = degToRad(-90.0);
    EXPECT_EQ(validate(c), "");
    c.azimuth_rad = degToRad(720.0);
    EXPECT_EQ(validate(c), "");
}

}  // namespace
