// northfinder-cli calibrate end to end: recordings written by `simulate` (binary and CSV) fitted
// into a calibration file that loads back with the truth in it, --simulate with the archive,
// and the refusals (a direction missing or swapped, too few turns, mismatched instruments).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/calibration_file.h"
#include "core/constants.h"

namespace {

namespace fs = std::filesystem;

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

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// The paper's eq. 12 turntable, a quiet gyro, 200 Hz to keep the files small.
const std::string kTruth = "--calibration '" NF_TEST_DATA_DIR "/paper_eq12.json' --arw 0.00003 --sample-rate 200";

class CalibrateCli : public ::testing::Test {
protected:
    void SetUp() override {
        std::string tmpl = (fs::temp_directory_path() / "nf_calibrate_cli_XXXXXX").string();
        ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
        dir_ = tmpl;
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    fs::path path(const std::string& name) const { return dir_ / name; }
    Result run(const std::string& args) const {
        const fs::path out = dir_ / ".stdout", err = dir_ / ".stderr";
        const std::string cmd = "cd '" + dir_.string() + "' && '" NF_BIN_DIR "/northfinder-cli' " + args + " >'" +
                                out.string() + "' 2>'" + err.string() + "' </dev/null";
        const int status = std::system(cmd.c_str());
        Result r;
        r.code = (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
        r.out = readFile(out);
        r.err = readFile(err);
        return r;
    }
    // A run of `seconds` in the direction of `rate` (deg/s).
    void simulateRun(const std::string& file, double rate, double seconds, int seed, const std::string& extra = "") {
        const Result r =
            run("simulate " + kTruth + " --rate " + std::to_string(rate) + " --duration " + std::to_string(seconds) +
                " --seed " + std::to_string(seed) + " " + extra + " --out " + file);
        ASSERT_EQ(r.code, 0) << r.err;
    }
    void expectEq12(const std::string& calFile, double tolerance) {
        nf::Calibration cal;
        ASSERT_EQ(nf::readCalibrationFile(path(calFile).string(), cal), "");
        const double truth[5][2] = {
            {-2.2607, -0.8042}, {0.0953, -1.6863}, {-0.2602, 0.9975}, {0.0083, 0.0769}, {0.0693, -0.0006}};
        ASSERT_EQ(cal.series.harmonics().size(), 8u);
        for (int k = 1; k <= 5; ++k) {
            const nf::Harmonic& h = cal.series.harmonics()[static_cast<std::size_t>(k - 1)];
            EXPECT_EQ(h.k, k);
            EXPECT_NEAR(h.sin * nf::kRadToArcsec, truth[k - 1][0], tolerance) << k;
            EXPECT_NEAR(h.cos * nf::kRadToArcsec, truth[k - 1][1], tolerance) << k;
        }
        EXPECT_EQ(cal.sigmas.size(), 8u);
        ASSERT_TRUE(cal.procedure.has_value());
        EXPECT_EQ(cal.procedure->method, "gyro-reversal");
    }
    fs::path dir_;
};

TEST_F(CalibrateCli, FitsBinaryRecordingsIntoAFileThatLoadsBack) {
    simulateRun("cw.nfr", 10, 144, 1);
    simulateRun("ccw.nfr", -10, 144, 2);
    const Result r = run("calibrate --cw cw.nfr --ccw ccw.nfr --order 8 --json --curve curve.csv --out cal.json");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "\"first_harmonic_bias_sigma_arcsec\"")) << r.out;
    EXPECT_TRUE(contains(r.out, "\"predicted_max_bias_deg\"")) << r.out;
    expectEq12("cal.json", 0.03);
    const std::string curve = readFile(path("curve.csv"));
    EXPECT_EQ(curve.rfind("angle_deg,fitted_arcsec,sigma_arcsec,observed_arcsec,residual_arcsec,count\n", 0), 0u);
    EXPECT_EQ(std::count(curve.begin(), curve.end(), '\n'), 361);

    // Validation against the paper's own file: the difference is tiny.
    const Result c =
        run("calibrate --cw cw.nfr --ccw ccw.nfr --compare '" NF_TEST_DATA_DIR "/paper_eq12.json' --out cal2.json");
    ASSERT_EQ(c.code, 0) << c.err;
    const std::string key = "bias change up to ";
    const std::size_t at = c.out.find(key);
    ASSERT_NE(at, std::string::npos) << c.out;
    EXPECT_LT(std::stod(c.out.substr(at + key.size())), 0.02) << c.out;
}

TEST_F(CalibrateCli, CsvRecordingsNeedTheLatitude) {
    simulateRun("cw.csv", 10, 108, 3);
    simulateRun("ccw.csv", -10, 108, 4);
    Result r = run("calibrate --cw cw.csv --ccw ccw.csv --out cal.json");
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(contains(r.err, "does not carry the site: give --latitude")) << r.err;
    r = run("calibrate --cw cw.csv --ccw ccw.csv --latitude 30 --sample-rate 200 --out cal.json");
    ASSERT_EQ(r.code, 0) << r.err;
    expectEq12("cal.json", 0.03);
}

TEST_F(CalibrateCli, SimulateArchivesBothRunsAndNamesThemInTheFile) {
    const Result r = run("calibrate --simulate " + kTruth + " --turns 3 --archive a.db --out cal.json");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "stored the CW run as session 1")) << r.err;
    EXPECT_TRUE(contains(r.err, "stored the CCW run as session 2")) << r.err;
    nf::Calibration cal;
    ASSERT_EQ(nf::readCalibrationFile(path("cal.json").string(), cal), "");
    EXPECT_EQ(cal.sourceSessions, (std::vector<std::string>{"1", "2"}));
    const Result list = run("archive list --archive a.db");
    ASSERT_EQ(list.code, 0) << list.err;
    EXPECT_EQ(std::count(list.out.begin(), list.out.end(), '\n'), 2) << list.out;
    const Result show = run("archive show 2 --archive a.db");
    EXPECT_TRUE(contains(show.out, "in-situ calibration run (CCW)")) << show.out;
}

TEST_F(CalibrateCli, RefusesMissingSwappedShortAndMismatchedRuns) {
    simulateRun("cw.nfr", 10, 72, 5);
    simulateRun("ccw.nfr", -10, 72, 6);
    simulateRun("short.nfr", -10, 20, 7);
    simulateRun("tilted.nfr", -10, 72, 8, "--tilt 31");

    Result r = run("calibrate --cw cw.nfr --out cal.json");
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(contains(r.err, "needs one run in each direction")) << r.err;
    r = run("calibrate --cw ccw.nfr --ccw cw.nfr --out cal.json");
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(contains(r.err, "turns in the negative (CCW) direction, expected positive (CW)")) << r.err;
    r = run("calibrate --cw cw.nfr --ccw short.nfr --out cal.json");
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(contains(r.err, "too few turns in the negative (CCW) direction")) << r.err;
    r = run("calibrate --cw cw.nfr --ccw tilted.nfr --out cal.json");
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(contains(r.err, "not from one instrument and site: gyro tilt 30 deg against 31 deg")) << r.err;
    r = run("calibrate --cw cw.nfr --ccw ccw.nfr --order 70 --out cal.json");
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(contains(r.err, "--order: must be a whole number from 1 to 64")) << r.err;
    // Nothing was written by any refusal.
    EXPECT_FALSE(fs::exists(path("cal.json")));
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;  // one clear line
}

}  // namespace
