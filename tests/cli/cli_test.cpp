// End-to-end tests of the built northfinder-cli: each test runs the real executable in a
// fresh temporary directory and checks its exit code, stdout (JSON where asked) and stderr.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kPi = std::numbers::pi;
constexpr double kEarthRate = 7.2921150e-5;  // rad/s, as in docs/design.md §2

struct Result {
    int code = -1;
    std::string out, err;
};

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::size_t lineCount(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

bool contains(const std::string& haystack, const std::string& needle) {
    return haystack.find(needle) != std::string::npos;
}

// The CLI promises that every error is one clear line on stderr.
#define EXPECT_ONE_LINE(text)                                                           \
    do {                                                                                \
        EXPECT_EQ(lineCount(text), 1u) << "stderr:\n" << (text);                        \
        EXPECT_FALSE((text).empty() || (text).back() != '\n') << "stderr:\n" << (text); \
    } while (0)

class Cli : public ::testing::Test {
protected:
    void SetUp() override {
        std::string tmpl = (fs::temp_directory_path() / "nf_cli_test_XXXXXX").string();
        ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
        dir_ = tmpl;
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }

    fs::path path(const std::string& name) const { return dir_ / name; }

    void write(const std::string& name, const std::string& content) const {
        std::ofstream(path(name), std::ios::binary) << content;
    }

    // Runs the CLI with `args` (already shell-quoted where needed) in the test directory.
    Result run(const std::string& args) const {
        const fs::path out = dir_ / ".stdout", err = dir_ / ".stderr";
        const std::string cmd = "cd '" + dir_.string() + "' && '" NF_BIN_DIR "/northfinder-cli' " + args + " >'" +
                                out.string() + "' 2>'" + err.string() + "' </dev/null";
        const int status = std::system(cmd.c_str());
        Result r;
        r.code = (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
        r.out = readFile(out);
        r.err = readFile(err);
        fs::remove(out);
        fs::remove(err);
        return r;
    }

    // Runs a command that must succeed and print one JSON object.
    json runJson(const std::string& args) const {
        const Result r = run(args + " --json");
        EXPECT_EQ(r.code, 0) << args << "\nstderr: " << r.err;
        try {
            return json::parse(r.out);
        } catch (const json::exception& e) {
            ADD_FAILURE() << args << ": stdout is not one JSON object (" << e.what() << "):\n" << r.out;
            return json::object();
        }
    }

    void simulateTo(const std::string& args, const std::string& file) const {
        const Result r = run("simulate " + args + " --out " + file);
        ASSERT_EQ(r.code, 0) << r.err;
        ASSERT_TRUE(fs::exists(path(file)));
        EXPECT_EQ(r.err, "");
    }

    fs::path dir_;
};

double num(const json& j, const char* key) {
    if (!j.contains(key) || !j[key].is_number()) {
        ADD_FAILURE() << "missing numeric key " << key << " in " << j.dump();
        return std::nan("");
    }
    return j[key].get<double>();
}

// ---- program level ---------------------------------------------------------------------

TEST_F(Cli, VersionIsNameAndVersion) {
    const Result r = run("--version");
    EXPECT_EQ(r.code, 0);
    EXPECT_TRUE(std::regex_match(r.out, std::regex("northfinder-cli [0-9]+\\.[0-9]+\\.[0-9]+\n"))) << r.out;
    EXPECT_EQ(r.err, "");
}

TEST_F(Cli, NoArgumentsPrintsUsageOnStderr) {
    const Result r = run("");
    EXPECT_NE(r.code, 0);
    EXPECT_EQ(r.out, "");
    EXPECT_TRUE(contains(r.err, "Usage")) << r.err;
    for (const char* command : {"simulate", "find", "analyze"}) EXPECT_TRUE(contains(r.err, command)) << command;
}

TEST_F(Cli, UnknownCommandIsOneLineAndExitCode2) {
    const Result r = run("frobnicate");
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_ONE_LINE(r.err);
    EXPECT_TRUE(contains(r.err, "frobnicate")) << r.err;
}

TEST_F(Cli, EachSubcommandHasHelp) {
    const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
        {"simulate",
         {"--azimuth", "--duration", "--latitude", "--rate", "--encoder-harmonic", "--calibration", "--reverse",
          "--seed", "--arw", "--out"}},
        {"find",
         {"--simulate", "--calibration", "--no-bias-term", "--whole-turns", "--latitude", "--tilt", "--scale-factor",
          "--sample-rate", "--json"}},
        {"analyze bias", {"--calibration", "--encoder-harmonic", "--latitude", "--tilt", "--rate", "--json"}},
        {"analyze crlb", {"--arw", "--duration", "--latitude", "--tilt", "--json"}},
    };
    for (const auto& [command, options] : cases) {
        SCOPED_TRACE(command);
        const Result r = run(command + " --help");
        EXPECT_EQ(r.code, 0);
        EXPECT_EQ(r.err, "");
        for (const std::string& o : options) EXPECT_TRUE(contains(r.out, o)) << o << " not in:\n" << r.out;
    }
}

// ---- find on recordings ----------------------------------------------------------------

TEST_F(Cli, SimulateThenFindBinaryRecording) {
    simulateTo("--azimuth 100 --duration 60", "rec.nfr");
    const json j = runJson("find rec.nfr");
    for (const char* key : {"azimuth_deg", "sigma_deg", "samples", "turns", "compensated", "earth_rate_ratio",
                            "residual_rms", "dropped_samples", "error_arcsec", "reversal"})
        EXPECT_TRUE(j.contains(key)) << key;
    const double az = num(j, "azimuth_deg");
    EXPECT_NEAR(az, 100.0, 0.01);  // noise-free: pulse quantisation only
    EXPECT_EQ(j.value("compensated", true), false);
    EXPECT_EQ(j.value("reversal", true), false);
    EXPECT_NEAR(num(j, "earth_rate_ratio"), 1.0, 1e-3);
    EXPECT_EQ(num(j, "dropped_samples"), 0.0);
    // 60001 samples are 60000 increments.
    EXPECT_EQ(num(j, "samples") + j.value("excluded_increments", 0.0), 60000.0);
    EXPECT_NEAR(num(j, "turns"), 60.0 * 10.0 / 360.0, 1e-3);
    EXPECT_GT(num(j, "sigma_deg"), 0.0);
    // Noise-free, the residual is the differenced pulse quantisation: below one pulse (0.466").
    EXPECT_GT(num(j, "residual_rms"), 0.0);
    EXPECT_LT(num(j, "residual_rms"), 0.466);
    // The truth comes from the recording's header; the error is consistent with it.
    EXPECT_EQ(num(j, "truth_azimuth_deg"), 100.0);
    EXPECT_NEAR(num(j, "error_arcsec"), (az - 100.0) * 3600.0, 1e-6);
}

TEST_F(Cli, HumanReadableResultShowsDegreesDmsAndMils) {
    simulateTo("--azimuth 100 --duration 60", "rec.nfr");
    const Result r = run("find rec.nfr");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_TRUE(contains(r.out, "100.000")) << r.out;  // degrees
    EXPECT_TRUE(contains(r.out, "100°00'")) << r.out;  // DMS
    EXPECT_TRUE(contains(r.out, "1777.7")) << r.out;   // 100 deg = 1777.78 mil
    EXPECT_TRUE(contains(r.out, "mil")) << r.out;
    EXPECT_TRUE(contains(r.out, "σ")) << r.out;
}

TEST_F(Cli, TruncatedRecordingIsReadUpToItsLastWholeBlock) {
    simulateTo("--azimuth 100 --duration 60", "rec.nfr");
    fs::resize_file(path("rec.nfr"), fs::file_size(path("rec.nfr")) / 3);
    const json j = runJson("find rec.nfr");
    EXPECT_EQ(j.value("truncated", false), true);
    EXPECT_GT(num(j, "samples"), 0.0);
    EXPECT_LT(num(j, "samples"), 60000.0);
    EXPECT_NEAR(num(j, "azimuth_deg"), 100.0, 0.01);
}

TEST_F(Cli, CsvRecordingNeedsTheLatitudeAndAgreesWithBinary) {
    simulateTo("--azimuth 100 --duration 60", "rec.nfr");
    simulateTo("--azimuth 100 --duration 60", "rec.csv");
    {
        std::ifstream in(path("rec.csv"));
        std::string header, first;
        std::getline(in, header);
        std::getline(in, first);
        EXPECT_EQ(header, "time_s,angle_deg,pulses");
        EXPECT_TRUE(first.size() >= 2 && first.substr(first.size() - 2) == ",0") << first;  // 0 pulses on row 1
    }
    const Result noLatitude = run("find rec.csv --json");
    EXPECT_NE(noLatitude.code, 0);
    EXPECT_EQ(noLatitude.out, "");
    EXPECT_ONE_LINE(noLatitude.err);
    EXPECT_TRUE(contains(noLatitude.err, "--latitude")) << noLatitude.err;

    const json csv = runJson("find rec.csv --latitude 30");
    const json nfr = runJson("find rec.nfr");
    EXPECT_NEAR(num(csv, "azimuth_deg"), num(nfr, "azimuth_deg"), 1.0 / 3600.0);
    EXPECT_NEAR(num(csv, "azimuth_deg"), 100.0, 0.01);
    EXPECT_NEAR(num(csv, "earth_rate_ratio"), 1.0, 1e-3);
    EXPECT_EQ(num(csv, "samples"), num(nfr, "samples"));
    EXPECT_FALSE(csv.contains("error_arcsec"));  // a CSV carries no truth
}

TEST_F(Cli, CsvSampleRateMustAgreeWithTheTimeColumn) {
    simulateTo("--azimuth 100 --duration 60", "rec.csv");
    const Result bad = run("find rec.csv --latitude 30 --sample-rate 500 --json");
    EXPECT_NE(bad.code, 0);
    EXPECT_EQ(bad.out, "");
    EXPECT_ONE_LINE(bad.err);
    EXPECT_TRUE(contains(bad.err, "--sample-rate")) << bad.err;

    const json ok = runJson("find rec.csv --latitude 30 --sample-rate 1000");
    EXPECT_NEAR(num(ok, "azimuth_deg"), 100.0, 0.01);
}

// ---- encoder error: reversal, compensation, two recordings ----------------------------

// Default truth of --simulate is 226.54 deg; a 2" first harmonic biases it by about
// 0.443 deg/" * 2" * sin(226.54 deg) = -0.64 deg.
constexpr const char* kBiased = "--duration 120 --encoder-harmonic 1:2:0";

TEST_F(Cli, ReversalCancelsTheFirstHarmonic) {
    const json one = runJson(std::string("find --simulate ") + kBiased);
    EXPECT_GT(std::abs(num(one, "error_arcsec")), 300.0);
    EXPECT_EQ(one.value("reversal", true), false);

    const json rev = runJson(std::string("find --simulate ") + kBiased + " --reverse");
    EXPECT_LT(std::abs(num(rev, "error_arcsec")), 20.0);
    EXPECT_EQ(rev.value("reversal", false), true);
    ASSERT_TRUE(rev.contains("positive_direction") && rev.contains("negative_direction"));
    EXPECT_EQ(rev["positive_direction"].value("valid", false), true);
    EXPECT_EQ(rev["negative_direction"].value("valid", false), true);
    // Each direction alone is biased, in opposite senses.
    const double truth = num(rev, "truth_azimuth_deg");
    const double pos = rev["positive_direction"].value("azimuth_deg", 0.0) - truth;
    const double neg = rev["negative_direction"].value("azimuth_deg", 0.0) - truth;
    EXPECT_GT(std::abs(pos) * 3600.0, 300.0);
    EXPECT_GT(std::abs(neg) * 3600.0, 300.0);
    EXPECT_LT(pos * neg, 0.0);
}

TEST_F(Cli, FindReportsTheMeasuredEncoderNoise) {
    // The simulated encoder reads with 2" of white noise; the estimator measures it from the
    // angle record alone (the second differences of a smoothly turning table).
    const json j = runJson("find --simulate --duration 60 --encoder-noise 2");
    ASSERT_TRUE(j.contains("encoder_noise_arcsec")) << j.dump();
    EXPECT_NEAR(num(j, "encoder_noise_arcsec"), 2.0, 0.05);
    const json ideal = runJson("find --simulate --duration 60");
    EXPECT_LT(num(ideal, "encoder_noise_arcsec"), 0.05);  // 2^24 counts: 0.02" of quantisation
}

TEST_F(Cli, CalibrationFileCompensatesTheEncoder) {
    write("cal.json", R"({"format": "northfinder-calibration", "version": 1, "turntable": "test table",
        "date": "2024-05-01", "units": "arcsec", "a0": 0, "harmonics": [{"k": 1, "sin": 2, "cos": 0}]})");
    const json plain = runJson(std::string("find --simulate ") + kBiased);
    const json comp = runJson(std::string("find --simulate ") + kBiased + " --calibration cal.json");
    EXPECT_LT(std::abs(num(comp, "error_arcsec")), 10.0);
    EXPECT_EQ(comp.value("compensated", false), true);
    ASSERT_TRUE(comp.contains("uncompensated")) << comp.dump(2);
    const json& un = comp["uncompensated"];
    EXPECT_GT(std::abs(num(un, "azimuth_deg") - num(comp, "truth_azimuth_deg")) * 3600.0, 300.0);
    // Same seeded session, so the uncompensated twin is exactly the plain run.
    EXPECT_NEAR(num(un, "azimuth_deg"), num(plain, "azimuth_deg"), 1e-9);
}

TEST_F(Cli, TwoRecordingsInOppositeDirections) {
    simulateTo(std::string(kBiased) + " --rate 10", "cw.nfr");
    simulateTo(std::string(kBiased) + " --rate -10", "ccw.nfr");
    for (const char* files : {"cw.nfr ccw.nfr", "ccw.nfr cw.nfr"}) {
        SCOPED_TRACE(files);
        const json j = runJson(std::string("find ") + files);
        EXPECT_EQ(j.value("reversal", false), true);
        EXPECT_LT(std::abs(num(j, "error_arcsec")), 20.0);
        EXPECT_EQ(num(j, "dropped_samples"), 0.0);
    }
    // Each alone is biased.
    EXPECT_GT(std::abs(num(runJson("find cw.nfr"), "error_arcsec")), 300.0);
    EXPECT_GT(std::abs(num(runJson("find ccw.nfr"), "error_arcsec")), 300.0);
}

TEST_F(Cli, TwoRecordingsInTheSameDirectionFail) {
    simulateTo(std::string(kBiased) + " --rate 10", "a.nfr");
    simulateTo(std::string(kBiased) + " --rate 10 --seed 2", "b.nfr");
    const Result r = run("find a.nfr b.nfr");
    EXPECT_NE(r.code, 0);
    EXPECT_ONE_LINE(r.err);
    EXPECT_TRUE(contains(r.err, "same direction")) << r.err;
}

// ---- bad input ------------------------------------------------------------------------

TEST_F(Cli, MissingRecordingNamesThePath) {
    for (const char* args : {"find missing.nfr", "find missing.csv --latitude 30"}) {
        SCOPED_TRACE(args);
        const Result r = run(args);
        EXPECT_NE(r.code, 0);
        EXPECT_ONE_LINE(r.err);
        EXPECT_TRUE(contains(r.err, "missing.")) << r.err;
    }
}

TEST_F(Cli, GarbageBinaryRecordingIsOneLine) {
    std::mt19937 rng(1);
    std::string bytes(5000, '\0');
    for (char& c : bytes) c = static_cast<char>(rng() & 0xFF);
    write("random.nfr", bytes);
    write("text.nfr", "this is not a recording\n");
    write("empty.nfr", "");
    for (const char* file : {"random.nfr", "text.nfr", "empty.nfr"}) {
        SCOPED_TRACE(file);
        const Result r = run(std::string("find ") + file + " --json");
        EXPECT_NE(r.code, 0);
        EXPECT_ONE_LINE(r.err);
        EXPECT_TRUE(contains(r.err, file)) << r.err;
    }
}

TEST_F(Cli, CsvWithNonNumericFieldIsOneLine) {
    write("bad.csv", "time_s,angle_deg,pulses\n0.000,0.00,0\n0.001,0.01,abc\n0.002,0.02,39\n");
    const Result r = run("find bad.csv --latitude 30 --json");
    EXPECT_NE(r.code, 0);
    EXPECT_ONE_LINE(r.err);
    EXPECT_TRUE(contains(r.err, "bad.csv")) << r.err;
    EXPECT_TRUE(contains(r.err, "pulses")) << r.err;
}

TEST_F(Cli, BadSimulateOptionsAreRefused) {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"--latitude 95", "latitude"},
        {"--azimuth abc", "--azimuth"},
        {"--encoder-harmonic 1:2", "--encoder-harmonic"},
        {"--encoder-harmonic 0:1:0", "--encoder-harmonic"},
        {"--duration 0", "duration"},
        {"--duration 1e9", "duration"},
        {"--tilt 90", "tilt"},
        {"--sample-rate abc", "--sample-rate"},
    };
    for (const auto& [args, field] : cases) {
        SCOPED_TRACE(args);
        const Result r = run("simulate " + args + " --out x.nfr");
        EXPECT_NE(r.code, 0);
        EXPECT_ONE_LINE(r.err);
        EXPECT_TRUE(contains(r.err, field)) << r.err;
        EXPECT_FALSE(fs::exists(path("x.nfr")));
    }
}

// The flicker bias of the simulator reaches the recording's truth, in SI units.
TEST_F(Cli, SimulateWritesTheFlickerBiasIntoTheHeader) {
    simulateTo("--duration 5 --flicker 0.05 --flicker-shortest 0.25 --flicker-longest 2000", "f.nfr");
    const std::string bytes = readFile(path("f.nfr"));
    const std::size_t key = bytes.find("\"flicker\"");
    ASSERT_NE(key, std::string::npos);
    const std::size_t open = bytes.find('{', key), close = bytes.find('}', key);
    ASSERT_LT(open, close);
    const json f = json::parse(bytes.substr(open, close - open + 1));
    EXPECT_NEAR(f.at("instability_rad_s").get<double>(), 0.05 * kPi / 180.0 / 3600.0, 1e-18);
    EXPECT_EQ(f.at("shortest_s").get<double>(), 0.25);
    EXPECT_EQ(f.at("longest_s").get<double>(), 2000.0);
}

TEST_F(Cli, BadFlickerOptionsNameTheOption) {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"--flicker abc", "--flicker:"},
        {"--flicker -0.01", "--flicker: flicker bias instability"},
        {"--flicker 0.01 --flicker-shortest 0", "--flicker-shortest: flicker shortest correlation time"},
        {"--flicker 0.01 --flicker-shortest 10 --flicker-longest 5",
         "--flicker-longest: flicker longest correlation time"},
        {"--flicker-longest nan", "--flicker-longest:"},
    };
    for (const auto& [args, message] : cases) {
        SCOPED_TRACE(args);
        for (const std::string command : {"simulate --out x.nfr ", "emulate --turntable-link t --gyro-link g "}) {
            const Result r = run(command + args);
            EXPECT_EQ(r.code, 2) << command;
            EXPECT_ONE_LINE(r.err);
            EXPECT_TRUE(contains(r.err, message)) << r.err;
        }
        EXPECT_FALSE(fs::exists(path("x.nfr")));
        EXPECT_FALSE(fs::exists(path("t")));
    }
    // A short shortest time with a long longest one is a valid pair, in either order.
    simulateTo("--duration 1 --flicker-longest 0.5 --flicker-shortest 0.1", "ok.nfr");
}

TEST_F(Cli, MalformedCalibrationFileNamesTheField) {
    const std::string head = R"({"format": "northfinder-calibration", "version": 1, "units": "arcsec", )";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {head + R"("harmonics": [{"k": 1, "sin": "abc", "cos": 0}]})", "harmonics[0].sin"},
        {head + R"("harmonics": [{"k": 1, "sin": 1}]})", "harmonics[0].cos"},
        {head + R"("harmonics": [{"k": 0, "sin": 1, "cos": 0}]})", "harmonics[0].k"},
        {R"({"format": "northfinder-calibration", "version": 1, "units": "deg", "harmonics": []})", "units"},
        {R"({"format": "northfinder-calibration", "version": 2, "units": "arcsec", "harmonics": []})", "version"},
        {head + R"("harmonics": [)", "JSON"},
    };
    for (const auto& [text, field] : cases) {
        SCOPED_TRACE(text);
        write("cal.json", text);
        const Result r = run("find --simulate --duration 10 --calibration cal.json --json");
        EXPECT_NE(r.code, 0);
        EXPECT_EQ(r.out, "");
        EXPECT_ONE_LINE(r.err);
        EXPECT_TRUE(contains(r.err, field)) << r.err;
    }
    const Result missing = run("find --simulate --duration 10 --calibration nowhere.json");
    EXPECT_NE(missing.code, 0);
    EXPECT_ONE_LINE(missing.err);
    EXPECT_TRUE(contains(missing.err, "nowhere.json")) << missing.err;
}

// ---- analyze ----------------------------------------------------------------------------

TEST_F(Cli, CramerRaoBound) {
    const json j = runJson("analyze crlb --arw 0.003 --duration 600");
    const double n = 0.003 * (kPi / 180.0) / 60.0;  // deg/sqrt(h) -> rad/sqrt(s)
    const double c30 = std::cos(30.0 * kPi / 180.0);
    const double expected = std::sqrt(2.0) * n / (kEarthRate * c30 * c30 * std::sqrt(600.0)) * (180.0 / kPi) * 3600.0;
    EXPECT_NEAR(num(j, "sigma_arcsec"), expected, 1e-3 * expected);
    EXPECT_NEAR(num(j, "sigma_arcsec"), 190.0, 0.5);  // docs/design.md §4
    EXPECT_NEAR(num(j, "sigma_deg") * 3600.0, num(j, "sigma_arcsec"), 1e-9);
}

TEST_F(Cli, PredictedBiasOfTheFirstHarmonic) {
    const json j = runJson("analyze bias --encoder-harmonic 1:1:0");
    const double maxBias = num(j, "max_bias_deg");
    EXPECT_NEAR(maxBias, 0.443, 0.01 * 0.443);  // paper Fig. 2, docs/design.md §3
    ASSERT_TRUE(j.contains("curve") && j["curve"].is_array());
    ASSERT_EQ(j["curve"].size(), 36u);
    double peak = 0.0;
    for (std::size_t i = 0; i < 36; ++i) {
        const json& p = j["curve"][i];
        EXPECT_NEAR(num(p, "azimuth_deg"), 10.0 * static_cast<double>(i), 1e-9);
        peak = std::max(peak, std::abs(num(p, "analytic_bias_deg")));
    }
    // The curve is sampled every 10 deg, so it reaches its maximum (at phi - psi = 90 deg).
    EXPECT_NEAR(peak, maxBias, 1e-3 * maxBias);

    // Linear in the amplitude.
    const json twice = runJson("analyze bias --encoder-harmonic 1:2:0");
    EXPECT_NEAR(num(twice, "max_bias_deg"), 2.0 * maxBias, 0.01 * maxBias);
}

TEST_F(Cli, SimulatedBiasMatchesTheAnalyticCurve) {
    const json j = runJson("analyze bias --encoder-harmonic 1:1:0 --simulate --duration 120 --points 4");
    ASSERT_TRUE(j.contains("curve") && j["curve"].size() == 4u) << j.dump(2);
    const double maxBias = num(j, "max_bias_deg");
    for (const json& p : j["curve"]) {
        SCOPED_TRACE(p.dump());
        ASSERT_TRUE(p.contains("simulated_bias_deg") && p["simulated_bias_deg"].is_number());
        // Within 3 % of the maximum, the issue's acceptance figure for paper Fig. 2.
        EXPECT_NEAR(num(p, "simulated_bias_deg"), num(p, "analytic_bias_deg"), 0.03 * maxBias);
    }
}

}  // namespace

namespace {

// Issue 12 D1: one CSV `pulses` value of 1000000 gave 60.01 deg +/- 27.7 deg, "valid", exit 0.
TEST_F(Cli, OneCorruptCsvValueIsAGapAndAWrongLatitudeIsInvalid) {
    simulateTo("--azimuth 100 --duration 60", "rec.csv");
    std::string text = readFile(path("rec.csv"));
    // Row 20001 (after the header): its pulses become 1000000.
    std::size_t at = 0;
    for (int i = 0; i < 20001; ++i) at = text.find('\n', at) + 1;
    const std::size_t end = text.find('\n', at);
    const std::size_t comma = text.rfind(',', end);
    text.replace(comma + 1, end - comma - 1, "1000000");
    write("bad.csv", text);
    const json bad = runJson("find bad.csv --latitude 30");
    EXPECT_TRUE(bad.value("valid", false));
    EXPECT_NEAR(num(bad, "azimuth_deg"), 100.0, 0.05);
    EXPECT_EQ(num(bad, "implausible_increments"), 1.0);
    EXPECT_TRUE(bad["quality"].value("valid", false));

    // The wrong latitude: the Earth-rate ratio is cos 30 / cos 55 = 1.51. Invalid, with the
    // reason, the refused figures, and exit status 1.
    const Result wrong = run("find bad.csv --latitude 55 --json");
    EXPECT_EQ(wrong.code, 1) << wrong.err;
    const json j = json::parse(wrong.out);
    EXPECT_FALSE(j.value("valid", true));
    EXPECT_TRUE(contains(j.value("problem", ""), "Earth-rate ratio")) << j.dump();
    EXPECT_FALSE(j["quality"].value("valid", true));
    EXPECT_GT(num(j["rejected"], "earth_rate_ratio"), 1.4);
    EXPECT_ONE_LINE(wrong.err);
    // A band given as an option accepts it.
    const Result wide = run("find bad.csv --latitude 55 --max-earth-rate-error 0.6 --json");
    EXPECT_EQ(wide.code, 0) << wide.err;
    // A limit out of range is a usage error naming it.
    const Result badOption = run("find bad.csv --latitude 30 --max-sigma-factor 0.5");
    EXPECT_EQ(badOption.code, 2);
    EXPECT_TRUE(contains(badOption.err, "sigma factor")) << badOption.err;
}

}  // namespace

namespace {

// Issue 11: harmonics k >= 2 of the encoder error in the residuals flag an uncalibrated
// turntable in the JSON; the same error compensated with its calibration is not flagged.
TEST_F(Cli, EncoderHarmonicsInTheResidualsAreFlagged) {
    const std::string eq12 =
        "--encoder-harmonic 1:-2.2607:-0.8042 --encoder-harmonic 2:0.0953:-1.6863 "
        "--encoder-harmonic 3:-0.2602:0.9975 --encoder-harmonic 4:0.0083:0.0769 "
        "--encoder-harmonic 5:0.0693:-0.0006";
    // Uncompensated, the periodic error is in sigma (the estimator's bounded reading-error term
    // sees it), which the quality gate then refuses as too large for the plan: no azimuth, and
    // the harmonics check names the cause.
    const Result refused = run("find --simulate --duration 300 --arw 0.003 " + eq12 + " --json");
    EXPECT_EQ(refused.code, 1) << refused.err;
    EXPECT_NE(refused.err.find("times the planned sigma"), std::string::npos) << refused.err;
    const json raw = json::parse(refused.out, nullptr, false);
    ASSERT_FALSE(raw.is_discarded()) << refused.out;
    EXPECT_FALSE(raw.contains("azimuth_deg"));
    EXPECT_TRUE(raw["turntable_harmonics"].value("significant", false)) << raw["turntable_harmonics"].dump();
    EXPECT_EQ(raw["turntable_harmonics"].value("strongest_order", 0), 2);
    const json ideal = runJson("find --simulate --duration 300 --arw 0.003");
    EXPECT_TRUE(ideal["turntable_harmonics"].value("tested", false));
    EXPECT_FALSE(ideal["turntable_harmonics"].value("significant", true));
    const json compensated = runJson("find --simulate --duration 300 --arw 0.003 " + eq12 + " --calibration '" +
                                     std::string(NF_TEST_DATA_DIR) + "/paper_eq12.json'");
    EXPECT_FALSE(compensated["turntable_harmonics"].value("significant", true));
    EXPECT_TRUE(compensated.value("compensated", false));
}

// ---- convergence ---------------------------------------------------------------------------

class CliConvergence : public Cli {};

// On the sphere tan(gamma) = tan(lon - lon0) sin(lat): within ~1" of the ellipsoidal value
// this near the central meridian (the 0.01" check against the series is tests/geodesy's).
double sphericalConvergenceDeg(double latDeg, double lonDeg, double cmDeg) {
    const double d = std::numbers::pi / 180.0;
    return std::atan(std::tan((lonDeg - cmDeg) * d) * std::sin(latDeg * d)) / d;
}

TEST_F(CliConvergence, JsonOfAGaussKruegerZoneAndItsCustomTwin) {
    const json j = runJson("convergence --latitude 30 --longitude 114.7 --crs EPSG:4547");
    for (const char* key : {"meridian_convergence_deg", "easting_m", "northing_m", "scale_factor"})
        EXPECT_TRUE(j.contains(key) && j[key].is_number()) << key << " in " << j.dump();
    EXPECT_NEAR(num(j, "meridian_convergence_deg"), sphericalConvergenceDeg(30, 114.7, 114), 1.0 / 3600);
    EXPECT_GT(num(j, "meridian_convergence_deg"), 0.0);  // east of the CM in the north
    EXPECT_NEAR(num(j, "easting_m"), 567541.24, 0.5);    // ~67.5 km east of the CM
    EXPECT_NEAR(num(j, "northing_m"), 3320319.70, 0.5);
    EXPECT_NEAR(num(j, "scale_factor"), 1.0000563, 1e-6);
    EXPECT_EQ(j.value("crs", std::string()), "EPSG:4547");
    // The same grid described by its parameters gives the same numbers.
    const json custom = runJson("convergence --latitude 30 --longitude 114.7 --central-meridian 114");
    for (const char* key : {"meridian_convergence_deg", "easting_m", "northing_m", "scale_factor"})
        EXPECT_NEAR(num(custom, key), num(j, key), 1e-6) << key;
    // UTM scale and false northing in the south, and the sign there (west of the CM: positive).
    const json south = runJson("convergence --latitude 33.9S --longitude 115.5E --crs EPSG:32750");
    EXPECT_NEAR(num(south, "meridian_convergence_deg"), sphericalConvergenceDeg(-33.9, 115.5, 117), 1.0 / 3600);
    EXPECT_GT(num(south, "meridian_convergence_deg"), 0.0);
    EXPECT_GT(num(south, "northing_m"), 6e6);
    EXPECT_LT(num(south, "scale_factor"), 1.0);
}

TEST_F(CliConvergence, GridCoordinatesInGiveTheSamePoint) {
    const json j = runJson(
        "convergence --latitude 36.5 --longitude 115.2 --central-meridian 114 --false-easting 50000 "
        "--scale 0.9999 --ellipsoid WGS84");
    const json back = runJson("convergence --easting " + std::to_string(num(j, "easting_m")) + " --northing " +
                              std::to_string(num(j, "northing_m")) +
                              " --central-meridian 114 --false-easting 50000 --scale 0.9999 --ellipsoid wgs84");
    EXPECT_NEAR(num(back, "latitude_deg"), 36.5, 1e-7);
    EXPECT_NEAR(num(back, "longitude_deg"), 115.2, 1e-7);
    EXPECT_NEAR(num(back, "meridian_convergence_deg"), num(j, "meridian_convergence_deg"), 1e-8);
}

TEST_F(CliConvergence, TextInTheChosenUnitOrTheSettingsUnit) {
    const Result r = run("convergence --latitude 30 --longitude 114.7 --crs EPSG:4547 --unit mil6000");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    // 0.35001° = 5.834 mil6000 (6000 per turn).
    EXPECT_TRUE(contains(r.out, "5.834 mil6000")) << r.out;
    EXPECT_TRUE(contains(r.out, "grid north east of true north")) << r.out;
    EXPECT_TRUE(contains(r.out,
                         "114\xC2\xB0"
                         "42'00.0000\"E"))
        << r.out;
    const Result dms = run("convergence --latitude 30 --longitude 113.3 --crs EPSG:4547 --unit dms");
    EXPECT_TRUE(contains(dms.out, "-0\xC2\xB0")) << dms.out;
    EXPECT_TRUE(contains(dms.out, "grid north west of true north")) << dms.out;
    // Without --unit, the operator's display unit from the settings.
    fs::create_directories(path("config/NorthFinder"));
    write("config/NorthFinder/northfinder.conf", "[display]\nangle_unit=gon\n");
    ::setenv("XDG_CONFIG_HOME", path("config").c_str(), 1);
    const Result gon = run("convergence --latitude 30 --longitude 114.7 --crs EPSG:4547");
    ::unsetenv("XDG_CONFIG_HOME");
    EXPECT_TRUE(contains(gon.out, "0.38890 gon")) << gon.out;  // 0.35001° * 400/360
}

TEST_F(CliConvergence, BadOptionsExit2WithOneLine) {
    struct Bad {
        const char* args;
        const char* message;
    };
    for (const Bad& b : {
             Bad{"--latitude 30 --longitude 114.7", "give either --crs EPSG:CODE or --central-meridian DEG"},
             Bad{"--latitude 30 --longitude 114.7 --crs EPSG:4547 --central-meridian 114", "give either"},
             Bad{"--latitude 30 --longitude 114.7 --crs EPSG:4547 --scale 0.9996",
                 "--scale goes with --central-meridian"},
             Bad{"--latitude 30 --longitude 114.7 --crs EPSG:999999", "PROJ does not know this CRS"},
             Bad{"--latitude 30 --longitude 114.7 --crs EPSG:4490", "geographic"},
             Bad{"--latitude 30 --longitude 114.7 --crs UTM50", "expected EPSG:CODE"},
             Bad{"--latitude 91 --longitude 114.7 --crs EPSG:4547", "outside [-90°, 90°]"},
             Bad{"--latitude 30 --longitude 181 --crs EPSG:4547", "outside [-180°, 180°]"},
             Bad{"--latitude 30 --longitude 30N --crs EPSG:4547", "not a longitude hemisphere"},
             Bad{"--latitude nan --longitude 114 --crs EPSG:4547", "not a finite number"},
             Bad{"--latitude 30 --longitude 124.7 --crs EPSG:4547", "far outside the zone"},
             Bad{"--latitude 30 --longitude 124.7 --central-meridian 114", "far outside the zone"},
             Bad{"--latitude 30 --longitude 114.7 --central-meridian 114 --ellipsoid Clarke", "not GRS80 or WGS84"},
             Bad{"--latitude 30 --longitude 114.7 --central-meridian 114 --scale 0", "scale factor"},
             Bad{"--latitude 30 --longitude 114.7 --central-meridian 114 --scale x", "--scale"},
             Bad{"--latitude 30 --longitude 114.7 --central-meridian 200", "central meridian"},
             Bad{"--latitude 30 --longitude 114.7 --crs EPSG:4547 --unit furlong", "not an angle unit"},
             Bad{"--latitude 30 --crs EPSG:4547", "give both --latitude and --longitude"},
             Bad{"--crs EPSG:4547", "--latitude and --longitude, or as --easting and --northing"},
             Bad{"--latitude 30 --longitude 114 --easting 500000 --crs EPSG:4547", "or as --easting"},
             Bad{"--easting 500000 --crs EPSG:4547", "give both --easting and --northing"},
             Bad{"--easting 2500000 --northing 3300000 --crs EPSG:4547", "far outside the zone"},
             Bad{"--latitude 30 --longitude 114.7 --crs EPSG:4547 extra", "unexpected argument"},
         }) {
        const Result r = run(std::string("convergence ") + b.args);
        EXPECT_EQ(r.code, 2) << b.args;
        EXPECT_EQ(r.out, "") << b.args;
        EXPECT_TRUE(contains(r.err, b.message)) << b.args << "\n" << r.err;
        EXPECT_ONE_LINE(r.err);
    }
}

}  // namespace

namespace nf {
namespace {

class CliCharacterize : public Cli {};

TEST_F(CliCharacterize, AllanFiguresOfASimulatedRecording) {
    // Twenty minutes of a 0.003 deg/sqrt(h) gyro on the turning table.
    simulateTo("--duration 1200 --arw 0.003 --seed 4", "gyro.nfr");
    const json j = runJson("characterize gyro.nfr --plot allan.svg");
    ASSERT_TRUE(j.contains("arw_deg_sqrt_h")) << j.dump();
    const json arw = j["arw_deg_sqrt_h"];
    EXPECT_LE(arw.value("low", 1.0), 0.003);
    EXPECT_GE(arw.value("high", 0.0), 0.003);
    EXPECT_TRUE(arw.value("resolved", false));
    EXPECT_GT(j["allan"].size(), 10u);
    EXPECT_EQ(j.value("sha256", std::string()).size(), 64u);
    const Result bad = run("characterize gyro.nfr --plot allan.bmp");
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find(".png or .svg"), std::string::npos) << bad.err;
    const Result csv = run("characterize rec.csv");
    EXPECT_EQ(csv.code, 2);
    EXPECT_NE(csv.err.find(".nfr"), std::string::npos) << csv.err;
}

}  // namespace
}  // namespace nf
