// The gyro characterisation runner shared by the CLI and the GUI: on simulated recordings the
// fitted ARW's interval holds the truth, the checksum is the files' SHA-256, several files
// join into one record, CSV recordings are read with the caller's instrument (or refused),
// bad input names the file and leaves the output alone, and the worker thread reports
// progress, its result and a cancel.
#include "app/station/gyro_characterisation.h"

#include <gtest/gtest.h>

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>

#include <cmath>

#include "core/recording/csv_recording.h"
#include "gyro_recording.h"
#include "qt_wait.h"

namespace nf::op {
namespace {

// One recording for the whole suite: simulating it is most of the tests' time.
class GyroCharacterisation : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        test::qtApp();
        dir_ = new QTemporaryDir;
        truth_ = test::gyroRecordingConfig(0.003, 300.0, 7);
        path_ = dir_->filePath(QStringLiteral("gyro.nfr"));
        written_ = test::writeGyroRecording(path_, truth_);
    }
    static void TearDownTestSuite() { delete dir_; }
    void SetUp() override { ASSERT_TRUE(written_); }
    static inline QTemporaryDir* dir_ = nullptr;
    static inline SimulationConfig truth_;
    static inline QString path_;
    static inline bool written_ = false;
};

TEST_F(GyroCharacterisation, FittedArwHoldsTheTruthAndTheChecksumIsTheFiles) {
    Characterisation c;
    std::vector<double> progress;
    ASSERT_EQ(characterise({path_}, {}, c,
                           [&](double f) {
                               progress.push_back(f);
                               return true;
                           }),
              QString());
    EXPECT_TRUE(c.fit.arw.resolved);
    EXPECT_LE(c.fit.arw.low, truth_.gyro.arw_rad_sqrt_s);
    EXPECT_GE(c.fit.arw.high, truth_.gyro.arw_rad_sqrt_s);
    EXPECT_GT(c.points.size(), 8u);
    EXPECT_NEAR(c.duration_s, truth_.duration_s, 0.01);
    EXPECT_EQ(c.sha256, test::sha256Of({path_}));
    EXPECT_EQ(c.files, QStringList{path_});
    ASSERT_FALSE(progress.empty());
    EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
    EXPECT_DOUBLE_EQ(progress.back(), 1.0);
}

TEST_F(GyroCharacterisation, TwoRecordingsJoinEndToEnd) {
    const QString second = dir_->filePath(QStringLiteral("second.nfr"));
    SimulationConfig other = truth_;
    other.seed = 8;
    ASSERT_TRUE(test::writeGyroRecording(second, other));
    Characterisation one, both;
    ASSERT_EQ(characterise({path_}, {}, one), QString());
    ASSERT_EQ(characterise({path_, second}, {}, both), QString());
    EXPECT_NEAR(both.duration_s, 2 * truth_.duration_s, 0.01);
    EXPECT_GT(both.points.size(), one.points.size());  // a longer record reaches a longer tau
    EXPECT_EQ(both.sha256, test::sha256Of({path_, second}));
    EXPECT_LE(both.fit.arw.low, truth_.gyro.arw_rad_sqrt_s);
    EXPECT_GE(both.fit.arw.high, truth_.gyro.arw_rad_sqrt_s);
}

TEST_F(GyroCharacterisation, CsvIsReadWithTheCallersInstrumentOrRefused) {
    const QString csv = dir_->filePath(QStringLiteral("gyro.csv"));
    ASSERT_EQ(writeCsvRecording(csv.toStdString(), test::simulateEpochs(truth_)), std::string());
    Characterisation c;
    const QString refused = characterise({csv}, {}, c);
    EXPECT_TRUE(refused.contains(csv) && refused.contains(QStringLiteral(".nfr"))) << refused.toStdString();
    EXPECT_TRUE(c.points.empty());

    CharacterisationSetup setup;
    setup.csv = CsvContext{truth_.site, truth_.instrument};
    Characterisation fromCsv, fromNfr;
    ASSERT_EQ(characterise({csv}, setup, fromCsv), QString());
    ASSERT_EQ(characterise({path_}, {}, fromNfr), QString());
    // The same samples either way (the CSV's angle is rounded to 1e-9 deg).
    EXPECT_NEAR(fromCsv.fit.arw.value / fromNfr.fit.arw.value, 1.0, 0.01);
}

TEST_F(GyroCharacterisation, BadInputNamesTheFileAndChangesNothing) {
    Characterisation c;
    c.duration_s = 42.0;
    const QString garbage = dir_->filePath(QStringLiteral("garbage.nfr"));
    {
        QFile f(garbage);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("this is not a recording at all, just text");
    }
    const QString e = characterise({path_, garbage}, {}, c);
    EXPECT_TRUE(e.contains(garbage)) << e.toStdString();
    EXPECT_TRUE(e.contains(QStringLiteral("not a northfinder recording"))) << e.toStdString();
    EXPECT_EQ(c.duration_s, 42.0);

    const QString text = dir_->filePath(QStringLiteral("notes.txt"));
    EXPECT_TRUE(characterise({text}, {}, c).contains(QStringLiteral(".nfr or a .csv")));
    EXPECT_FALSE(characterise({}, {}, c).isEmpty());

    const QString shortOne = dir_->filePath(QStringLiteral("short.nfr"));
    ASSERT_TRUE(test::writeGyroRecording(shortOne, test::gyroRecordingConfig(0.003, 0.03, 1)));
    const QString tooShort = characterise({shortOne}, {}, c);
    EXPECT_FALSE(tooShort.isEmpty());
    EXPECT_EQ(c.duration_s, 42.0);
}

TEST_F(GyroCharacterisation, ProgressCanCancel) {
    Characterisation c;
    EXPECT_EQ(characterise({path_}, {}, c, [](double f) { return f < 0.3; }), characterisationCancelled());
    EXPECT_TRUE(c.points.empty());
}

TEST_F(GyroCharacterisation, FittedTermsAreTheModelsLines) {
    AllanFit f;
    f.arw.value = 2e-6;
    f.biasInstability.value = 3e-7;
    f.rateRandomWalk.value = 4e-8;
    EXPECT_DOUBLE_EQ(fittedAllanTerm(AllanTerm::AngleRandomWalk, f, 4.0), 1e-6);
    // IEEE 952: the flicker floor is sqrt(2 ln 2 / pi) B.
    EXPECT_NEAR(fittedAllanTerm(AllanTerm::BiasInstability, f, 10.0), std::sqrt(2 * std::log(2.0) / M_PI) * 3e-7,
                1e-3 * 3e-7);
    EXPECT_DOUBLE_EQ(fittedAllanTerm(AllanTerm::RateRandomWalk, f, 12.0), 8e-8);
}

TEST_F(GyroCharacterisation, RunnerReportsProgressAndResultOffTheCallingThread) {
    CharacterisationRunner runner;
    QSignalSpy done(&runner, &CharacterisationRunner::succeeded);
    QSignalSpy progress(&runner, &CharacterisationRunner::progress);
    ASSERT_EQ(runner.start({path_}, {}), QString());
    EXPECT_TRUE(runner.isRunning());
    EXPECT_FALSE(runner.start({path_}, {}).isEmpty());  // one at a time
    ASSERT_TRUE(test::waitFor([&] { return done.count() == 1; }, 60000));
    EXPECT_FALSE(runner.isRunning());
    EXPECT_GT(progress.count(), 2);
    const auto c = done.at(0).at(0).value<Characterisation>();
    EXPECT_EQ(c.sha256, test::sha256Of({path_}));

    QSignalSpy cancelled(&runner, &CharacterisationRunner::cancelled);
    ASSERT_EQ(runner.start({path_}, {}), QString());
    runner.cancel();
    ASSERT_TRUE(test::waitFor([&] { return cancelled.count() == 1; }, 60000));
    EXPECT_EQ(done.count(), 1);
}

}  // namespace
}  // namespace nf::op
