// The one serialisation of an Instrument (the .nfr header's "instrument" object, and the
// archive's instrument_json column).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/recording/header_json.h"

namespace nf {
namespace {

Instrument sampleInstrument() {
    Instrument in;
    in.tilt_rad = 0.51;
    in.scale_factor_rad = 2.5e-6;
    in.sample_rate_hz = 2000.0;
    in.counts_per_turn = 1 << 20;
    in.table_rate_rad_s = 0.2;
    in.arw_rad_sqrt_s = 1.5e-6;
    return in;
}

TEST(InstrumentJson, RoundTripsEveryField) {
    const Instrument in = sampleInstrument();
    Instrument back;
    ASSERT_EQ(instrumentFromJson(instrumentToJson(in), back), "");
    EXPECT_EQ(back.tilt_rad, in.tilt_rad);
    EXPECT_EQ(back.scale_factor_rad, in.scale_factor_rad);
    EXPECT_EQ(back.sample_rate_hz, in.sample_rate_hz);
    EXPECT_EQ(back.counts_per_turn, in.counts_per_turn);
    EXPECT_EQ(back.table_rate_rad_s, in.table_rate_rad_s);
    EXPECT_EQ(back.arw_rad_sqrt_s, in.arw_rad_sqrt_s);
}

TEST(InstrumentJson, IsTheHeadersInstrumentObject) {
    RecordingHeader h;
    h.instrument = sampleInstrument();
    const auto header = nlohmann::json::parse(headerToJson(h));
    EXPECT_EQ(nlohmann::json::parse(instrumentToJson(h.instrument)), header.at("instrument"));
    EXPECT_EQ(instrumentToJson(h.instrument).find('\n'), std::string::npos);  // compact: one column
}

TEST(InstrumentJson, ReadsWhatTheArchiveWroteBefore) {
    // Qt's QJsonDocument wrote whole doubles without a fraction ("1000"); an older row may lack keys.
    Instrument out;
    out.arw_rad_sqrt_s = 7e-7;
    ASSERT_EQ(instrumentFromJson(R"({"tilt_rad":0.5,"scale_factor_rad_per_pulse":2e-6,"sample_rate_hz":1000,)"
                                 R"("counts_per_turn":16777216,"table_rate_rad_s":0.17})",
                                 out),
              "");
    EXPECT_EQ(out.tilt_rad, 0.5);
    EXPECT_EQ(out.sample_rate_hz, 1000.0);
    EXPECT_EQ(out.counts_per_turn, 16777216);
    EXPECT_EQ(out.arw_rad_sqrt_s, 7e-7);  // missing: kept
}

TEST(InstrumentJson, RefusesBadTextAndChangesNothing) {
    Instrument out = sampleInstrument();
    EXPECT_EQ(instrumentFromJson(R"({"tilt_rad":"high"})", out), "instrument.tilt_rad: not a finite number");
    EXPECT_EQ(instrumentFromJson(R"({"counts_per_turn":1.5})", out),
              "instrument.counts_per_turn: must be an integer from -9223372036854775808 to 9223372036854775807");
    EXPECT_EQ(instrumentFromJson("[1]", out), "instrument: expected an object");
    EXPECT_NE(instrumentFromJson("{", out).find("instrument JSON"), std::string::npos);
    EXPECT_EQ(out.tilt_rad, sampleInstrument().tilt_rad);
    EXPECT_EQ(out.counts_per_turn, sampleInstrument().counts_per_turn);
}

}  // namespace
}  // namespace nf
