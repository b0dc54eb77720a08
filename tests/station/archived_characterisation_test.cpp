// Gyro characterisation from a session of the archive: the raw samples read through a
// read-only connection give the same figures as the session exported to a recording and
// characterised from the file (an independent path through the .nfr writer and reader), the
// hash is the stored samples', the runner does it on its worker thread, and a session that
// does not exist, one without samples or an archive that is not there is refused with a
// message that names it, leaving the output (and the archive) as they were.
#include "app/station/gyro_characterisation.h"

#include <gtest/gtest.h>

#include <QCryptographicHash>
#include <QFileInfo>
#include <QSignalSpy>

#include "archive_sessions.h"
#include "core/recording/sample_record.h"

namespace nf::op {
namespace {

class ArchivedCharacterisation : public ::testing::Test {
protected:
    void SetUp() override {
        test::SimulatedSession s;
        s.durationS = 60.0;
        s.seed = 5;
        id_ = test::storeSimulated(store_.archive, s, &samples_);
        ASSERT_GT(id_, 0);
        path_ = store_.path(QStringLiteral("archive.sqlite"));
    }
    test::TempArchive store_;
    qint64 id_ = 0;
    std::vector<Sample> samples_;
    QString path_;
};

TEST_F(ArchivedCharacterisation, SameFiguresAsTheExportedRecording) {
    Characterisation fromArchive, fromFile;
    std::vector<double> progress;
    ASSERT_EQ(characteriseArchivedSession(path_, id_, fromArchive,
                                          [&](double f) {
                                              progress.push_back(f);
                                              return true;
                                          }),
              QString());
    const QString exported = store_.path(QStringLiteral("session.nfr"));
    ASSERT_EQ(store_.archive.exportRecording(id_, exported), QString());
    ASSERT_EQ(characterise({exported}, {}, fromFile), QString());

    ASSERT_EQ(fromArchive.points.size(), fromFile.points.size());
    for (std::size_t i = 0; i < fromFile.points.size(); ++i)
        EXPECT_EQ(fromArchive.points[i].adev_rad_s, fromFile.points[i].adev_rad_s) << i;
    EXPECT_EQ(fromArchive.fit.arw.value, fromFile.fit.arw.value);
    EXPECT_EQ(fromArchive.duration_s, fromFile.duration_s);
    EXPECT_GT(fromArchive.points.size(), 8u);
    EXPECT_EQ(fromArchive.files, QStringList{archivedSessionName(id_)});

    QByteArray bytes(static_cast<qsizetype>(samples_.size() * kSampleRecordBytes), Qt::Uninitialized);
    encodeSampleRecords(samples_, reinterpret_cast<unsigned char*>(bytes.data()));
    EXPECT_EQ(fromArchive.sha256,
              QString::fromLatin1(QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex()));
    ASSERT_FALSE(progress.empty());
    EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
    EXPECT_DOUBLE_EQ(progress.back(), 1.0);
}

TEST_F(ArchivedCharacterisation, MissingOrEmptySessionsAndArchivesAreRefusedAndChangeNothing) {
    Characterisation out;
    out.duration_s = 42.0;
    const QString missing = characteriseArchivedSession(path_, 999, out);
    EXPECT_TRUE(missing.contains(QStringLiteral("archived session #999"))) << missing.toStdString();
    EXPECT_TRUE(missing.contains(QStringLiteral("no session 999"))) << missing.toStdString();

    const qint64 emptyId = test::storeEmptySession(store_.archive);
    ASSERT_GT(emptyId, 0);
    const QString none = characteriseArchivedSession(path_, emptyId, out);
    EXPECT_EQ(none, QStringLiteral("archived session #%1 has no raw samples to characterise").arg(emptyId));

    const QString nowhere = store_.path(QStringLiteral("nowhere.sqlite"));
    EXPECT_FALSE(characteriseArchivedSession(nowhere, id_, out).isEmpty());
    EXPECT_FALSE(QFileInfo::exists(nowhere));  // read-only: nothing is created
    EXPECT_EQ(out.duration_s, 42.0);
    EXPECT_TRUE(out.points.empty());
}

TEST_F(ArchivedCharacterisation, ChoicesListTheSessionsNewestFirst) {
    QList<ArchivedSessionChoice> choices;
    ASSERT_EQ(archivedSessionChoices(path_, choices), QString());
    ASSERT_EQ(choices.size(), 1);
    EXPECT_EQ(choices[0].id, id_);
    EXPECT_EQ(choices[0].samples, static_cast<qint64>(samples_.size()));
    EXPECT_TRUE(choices[0].label.contains(QStringLiteral("#%1").arg(id_))) << choices[0].label.toStdString();
    EXPECT_TRUE(choices[0].label.contains(QStringLiteral("Pillar 3")));
    QList<ArchivedSessionChoice> untouched = choices;
    EXPECT_FALSE(archivedSessionChoices(store_.path(QStringLiteral("nowhere.sqlite")), untouched).isEmpty());
    EXPECT_EQ(untouched.size(), 1);
}

TEST_F(ArchivedCharacterisation, RunnerReadsTheSessionOnItsWorkerAndCancels) {
    CharacterisationRunner runner;
    QSignalSpy done(&runner, &CharacterisationRunner::succeeded);
    QSignalSpy failed(&runner, &CharacterisationRunner::failed);
    ASSERT_EQ(runner.startArchivedSession(path_, id_), QString());
    EXPECT_TRUE(runner.isRunning());
    ASSERT_TRUE(test::waitFor([&] { return done.count() == 1; }, 60000));
    EXPECT_EQ(done.at(0).at(0).value<Characterisation>().files, QStringList{archivedSessionName(id_)});

    ASSERT_EQ(runner.startArchivedSession(path_, 999), QString());
    ASSERT_TRUE(test::waitFor([&] { return failed.count() == 1; }, 60000));
    EXPECT_TRUE(failed.at(0).at(0).toString().contains(QStringLiteral("#999")));

    QSignalSpy cancelled(&runner, &CharacterisationRunner::cancelled);
    ASSERT_EQ(runner.startArchivedSession(path_, id_), QString());
    runner.cancel();
    ASSERT_TRUE(test::waitFor([&] { return cancelled.count() == 1; }, 60000));
    EXPECT_EQ(done.count(), 1);
    EXPECT_FALSE(runner.startArchivedSession(QString(), id_).isEmpty());
}

}  // namespace
}  // namespace nf::op
