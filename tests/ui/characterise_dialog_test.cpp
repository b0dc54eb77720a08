// Tools ▸ Characterise gyro, offscreen, on a simulated recording: the figures appear in the
// table (their interval holding the simulated ARW) and the log-log plot has its confidence band
// and fitted lines; Store writes the profile with the date and the recording's SHA-256, the
// settings dialog shows them, and the main window's planner and station use the measured ARW.
// A bad file shows a message naming it and changes nothing. "From archive…" lists the archive's
// sessions and characterises the one picked, off the GUI thread; one that does not exist says so.
#include "ui/characterise_dialog.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QAreaSeries>
#include <QChart>
#include <QFile>
#include <QLabel>
#include <QLogValueAxis>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>

#include <QApplication>
#include <QDialogButtonBox>
#include <QListWidget>
#include <QProgressBar>
#include <QTimer>

#include "app/settings/app_settings.h"
#include "archive_sessions.h"
#include "core/units.h"
#include "gui_app.h"
#include "gyro_recording.h"
#include "owning_main_window.h"
#include "ui/session_panel.h"
#include "ui/settings_dialog.h"

namespace nf::ui {
namespace {

class CharacteriseDialogTest : public ::testing::Test {
protected:
    void SetUp() override {
        test::guiApp();
        ASSERT_TRUE(dir_.isValid());
        truth_ = test::gyroRecordingConfig(0.003, 300.0, 11);
        recording_ = dir_.filePath(QStringLiteral("gyro.nfr"));
        ASSERT_TRUE(test::writeGyroRecording(recording_, truth_));
        ini_ = dir_.filePath(QStringLiteral("settings.ini"));
    }
    // Run the dialog's characterisation and wait for its end; true when it succeeded.
    static bool runAndWait(CharacteriseDialog& d) {
        QSignalSpy finished(&d, &CharacteriseDialog::finished);
        EXPECT_EQ(d.run(), QString());
        EXPECT_TRUE(test::waitFor([&] { return finished.count() == 1; }, 60000));
        return finished.count() == 1 && finished.at(0).at(0).toBool();
    }
    QTemporaryDir dir_;
    SimulationConfig truth_;
    QString recording_, ini_;
};

TEST_F(CharacteriseDialogTest, FiguresAppearAndStoreWritesTheProfileWithDateAndHash) {
    op::AppSettings settings(ini_);
    CharacteriseDialog d(settings);
    d.show();
    EXPECT_FALSE(d.storeButton()->isEnabled());
    d.addFiles({recording_});
    ASSERT_TRUE(runAndWait(d));
    ASSERT_TRUE(d.shown());

    // The table, in deg/sqrt(h): the value and an interval that holds the truth (0.003).
    const QString value = d.table()->item(0, 1)->text();
    EXPECT_TRUE(value.endsWith(QStringLiteral("°/√h"))) << value.toStdString();
    const QStringList interval = d.table()->item(0, 2)->text().split(QLatin1Char(' '));
    ASSERT_GE(interval.size(), 3);
    EXPECT_LE(interval[0].toDouble(), 0.003);
    EXPECT_GE(interval[2].toDouble(), 0.003);
    EXPECT_EQ(d.table()->item(0, 3)->text(), QStringLiteral("resolved"));
    // A term the fit dropped (an upper bound of zero) is said to be unseen, never "the upper
    // bound counts" beside "0 ... 0".
    for (int row = 1; row < 3; ++row) {
        const QStringList range = d.table()->item(row, 2)->text().split(QLatin1Char(' '));
        ASSERT_GE(range.size(), 3);
        if (range[2].toDouble() == 0.0)
            EXPECT_EQ(d.table()->item(row, 3)->text(),
                      QStringLiteral("not seen in this recording: the fit dropped this term"));
        else
            EXPECT_NE(d.table()->item(row, 3)->text(),
                      QStringLiteral("not seen in this recording: the fit dropped this term"));
    }

    // The plot: log axes, the band, the points and at least the ARW line.
    QChart* chart = d.chart();
    ASSERT_EQ(chart->axes(Qt::Horizontal).size(), 1);
    EXPECT_TRUE(qobject_cast<QLogValueAxis*>(chart->axes(Qt::Horizontal).front()));
    EXPECT_TRUE(qobject_cast<QLogValueAxis*>(chart->axes(Qt::Vertical).front()));
    int areas = 0, lines = 0;
    for (QAbstractSeries* s : chart->series()) (qobject_cast<QAreaSeries*>(s) ? areas : lines)++;
    EXPECT_EQ(areas, 1);
    EXPECT_GE(lines, 2);

    // Store: the figures, the date and the recording's hash go into the profile.
    EXPECT_FALSE(settings.characterisation());
    QSignalSpy stored(&d, &CharacteriseDialog::stored);
    const QDateTime before = QDateTime::currentDateTimeUtc().addSecs(-1);
    ASSERT_TRUE(d.storeButton()->isEnabled());
    d.storeButton()->click();
    EXPECT_EQ(stored.count(), 1);
    EXPECT_FALSE(d.storeButton()->isEnabled());
    const auto c = op::AppSettings(ini_).characterisation();
    ASSERT_TRUE(c);
    EXPECT_EQ(c->sha256, test::sha256Of({recording_}));
    EXPECT_GE(c->date, before);
    EXPECT_LE(c->date, QDateTime::currentDateTimeUtc().addSecs(1));
    EXPECT_DOUBLE_EQ(c->fit.arw.value, d.shown()->fit.arw.value);

    // The settings dialog shows the read-only line.
    SettingsDialog sd(settings);
    auto* line = sd.findChild<QLabel*>(QStringLiteral("characterisation"));
    ASSERT_TRUE(line);
    EXPECT_TRUE(line->text().startsWith(QStringLiteral("Characterised on"))) << line->text().toStdString();
    EXPECT_TRUE(line->text().contains(c->sha256.left(16)));
}

TEST_F(CharacteriseDialogTest, ABadFileNamesTheProblemAndChangesNothing) {
    op::AppSettings settings(ini_);
    CharacteriseDialog d(settings);
    d.addFiles({recording_});
    ASSERT_TRUE(runAndWait(d));
    const QString shownSha = d.shown()->sha256;

    const QString bad = dir_.filePath(QStringLiteral("broken.nfr"));
    {
        QFile f(bad);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(QByteArray(200, 'x'));
    }
    CharacteriseDialog other(settings);
    other.addFiles({bad});
    EXPECT_FALSE(runAndWait(other));
    EXPECT_TRUE(other.errorText().contains(bad)) << other.errorText().toStdString();
    EXPECT_FALSE(other.shown());
    EXPECT_FALSE(other.storeButton()->isEnabled());

    // The same in the dialog that shows a result: it stays, and stays storable.
    d.addFiles({bad});
    EXPECT_FALSE(runAndWait(d));
    EXPECT_TRUE(d.errorText().contains(QStringLiteral("not a northfinder recording"))) << d.errorText().toStdString();
    ASSERT_TRUE(d.shown());
    EXPECT_EQ(d.shown()->sha256, shownSha);
    EXPECT_TRUE(d.storeButton()->isEnabled());
    EXPECT_FALSE(settings.characterisation());
}

TEST_F(CharacteriseDialogTest, AnArchivedSessionIsPickedAndCharacterised) {
    test::TempArchive store;
    test::SimulatedSession session;
    session.durationS = 60.0;
    const qint64 id = test::storeSimulated(store.archive, session);
    ASSERT_GT(id, 0);
    op::AppSettings settings(ini_);
    ASSERT_EQ(settings.setArchivePath(store.path(QStringLiteral("archive.sqlite"))), QString());
    CharacteriseDialog d(settings);
    d.show();
    ASSERT_TRUE(d.fromArchiveButton()->isEnabled());

    // The picker lists the session; OK characterises it.
    int listed = -1;
    QTimer::singleShot(200, [&] {
        QWidget* picker = QApplication::activeModalWidget();
        ASSERT_NE(picker, nullptr);
        auto* list = picker->findChild<QListWidget*>(QStringLiteral("characteriseArchivedSessions"));
        ASSERT_NE(list, nullptr);
        listed = list->count();
        EXPECT_TRUE(list->item(0)->text().contains(QStringLiteral("#%1").arg(id)));
        picker->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
    });
    QSignalSpy finished(&d, &CharacteriseDialog::finished);
    d.fromArchiveButton()->click();
    EXPECT_EQ(listed, 1);
    ASSERT_TRUE(test::waitFor([&] { return finished.count() == 1; }, 60000));
    ASSERT_TRUE(finished.at(0).at(0).toBool()) << d.errorText().toStdString();
    ASSERT_TRUE(d.shown());
    EXPECT_EQ(d.shown()->files, QStringList{op::archivedSessionName(id)});
    EXPECT_EQ(d.progressBar()->value(), d.progressBar()->maximum());
    EXPECT_TRUE(d.storeButton()->isEnabled());
    auto* summary = d.findChild<QLabel*>(QStringLiteral("characteriseSummary"));
    ASSERT_NE(summary, nullptr);
    EXPECT_TRUE(summary->text().contains(op::archivedSessionName(id))) << summary->text().toStdString();

    // A session that is not there: the message names it, the figures shown stay.
    const QString sha = d.shown()->sha256;
    ASSERT_EQ(d.runArchivedSession(999), QString());
    ASSERT_TRUE(test::waitFor([&] { return finished.count() == 2; }, 60000));
    EXPECT_FALSE(finished.at(1).at(0).toBool());
    EXPECT_TRUE(d.errorText().contains(QStringLiteral("#999"))) << d.errorText().toStdString();
    EXPECT_EQ(d.shown()->sha256, sha);
    EXPECT_FALSE(settings.characterisation());
}

TEST_F(CharacteriseDialogTest, TheMainWindowUsesTheStoredArw) {
    {
        // A typed figure far from the gyro's (0.003), so that the planner's text must change.
        op::AppSettings s(ini_);
        Instrument typedProfile = s.instrument();
        typedProfile.arw_rad_sqrt_s = units::degPerSqrtHourToRadPerSqrtSec(0.01);
        ASSERT_EQ(s.setInstrument(typedProfile), QString());
    }
    MainWindowOptions o;
    o.archivePath = dir_.filePath(QStringLiteral("archive.sqlite"));
    o.autoConnectSimulator = false;
    test::OwningMainWindow w(ini_, o);
    const double typed = w.station().instrumentProfile().arw_rad_sqrt_s;
    const QString typedSigma = w.sessionPanel()->expectedSigmaText();

    // Tools > Characterise gyro..., run on the recording and store, as the operator does.
    auto* action = w.findChild<QAction*>(QStringLiteral("characteriseAction"));
    ASSERT_TRUE(action);
    action->trigger();
    auto* d = w.findChild<CharacteriseDialog*>();
    ASSERT_TRUE(d);
    d->addFiles({recording_});
    ASSERT_TRUE(runAndWait(*d));
    ASSERT_EQ(d->store(), QString());
    const double measured = d->shown()->fit.arw.value;
    EXPECT_NE(measured, typed);
    EXPECT_DOUBLE_EQ(w.station().instrumentProfile().arw_rad_sqrt_s, measured);
    EXPECT_NE(w.sessionPanel()->expectedSigmaText(), typedSigma);
    d->close();

    // A window started later reads it from the settings.
    test::OwningMainWindow again(ini_, o);
    EXPECT_DOUBLE_EQ(again.station().instrumentProfile().arw_rad_sqrt_s, measured);
}

}  // namespace
}  // namespace nf::ui
