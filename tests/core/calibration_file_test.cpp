#include "core/calibration_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/paper_turntable.h"
#include "core/units.h"

namespace {

using nf::Calibration;
using nf::Harmonic;
using nf::HarmonicSeries;
using nf::units::arcsecToRad;

const std::string kPaperFile = std::string(NF_TEST_DATA_DIR) + "/paper_eq12.json";

// The paper's eq. 12, arcsec: a0 and (k, sin, cos).
constexpr double kPaperA0 = 2.0549;
struct Row {
    int k;
    double sin, cos;
};
const std::vector<Row> kPaperRows = {
    {1, -2.2607, -0.8042}, {2, 0.0953, -1.6863}, {3, -0.2602, 0.9975}, {4, 0.0083, 0.0769}, {5, 0.0693, -0.0006}};

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeText(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
}

std::string scratchDir() {
    auto dir = std::filesystem::path(testing::TempDir()) /
               ("nf_calibration_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir);
    return dir.string();
}

// A compact valid file the invalid cases are cut from.
const std::string kValid =
    R"({"format": "northfinder-calibration", "version": 1, "turntable": "T1", "date": "2016-01-01",)"
    R"( "units": "arcsec", "a0": 2.0549, "harmonics": [)"
    R"({"k": 1, "sin": -2.2607, "cos": -0.8042}, {"k": 2, "sin": 0.0953, "cos": -1.6863},)"
    R"( {"k": 3, "sin": -0.2602, "cos": 0.9975}, {"k": 4, "sin": 0.0083, "cos": 0.0769},)"
    R"( {"k": 5, "sin": 0.0693, "cos": -0.0006}]})";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

bool isOneLine(const std::string& s) { return s.find('\n') == std::string::npos && s.find('\r') == std::string::npos; }

void expectSamePaperValues(const Calibration& cal) {
    EXPECT_NEAR(cal.series.a0(), arcsecToRad(kPaperA0), 1e-15);
    ASSERT_EQ(cal.series.harmonics().size(), kPaperRows.size());
    for (std::size_t i = 0; i < kPaperRows.size(); ++i) {
        const Harmonic& h = cal.series.harmonics()[i];
        EXPECT_EQ(h.k, kPaperRows[i].k);
        EXPECT_NEAR(h.sin, arcsecToRad(kPaperRows[i].sin), 1e-15) << "k = " << h.k;
        EXPECT_NEAR(h.cos, arcsecToRad(kPaperRows[i].cos), 1e-15) << "k = " << h.k;
    }
}

// ---- the paper's turntable ---------------------------------------------------------------

TEST(CalibrationFile, PaperEq12LoadsInRadians) {
    Calibration cal;
    ASSERT_EQ(nf::readCalibrationFile(kPaperFile, cal), "");
    EXPECT_EQ(cal.turntable, "paper prototype (eq. 12)");
    EXPECT_EQ(cal.date, "2016-01-01");
    EXPECT_EQ(cal.extraJson, "{}");
    expectSamePaperValues(cal);
    // Spot check against the hand conversion: 2.0549" = 2.0549 * pi / 648000 rad.
    EXPECT_NEAR(cal.series.a0(), 2.0549 * std::numbers::pi / 648000.0, 1e-18);
    EXPECT_NEAR(cal.series.harmonics()[0].sin, -1.09602e-5, 1e-10);
    EXPECT_TRUE(cal.series.validate().empty());
}

TEST(CalibrationFile, CoresPaperTurntableErrorIsTheFile) {
    // The presets and tests take eq. 12 from core; the file holds the paper's printed figures.
    Calibration cal;
    ASSERT_EQ(nf::readCalibrationFile(kPaperFile, cal), "");
    const HarmonicSeries core = nf::paperTurntableError();
    EXPECT_NEAR(core.a0(), cal.series.a0(), 1e-18);
    ASSERT_EQ(core.harmonics().size(), cal.series.harmonics().size());
    for (std::size_t i = 0; i < core.harmonics().size(); ++i) {
        EXPECT_EQ(core.harmonics()[i].k, cal.series.harmonics()[i].k);
        EXPECT_NEAR(core.harmonics()[i].sin, cal.series.harmonics()[i].sin, 1e-18) << i;
        EXPECT_NEAR(core.harmonics()[i].cos, cal.series.harmonics()[i].cos, 1e-18) << i;
    }
}

TEST(CalibrationFile, WrittenTextKeepsTheFileDigits) {
    Calibration cal;
    ASSERT_EQ(nf::readCalibrationFile(kPaperFile, cal), "");
    std::string text = nf::calibrationToJson(cal);
    for (const char* digits : {"2.0549", "-2.2607", "-0.8042", "0.0953", "-1.6863", "-0.2602", "0.9975", "0.0083",
                               "0.0769", "0.0693", "-0.0006"})
        EXPECT_NE(text.find(std::string(": ") + digits), std::string::npos) << digits << "\n" << text;
    EXPECT_EQ(text.find("00000000"), std::string::npos) << text;
    EXPECT_NE(text.find("\"format\": \"northfinder-calibration\""), std::string::npos);
    EXPECT_NE(text.find("\"units\": \"arcsec\""), std::string::npos);
    EXPECT_LT(text.find("\"format\""), text.find("\"harmonics\""));  // a readable order, not alphabetical
}

TEST(CalibrationFile, RoundTripThroughTextAndDisk) {
    Calibration cal;
    ASSERT_EQ(nf::readCalibrationFile(kPaperFile, cal), "");
    Calibration again;
    ASSERT_EQ(nf::parseCalibration(nf::calibrationToJson(cal), again), "");
    expectSamePaperValues(again);
    EXPECT_EQ(again.turntable, cal.turntable);
    EXPECT_EQ(again.date, cal.date);

    std::string path = scratchDir() + "/copy.json";
    ASSERT_EQ(nf::writeCalibrationFile(path, cal), "");
    EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
    Calibration fromDisk;
    ASSERT_EQ(nf::readCalibrationFile(path, fromDisk), "");
    expectSamePaperValues(fromDisk);
    EXPECT_EQ(nf::calibrationToJson(fromDisk), nf::calibrationToJson(cal));
}

// The hostile test's file: "sin" twice in a harmonic gave 277.02 deg instead of 228.24 deg.
TEST(CalibrationFile, DuplicateKeysAreRefusedNamingTheKeyAndItsPlace) {
    Calibration cal;
    cal.series = HarmonicSeries(arcsecToRad(1.0), {});
    const Calibration before = cal;
    EXPECT_EQ(nf::parseCalibration(replaced(kValid, R"("sin": -2.2607)", R"("sin": -2.2607, "sin": 9.0)"), cal),
              "duplicate key \"sin\" in harmonics[0]");
    EXPECT_EQ(nf::parseCalibration(replaced(kValid, R"({"k": 3,)", R"({"k": 3, "k": 3,)"), cal),
              "duplicate key \"k\" in harmonics[2]");
    EXPECT_EQ(nf::parseCalibration(replaced(kValid, R"("version": 1,)", R"("version": 1, "version": 1,)"), cal),
              "duplicate key \"version\" in top level");
    EXPECT_EQ(cal.series.a0(), before.series.a0());  // refused: nothing changed
    // The same key in different objects is no duplicate.
    EXPECT_EQ(nf::parseCalibration(kValid, cal), "");
}

TEST(CalibrationFile, OptionalFields) {
    Calibration cal;
    std::string minimal =
        R"({"format":"northfinder-calibration","version":1,"units":"arcsec","harmonics":[{"k":2,"sin":1,"cos":0}]})";
    ASSERT_EQ(nf::parseCalibration(minimal, cal), "");
    EXPECT_EQ(cal.series.a0(), 0.0);
    EXPECT_EQ(cal.turntable, "");
    EXPECT_EQ(cal.date, "");
    ASSERT_EQ(cal.series.harmonics().size(), 1u);
    EXPECT_NEAR(cal.series.harmonics()[0].sin, arcsecToRad(1.0), 1e-18);

    std::string empty = R"({"format":"northfinder-calibration","version":1,"units":"arcsec","a0":-1.5,"harmonics":[]})";
    ASSERT_EQ(nf::parseCalibration(empty, cal), "");
    EXPECT_TRUE(cal.series.harmonics().empty());
    EXPECT_NEAR(cal.series.a0(), arcsecToRad(-1.5), 1e-18);
}

TEST(CalibrationFile, CalendarDates) {
    for (const char* good : {"2016-02-29", "2000-02-29", "1999-12-31", "2024-04-30", "0001-01-01"}) {
        Calibration cal;
        EXPECT_EQ(nf::parseCalibration(replaced(kValid, "2016-01-01", good), cal), "") << good;
        EXPECT_EQ(cal.date, good);
    }
    for (const char* bad :
         {"2015-02-29", "1900-02-29", "2016-04-31", "2016-13-01", "2016-00-10", "2016-01-00", "2016-01-32"}) {
        Calibration cal;
        std::string e = nf::parseCalibration(replaced(kValid, "2016-01-01", bad), cal);
        EXPECT_NE(e.find("date: "), std::string::npos) << bad;
        EXPECT_NE(e.find("not a calendar date"), std::string::npos) << e;
    }
    for (const char* bad :
         {"2016-1-1", "16-01-01", "2016/01/01", "2016-01-01T00:00", " 2016-01-01", "", "yyyy-mm-dd", "+016-01-01"}) {
        Calibration cal;
        std::string e = nf::parseCalibration(replaced(kValid, "2016-01-01", bad), cal);
        EXPECT_EQ(e.rfind("date: expected YYYY-MM-DD", 0), 0u) << bad << " -> " << e;
    }
}

// ---- refusals ------------------------------------------------------------------------------

struct BadCase {
    std::string text;
    std::string expected;  // a substring of the message, always starting with the field path
};

std::vector<BadCase> badCases() {
    const std::string h2sin = R"("sin": -0.2602)";
    const std::string h0k = R"({"k": 1,)";
    return {
        {"", "not valid JSON"},
        {"{", "not valid JSON"},
        {kValid + "x", "not valid JSON"},
        {"[1, 2]", "top level: expected a JSON object"},
        {"42", "top level: expected a JSON object"},
        {replaced(kValid, R"("format": "northfinder-calibration", )", ""), "format: missing"},
        {replaced(kValid, "northfinder-calibration", "other"), "format: expected \"northfinder-calibration\""},
        {replaced(kValid, R"("version": 1)", R"("version": 2)"), "version: 2 is not supported"},
        {replaced(kValid, R"("version": 1)", R"("version": 1000)"), "version: 1000 is not supported"},
        {replaced(kValid, R"("version": 1)", R"("version": -1)"), "version: -1 is not supported"},
        {replaced(kValid, R"("version": 1)", R"("version": "1")"), "version: expected the integer 1"},
        {replaced(kValid, R"("version": 1)", R"("version": 1.0)"), "version: expected the integer 1"},
        {replaced(kValid, R"("version": 1, )", ""), "version: missing"},
        {replaced(kValid, R"("units": "arcsec")", R"("units": "deg")"), "units: expected \"arcsec\""},
        {replaced(kValid, R"("units": "arcsec", )", ""), "units: missing"},
        {replaced(kValid, R"("a0": 2.0549)", R"("a0": "2.0549")"), "a0: not a finite number"},
        {replaced(kValid, R"("a0": 2.0549)", R"("a0": null)"), "a0: not a finite number"},
        {replaced(kValid, R"("a0": 2.0549)", R"("a0": 1e999)"), "a0: not a finite number"},
        {replaced(kValid, R"("a0": 2.0549)", R"("a0": 3600)"), "a0: |value| must be below 3600 arcsec"},
        {replaced(kValid, R"("a0": 2.0549)", R"("a0": -3600.5)"), "a0: |value| must be below 3600 arcsec"},
        {replaced(kValid, R"("turntable": "T1")", R"("turntable": 5)"), "turntable: expected a string"},
        {replaced(kValid, R"("date": "2016-01-01")", R"("date": 20160101)"), "date: expected a string"},
        {replaced(kValid, R"("date": "2016-01-01")", R"("date": "2016-02-30")"),
         "date: 2016-02-30 is not a calendar date"},
        {R"({"format":"northfinder-calibration","version":1,"units":"arcsec"})", "harmonics: missing"},
        {R"({"format":"northfinder-calibration","version":1,"units":"arcsec","harmonics":{}})",
         "harmonics: expected an array"},
        {R"({"format":"northfinder-calibration","version":1,"units":"arcsec","harmonics":[1]})",
         "harmonics[0]: expected an object"},
        {replaced(kValid, h2sin, R"("sin": "abc")"), "harmonics[2].sin: not a finite number"},
        {replaced(kValid, h2sin, R"("sin": -1e400)"), "harmonics[2].sin: not a finite number"},
        {replaced(kValid, h2sin, R"("sin": [1])"), "harmonics[2].sin: not a finite number"},
        {replaced(kValid, h2sin, R"("sin": 3600.0)"), "harmonics[2].sin: |value| must be below 3600 arcsec"},
        {replaced(kValid, h2sin, R"("zin": -0.2602)"), "harmonics[2].sin: missing"},
        {replaced(kValid, R"("cos": -0.8042)", R"("cos": true)"), "harmonics[0].cos: not a finite number"},
        {replaced(kValid, R"("cos": -0.0006)", R"("cos": -5000)"), "harmonics[4].cos: |value| must be below 3600"},
        {replaced(kValid, R"(, "cos": 0.0769)", ""), "harmonics[3].cos: missing"},
        {replaced(kValid, h0k, "{"), "harmonics[0].k: missing"},
        {replaced(kValid, h0k, R"({"k": 0,)"), "harmonics[0].k: must be an integer from 1 to 64"},
        {replaced(kValid, h0k, R"({"k": 65,)"), "harmonics[0].k: must be an integer from 1 to 64"},
        {replaced(kValid, h0k, R"({"k": -1,)"), "harmonics[0].k: must be an integer from 1 to 64"},
        {replaced(kValid, h0k, R"({"k": 1.5,)"), "harmonics[0].k: must be an integer from 1 to 64"},
        {replaced(kValid, h0k, R"({"k": "1",)"), "harmonics[0].k: must be an integer from 1 to 64"},
        {replaced(kValid, h0k, R"({"k": 18446744073709551615,)"), "harmonics[0].k: must be an integer from 1 to 64"},
        {replaced(kValid, h0k, R"({"k": 99999999999999999999999,)"), "harmonics[0].k: must be an integer from 1 to 64"},
        {replaced(kValid, h0k, R"({"k": 4294967297,)"), "harmonics[0].k: must be an integer from 1 to 64"},
        {replaced(kValid, R"({"k": 4,)", R"({"k": 2,)"), "harmonics: k = 2 appears twice"},
    };
}

TEST(CalibrationFile, EachInvalidCaseNamesTheField) {
    for (const BadCase& c : badCases()) {
        Calibration cal;
        cal.turntable = "untouched";
        std::string e = nf::parseCalibration(c.text, cal);
        ASSERT_FALSE(e.empty()) << c.text;
        EXPECT_NE(e.find(c.expected), std::string::npos) << "expected \"" << c.expected << "\" got \"" << e << "\"";
        EXPECT_TRUE(isOneLine(e)) << e;
        EXPECT_EQ(cal.turntable, "untouched") << "output modified on failure";
    }
}

TEST(CalibrationFile, OverflowingNumbersNameTheirField) {
    Calibration cal;
    std::string e = nf::parseCalibration(replaced(kValid, R"("cos": 0.0769)", R"("cos": 1e309)"), cal);
    EXPECT_EQ(e.rfind("harmonics[3].cos: not a finite number", 0), 0u) << e;
    e = nf::parseCalibration(replaced(kValid, R"("a0": 2.0549)", R"("a0": -1)" + std::string(400, '0')), cal);
    EXPECT_EQ(e.rfind("a0: not a finite number", 0), 0u) << e;
    EXPECT_LT(e.size(), 300u) << e;
    e = nf::parseCalibration(replaced(kValid, R"("turntable": "T1")", R"("x": {"y": [0, [2e400]]})"), cal);
    EXPECT_EQ(e.rfind("x.y[1][0]: not a finite number", 0), 0u) << e;
    e = nf::parseCalibration("[1, 1e999]", cal);
    EXPECT_EQ(e.rfind("top level[1]: not a finite number", 0), 0u) << e;
}

TEST(CalibrationFile, DeepNestingIsRefusedNotRecursedInto) {
    Calibration cal;
    const std::string deep = std::string(200000, '[') + std::string(200000, ']');
    std::string e = nf::parseCalibration(replaced(kValid, R"("turntable": "T1")", R"("junk": )" + deep), cal);
    EXPECT_NE(e.find("junk"), std::string::npos) << e;
    EXPECT_NE(e.find("nested deeper than"), std::string::npos) << e;
    EXPECT_LT(e.size(), 300u) << e;
    e = nf::parseCalibration(std::string(500000, '['), cal);
    EXPECT_EQ(e.rfind("top level", 0), 0u) << e;
    EXPECT_NE(e.find("nested deeper than"), std::string::npos) << e;

    // Moderate nesting inside an unknown key is an ordinary extra.
    const std::string fine = std::string(20, '[') + std::string(20, ']');
    ASSERT_EQ(nf::parseCalibration(replaced(kValid, R"("turntable": "T1")", R"("junk": )" + fine), cal), "");
    EXPECT_NE(cal.extraJson.find(fine), std::string::npos);

    // A deep extraJson set in code is ignored rather than recursed into.
    cal.extraJson = std::string(100000, '[') + std::string(100000, ']');
    EXPECT_EQ(nf::calibrationToJson(cal).find("[[[["), std::string::npos);
}

TEST(CalibrationFile, DuplicateMessageNamesBothEntries) {
    Calibration cal;
    std::string e = nf::parseCalibration(replaced(kValid, R"({"k": 5,)", R"({"k": 3,)"), cal);
    EXPECT_EQ(e, "harmonics: k = 3 appears twice (harmonics[2] and harmonics[4])");
}

// ---- unknown keys ---------------------------------------------------------------------------

const std::string kWithExtras =
    R"({"format": "northfinder-calibration", "version": 1, "operator": "J. Doe",)"
    R"( "units": "arcsec", "fit": {"rms_arcsec": 0.12, "turns": [3, 4]},)"
    R"( "harmonics": [{"k": 2, "sin": 0.5, "cos": 0.25, "note": "suspect", "sigma": [0.01, 0.02]},)"
    R"( {"k": 1, "sin": -1, "cos": 1}], "zz_last": null})";

TEST(CalibrationFile, UnknownKeysAreKept) {
    Calibration cal;
    ASSERT_EQ(nf::parseCalibration(kWithExtras, cal), "");
    EXPECT_NE(cal.extraJson.find(R"("operator":"J. Doe")"), std::string::npos) << cal.extraJson;
    EXPECT_NE(cal.extraJson.find(R"("fit":{"rms_arcsec":0.12,"turns":[3,4]})"), std::string::npos) << cal.extraJson;
    EXPECT_NE(cal.extraJson.find(R"("zz_last":null)"), std::string::npos) << cal.extraJson;
    EXPECT_NE(cal.extraJson.find(R"("harmonics":{"2":{"note":"suspect","sigma":[0.01,0.02]}})"), std::string::npos)
        << cal.extraJson;
    EXPECT_EQ(cal.extraJson.find("\"format\""), std::string::npos);
}

// The in-situ fit's additions are typed fields; every key this program does not know, at the
// top level, in a harmonic entry and in the procedure, comes back from a round trip.
TEST(CalibrationFile, TypedAdditionsAndUnknownKeysRoundTrip) {
    const std::string text =
        R"({"format": "northfinder-calibration", "version": 1, "units": "arcsec", "a0": 1,)"
        R"( "harmonics": [{"k": 1, "sin": -1, "cos": 1, "sin_sigma": 0.03, "cos_sigma": 0.04, "note": "x"},)"
        R"( {"k": 2, "sin": 0.5, "cos": 0.25, "sin_sigma": 0.5}],)"
        R"( "procedure": {"method": "gyro-reversal", "order": 2, "latitude_deg": 30, "rig": "B"},)"
        R"( "source_sessions": ["11", "12"], "station": {"id": "S7"}})";
    Calibration cal;
    ASSERT_EQ(nf::parseCalibration(text, cal), "");
    ASSERT_EQ(cal.sigmas.size(), 1u);  // k = 2 has only one sigma: not a standard error pair
    EXPECT_EQ(cal.sigmas[0].k, 1);
    EXPECT_NEAR(cal.sigmas[0].sin, arcsecToRad(0.03), 1e-18);
    EXPECT_NEAR(cal.sigmas[0].cos, arcsecToRad(0.04), 1e-18);
    ASSERT_TRUE(cal.procedure.has_value());
    EXPECT_EQ(cal.procedure->method, "gyro-reversal");
    EXPECT_EQ(cal.procedure->order, 2);
    EXPECT_NEAR(cal.procedure->latitude_rad, 30.0 * std::numbers::pi / 180.0, 1e-15);
    EXPECT_EQ(cal.sourceSessions, (std::vector<std::string>{"11", "12"}));
    // Only the unknown keys are left as JSON.
    EXPECT_NE(cal.extraJson.find(R"("station":{"id":"S7"})"), std::string::npos) << cal.extraJson;
    EXPECT_NE(cal.extraJson.find(R"("rig":"B")"), std::string::npos) << cal.extraJson;
    EXPECT_EQ(cal.extraJson.find("cos_sigma"), std::string::npos) << cal.extraJson;
    EXPECT_EQ(cal.extraJson.find("source_sessions"), std::string::npos) << cal.extraJson;

    const std::string written = nf::calibrationToJson(cal);
    Calibration back;
    ASSERT_EQ(nf::parseCalibration(written, back), "");
    EXPECT_EQ(back.sigmas, cal.sigmas);
    ASSERT_TRUE(back.procedure.has_value());
    EXPECT_EQ(back.procedure->order, 2);
    EXPECT_EQ(back.sourceSessions, cal.sourceSessions);
    EXPECT_EQ(back.extraJson, cal.extraJson);
    for (const char* kept : {R"("station": {)", R"("rig": "B")", R"("note": "x")", R"("sin_sigma": 0.5)",
                             R"("cos_sigma": 0.04)", R"("source_sessions": [)"})
        EXPECT_NE(written.find(kept), std::string::npos) << kept << "\n" << written;
    EXPECT_EQ(nf::calibrationToJson(back), written);  // a fixed point: nothing drifts on rewrite
}

TEST(CalibrationFile, UnknownKeysRoundTrip) {
    Calibration cal;
    ASSERT_EQ(nf::parseCalibration(kWithExtras, cal), "");
    std::string text = nf::calibrationToJson(cal);
    EXPECT_NE(text.find(R"("operator": "J. Doe")"), std::string::npos) << text;
    EXPECT_NE(text.find(R"("note": "suspect")"), std::string::npos) << text;
    EXPECT_NE(text.find("\"rms_arcsec\": 0.12"), std::string::npos) << text;

    Calibration again;
    ASSERT_EQ(nf::parseCalibration(text, again), "") << text;
    EXPECT_EQ(again.extraJson, cal.extraJson);
    EXPECT_EQ(nf::calibrationToJson(again), text);

    std::string path = scratchDir() + "/extras.json";
    ASSERT_EQ(nf::writeCalibrationFile(path, cal), "");
    Calibration fromDisk;
    ASSERT_EQ(nf::readCalibrationFile(path, fromDisk), "");
    EXPECT_EQ(fromDisk.extraJson, cal.extraJson);
}

TEST(CalibrationFile, ExtraJsonCannotOverrideKnownFields) {
    Calibration cal;
    ASSERT_EQ(nf::readCalibrationFile(kPaperFile, cal), "");
    cal.extraJson = R"({"format": "evil", "version": 7, "units": "deg", "a0": 99, "mine": 1})";
    Calibration again;
    ASSERT_EQ(nf::parseCalibration(nf::calibrationToJson(cal), again), "");
    expectSamePaperValues(again);
    EXPECT_EQ(again.extraJson, R"({"mine":1})");
}

TEST(CalibrationFile, CalibrationBuiltInCodeSerialises) {
    Calibration cal;
    cal.series = HarmonicSeries(arcsecToRad(1.0), {{3, arcsecToRad(0.5), arcsecToRad(-0.25)}});
    cal.extraJson = "";
    Calibration again;
    ASSERT_EQ(nf::parseCalibration(nf::calibrationToJson(cal), again), "");
    EXPECT_EQ(again.extraJson, "{}");
    ASSERT_EQ(again.series.harmonics().size(), 1u);
    EXPECT_EQ(again.series.harmonics()[0].k, 3);
    EXPECT_NEAR(again.series.harmonics()[0].cos, arcsecToRad(-0.25), 1e-18);
}

// ---- files ------------------------------------------------------------------------------------

TEST(CalibrationFile, MissingDirectoryAndBadFilesNameThePath) {
    Calibration cal;
    std::string dir = scratchDir();
    std::string missing = dir + "/no_such.json";
    std::string e = nf::readCalibrationFile(missing, cal);
    EXPECT_NE(e.find(missing), std::string::npos) << e;
    EXPECT_NE(e.find("no such file"), std::string::npos) << e;

    e = nf::readCalibrationFile(dir, cal);
    EXPECT_NE(e.find(dir), std::string::npos) << e;
    EXPECT_NE(e.find("directory"), std::string::npos) << e;

    std::string broken = dir + "/broken.json";
    writeText(broken, replaced(kValid, R"("sin": 0.0953)", R"("sin": "x")"));
    e = nf::readCalibrationFile(broken, cal);
    EXPECT_NE(e.find(broken), std::string::npos) << e;
    EXPECT_NE(e.find("harmonics[1].sin: not a finite number"), std::string::npos) << e;
}

TEST(CalibrationFile, SizeLimitIsOneMebibyte) {
    std::string dir = scratchDir();
    std::string atLimit = kValid;
    atLimit.append((1u << 20) - atLimit.size(), ' ');
    ASSERT_EQ(atLimit.size(), 1u << 20);
    writeText(dir + "/at_limit.json", atLimit);
    Calibration cal;
    EXPECT_EQ(nf::readCalibrationFile(dir + "/at_limit.json", cal), "");

    writeText(dir + "/too_big.json", atLimit + " ");
    std::string e = nf::readCalibrationFile(dir + "/too_big.json", cal);
    EXPECT_NE(e.find(dir + "/too_big.json"), std::string::npos) << e;
    EXPECT_NE(e.find("larger than 1 MiB"), std::string::npos) << e;
}

TEST(CalibrationFile, WriteRefusesWhatCouldNotBeReadBack) {
    std::string dir = scratchDir();
    Calibration cal;
    cal.series = HarmonicSeries(0.0, {{1, std::nan(""), 0.0}});
    std::string path = dir + "/nan.json";
    std::string e = nf::writeCalibrationFile(path, cal);
    EXPECT_NE(e.find(path), std::string::npos) << e;
    EXPECT_NE(e.find("harmonics[0].sin"), std::string::npos) << e;
    EXPECT_FALSE(std::filesystem::exists(path));

    cal.series = HarmonicSeries(arcsecToRad(4000.0), {});
    EXPECT_NE(nf::writeCalibrationFile(path, cal).find("a0: |value| must be below 3600"), std::string::npos);

    cal.series = HarmonicSeries();
    cal.date = "yesterday";
    EXPECT_NE(nf::writeCalibrationFile(path, cal).find("date: expected YYYY-MM-DD"), std::string::npos);

    cal.date.clear();
    cal.extraJson = "[not an object";
    EXPECT_NE(nf::writeCalibrationFile(path, cal).find("extraJson"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(path));

    cal.extraJson = "{}";
    std::string unwritable = dir + "/no/such/dir/cal.json";
    e = nf::writeCalibrationFile(unwritable, cal);
    EXPECT_NE(e.find(unwritable), std::string::npos) << e;
}

// ---- randomised corruption ---------------------------------------------------------------------

const std::vector<std::string> kPrefixes = {"not valid JSON", "top level", "format",    "version",      "units", "a0",
                                            "turntable",      "date",      "harmonics", "duplicate key"};

bool startsWithKnownField(const std::string& e) {
    for (const std::string& p : kPrefixes)
        if (e.rfind(p, 0) == 0) return true;
    return false;
}

bool isNumberChar(char c) { return (c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-'; }

// Where the JSON number literals are (also the ones inside strings such as the date: that
// is a corruption too).
std::vector<std::pair<std::size_t, std::size_t>> numberSpans(const std::string& t) {
    std::vector<std::pair<std::size_t, std::size_t>> spans;
    for (std::size_t i = 0; i < t.size();) {
        bool digitAhead =
            (t[i] >= '0' && t[i] <= '9') || (t[i] == '-' && i + 1 < t.size() && t[i + 1] >= '0' && t[i + 1] <= '9');
        if (!digitAhead) {
            ++i;
            continue;
        }
        std::size_t start = i++;
        while (i < t.size() && isNumberChar(t[i])) ++i;
        spans.emplace_back(start, i - start);
    }
    return spans;
}

class Mutator {
public:
    explicit Mutator(std::uint32_t seed) : rng_(seed) {}

    std::string mutate(const std::string& text) {
        switch (pick(7)) {
        case 0: return flipByte(text);
        case 1: return text.substr(0, pick(text.size()));
        case 2: return replaceNumber(text);
        case 3: return eraseSpan(text);
        case 4: return insertByte(text);
        case 5: return duplicateSpan(text);
        default: return mutate(mutate(text));
        }
    }

private:
    std::size_t pick(std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }

    std::string flipByte(std::string t) {
        if (!t.empty()) t[pick(t.size())] = static_cast<char>(pick(256));
        return t;
    }
    std::string eraseSpan(std::string t) {
        std::size_t at = pick(t.size());
        return t.erase(at, 1 + pick(8));
    }
    std::string insertByte(std::string t) {
        static const std::string kInteresting = "{}[]\":,-.0123456789eE \\\x00\xff\xc2";
        char c = pick(2) ? kInteresting[pick(kInteresting.size())] : static_cast<char>(pick(256));
        return t.insert(pick(t.size() + 1), 1, c);
    }
    std::string duplicateSpan(std::string t) {
        std::size_t at = pick(t.size());
        std::string span = t.substr(at, 1 + pick(40));
        return t.insert(pick(t.size() + 1), span);
    }
    std::string replaceNumber(const std::string& t) {
        static const std::vector<std::string> kReplacements = {"\"1\"",
                                                               "\"NaN\"",
                                                               "NaN",
                                                               "Infinity",
                                                               "-Infinity",
                                                               "1e999",
                                                               "-1e999",
                                                               "1e308",
                                                               "-1e308",
                                                               "3599.9999",
                                                               "3600",
                                                               "-3600",
                                                               "18446744073709551616",
                                                               "-9223372036854775809",
                                                               "0",
                                                               "-0",
                                                               "64",
                                                               "65",
                                                               "null",
                                                               "true",
                                                               "[]",
                                                               "{}",
                                                               "1.5",
                                                               "\"\"",
                                                               "4.9e-324",
                                                               "99999999999999999999999999999"};
        std::vector<std::pair<std::size_t, std::size_t>> spans = numberSpans(t);
        if (spans.empty()) return t;
        auto [at, len] = spans[pick(spans.size())];
        std::string out = t;
        return out.replace(at, len, kReplacements[pick(kReplacements.size())]);
    }

    std::mt19937 rng_;
};

TEST(CalibrationFile, RandomCorruptionsNeverCrash) {
    const std::string base = readText(kPaperFile);
    ASSERT_FALSE(base.empty());
    Mutator mutator(0xC0FFEEu);
    int parsed = 0, refused = 0;
    constexpr int kRuns = 4000;
    for (int i = 0; i < kRuns; ++i) {
        std::string text = mutator.mutate(base);
        Calibration cal;
        std::string e = nf::parseCalibration(text, cal);
        if (e.empty()) {
            ++parsed;
            ASSERT_TRUE(cal.series.validate().empty()) << text;
            for (const Harmonic& h : cal.series.harmonics()) {
                ASSERT_TRUE(h.k >= 1 && h.k <= 64);
                ASSERT_LT(std::fabs(h.sin), arcsecToRad(3600.0));
                ASSERT_LT(std::fabs(h.cos), arcsecToRad(3600.0));
            }
            // Whatever was accepted must survive a write/read cycle unchanged.
            std::string written = nf::calibrationToJson(cal);
            Calibration again;
            ASSERT_EQ(nf::parseCalibration(written, again), "") << written;
            ASSERT_EQ(nf::calibrationToJson(again), written);
        } else {
            ++refused;
            ASSERT_TRUE(isOneLine(e)) << e;
            ASSERT_LT(e.size(), 400u) << e;
            ASSERT_TRUE(startsWithKnownField(e)) << e;
        }
    }
    EXPECT_EQ(parsed + refused, kRuns);
    EXPECT_GT(refused, kRuns / 4);  // the mutations do bite
    EXPECT_GT(parsed, 0);           // and some are harmless (whitespace, digits)
}

}  // namespace
