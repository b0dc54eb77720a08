// The archive browser offscreen, on a temporary archive of simulated sessions: listing,
// filter, numeric sort, details with plots from the raw data, delete with confirmation,
// reprocess, repeatability of a multi-selection, exports (with and without the save dialog,
// and an error shown in a message box), and a rendering at /tmp/archive_browser.png.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QHeaderView>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSortFilterProxyModel>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <QTimer>

#include <algorithm>
#include <memory>

#include "app/presentation/angle_text.h"
#include "app/presentation/session_table_model.h"
#include "archive_sessions.h"
#include "ui/archive_browser.h"
#include "ui/export_dialogs.h"
#include "ui/plot/charts_time_plot.h"
#include "ui/reprocess_dialog.h"

#ifdef NF_SANITIZED
// fontconfig keeps a few hundred bytes of its configuration until exit, which LeakSanitizer
// reports once text has been laid out; it is the system library's, not ours.
extern "C" const char* __lsan_default_suppressions() { return "leak:libfontconfig.so\n"; }
#endif

namespace nf::test {
namespace {

using op::SessionTableModel;
using ui::ArchiveBrowser;
using ui::ExportKind;

QApplication& app() {
    static int argc = 1;
    static char name[] = "archive_browser_test";
    static char* argv[] = {name, nullptr};
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    static QApplication* a = [] {
        auto* created = new QApplication(argc, argv);
        // Never touch the user's settings: QSettings files go to a temporary directory.
        static QTemporaryDir settingsDir;
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir.path());
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir.path());
        QStandardPaths::setTestModeEnabled(true);
        return created;
    }();
    return *a;
}

// The application exists before any member of the fixture (the archive needs it).
struct AppFirst {
    AppFirst() { app(); }
};

// Run `body` on the next modal widget of type W (a dialog opened by the code under test).
template <typename W>
void onNextModal(std::function<void(W*)> body, bool* seen = nullptr) {
    auto* timer = new QTimer;
    timer->setInterval(20);
    QObject::connect(timer, &QTimer::timeout, [timer, body, seen] {
        if (auto* w = qobject_cast<W*>(QApplication::activeModalWidget())) {
            timer->stop();
            timer->deleteLater();
            if (seen) *seen = true;
            body(w);
        }
    });
    timer->start();
}

bool waitUntil(const std::function<bool()>& done, int timeoutMs = 10000) {
    QElapsedTimer t;
    t.start();
    while (!done()) {
        if (t.elapsed() > timeoutMs) return done();
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    }
    return true;
}

class Browser : public ::testing::Test, public AppFirst {
protected:
    void SetUp() override {
        const SimulatedSession sessions[] = {
            {QStringLiteral("Hill 7"), QStringLiteral("BM-1"), QStringLiteral("windy"), 9.5, 20.0, 1, false, false,
             QDateTime(QDate(2026, 3, 1), QTime(8, 0), Qt::UTC)},
            {QStringLiteral("Quarry"), QString(), QStringLiteral("reference pillar"), 100.25, 20.0, 2, false, false,
             QDateTime(QDate(2026, 3, 1), QTime(9, 0), Qt::UTC)},
            {QStringLiteral("Hill 7"), QStringLiteral("BM-2"), QString(), 226.54, 30.0, 3, true, false,
             QDateTime(QDate(2026, 3, 1), QTime(10, 0), Qt::UTC)},
        };
        for (const SimulatedSession& s : sessions) {
            const qint64 id = storeSimulated(t.archive, s);
            ASSERT_GT(id, 0);
            ids.push_back(id);
        }
        browser = std::make_unique<ArchiveBrowser>(&t.archive);
        browser->resize(1280, 760);
        browser->show();
    }

    QList<qint64> shownIds() const {
        QList<qint64> out;
        const QAbstractItemModel* m = browser->table()->model();
        for (int r = 0; r < m->rowCount(); ++r)
            out << m->data(m->index(r, 0), SessionTableModel::SessionIdRole).toLongLong();
        return out;
    }
    QList<report::ReportSession> loaded(const QList<qint64>& which) {
        QList<report::ReportSession> out;
        for (qint64 id : which) {
            report::ReportSession rs;
            rs.session = *t.archive.session(id);
            rs.results = t.archive.results(id);
            out << rs;
        }
        return out;
    }

    TempArchive t;
    QList<qint64> ids;
    std::unique_ptr<ArchiveBrowser> browser;
};

TEST_F(Browser, ListsSessionsAndTheFilterNarrows) {
    EXPECT_EQ(shownIds(), (QList<qint64>{ids[2], ids[1], ids[0]}));  // newest first
    browser->filterEdit()->setText(QStringLiteral("quarry"));
    EXPECT_EQ(shownIds(), QList<qint64>{ids[1]});
    browser->filterEdit()->setText(QStringLiteral("WINDY"));  // notes, any case
    EXPECT_EQ(shownIds(), QList<qint64>{ids[0]});
    browser->filterEdit()->setText(QStringLiteral("hill 7"));
    EXPECT_EQ(shownIds().size(), 2);
    browser->filterEdit()->setText(QStringLiteral("done"));  // state
    EXPECT_EQ(shownIds().size(), 3);
    browser->filterEdit()->clear();
    EXPECT_EQ(shownIds().size(), 3);
    // Every action tells what it does.
    for (auto a : {ArchiveBrowser::Action::Refresh, ArchiveBrowser::Action::Reprocess, ArchiveBrowser::Action::Delete,
                   ArchiveBrowser::Action::ExportPdf, ArchiveBrowser::Action::ExportCsv,
                   ArchiveBrowser::Action::ExportJson, ArchiveBrowser::Action::ExportSamples,
                   ArchiveBrowser::Action::ExportRecording, ArchiveBrowser::Action::Repeatability})
        EXPECT_FALSE(browser->action(a)->toolTip().isEmpty()) << browser->action(a)->text().toStdString();
}

TEST_F(Browser, ClickingTheAzimuthHeaderSortsNumerically) {
    QHeaderView* header = browser->table()->horizontalHeader();
    const int x = header->sectionViewportPosition(SessionTableModel::Azimuth) + 5;
    QTest::mouseClick(header->viewport(), Qt::LeftButton, {}, QPoint(x, header->height() / 2));
    const Qt::SortOrder first = header->sortIndicatorOrder();
    EXPECT_EQ(header->sortIndicatorSection(), SessionTableModel::Azimuth);
    // 9.5 < 100.25 < 226.54 as numbers; as text "100.25" would come first.
    const QList<qint64> ascending{ids[0], ids[1], ids[2]};
    const QList<qint64> descending{ids[2], ids[1], ids[0]};
    EXPECT_EQ(shownIds(), first == Qt::AscendingOrder ? ascending : descending);
    QTest::mouseClick(header->viewport(), Qt::LeftButton, {}, QPoint(x, header->height() / 2));
    EXPECT_NE(header->sortIndicatorOrder(), first);
    EXPECT_EQ(shownIds(), first == Qt::AscendingOrder ? descending : ascending);
}

TEST_F(Browser, DetailsShowTheSessionAndPlotsFromTheRawData) {
    browser->selectSessions({ids[2]});
    ASSERT_TRUE(waitUntil([&] { return browser->shownSessionId() == ids[2]; }));
    const QString text = browser->details()->toPlainText();
    EXPECT_TRUE(text.contains(QStringLiteral("Session %1").arg(ids[2]))) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("BM-2")));
    EXPECT_TRUE(
        text.contains(op::azimuthText(t.archive.results(ids[2]).last().azimuth_rad, units::AngleUnit::Degrees)));
    auto* conv = dynamic_cast<ui::ChartsTimePlot*>(browser->convergencePlot());
    auto* res = dynamic_cast<ui::ChartsTimePlot*>(browser->residualPlot());
    ASSERT_TRUE(conv && res);
    const QList<QPointF> c = conv->points(0);
    ASSERT_GE(c.size(), 20);
    EXPECT_NEAR(c.last().x(), 30.0, 0.5);
    EXPECT_NEAR(c.last().y(), 0.0, 1e-9);  // deviation from the final value
    EXPECT_EQ(conv->bandLower(0).size(), c.size());
    EXPECT_NEAR(static_cast<double>(res->points(0).size()), 30.0, 2.0);  // 1 s means

    // The unit reaches the table and the details.
    browser->setAngleUnit(units::AngleUnit::Mil);
    EXPECT_TRUE(browser->details()->toPlainText().contains(QStringLiteral(" mil")));
    const QAbstractItemModel* m = browser->table()->model();
    EXPECT_TRUE(m->data(m->index(0, SessionTableModel::Azimuth)).toString().endsWith(QStringLiteral(" mil")));
}

TEST_F(Browser, DeleteAsksFirstAndDeletesOnlyWhenConfirmed) {
    QSignalSpy changed(browser.get(), &ArchiveBrowser::sessionsChanged);
    browser->selectSessions({ids[1]});
    QString asked;
    browser->setConfirmation([&](const QString&, const QString& text) {
        asked = text;
        return false;
    });
    EXPECT_FALSE(browser->deleteSelected());
    EXPECT_TRUE(asked.contains(QStringLiteral("session %1").arg(ids[1]))) << asked.toStdString();
    EXPECT_EQ(t.archive.listSessions().size(), 3);
    EXPECT_EQ(changed.count(), 0);

    // The real confirmation: a message box, answered Yes.
    browser->setConfirmation(nullptr);
    ArchiveBrowser fresh(&t.archive);
    QSignalSpy freshChanged(&fresh, &ArchiveBrowser::sessionsChanged);
    fresh.selectSessions({ids[1]});
    bool boxShown = false;
    onNextModal<QMessageBox>([](QMessageBox* box) { box->button(QMessageBox::Yes)->click(); }, &boxShown);
    EXPECT_TRUE(fresh.deleteSelected());
    EXPECT_TRUE(boxShown);
    EXPECT_EQ(freshChanged.count(), 1);
    const QList<archive::SessionSummary> left = t.archive.listSessions();
    ASSERT_EQ(left.size(), 2);
    EXPECT_NE(left[0].id, ids[1]);
    EXPECT_NE(left[1].id, ids[1]);
    EXPECT_EQ(fresh.table()->model()->rowCount(), 2);
    browser->refresh();
    EXPECT_EQ(browser->table()->model()->rowCount(), 2);
}

TEST_F(Browser, RepeatabilityOfASelectionIsTheReportsFigure) {
    browser->selectSessions(ids);
    EXPECT_EQ(browser->selectedSessionIds().size(), 3);
    QString error;
    const report::Repeatability got = browser->selectionRepeatability(&error);
    EXPECT_TRUE(error.isEmpty()) << error.toStdString();
    const report::Repeatability want = report::repeatability(loaded(ids));
    EXPECT_EQ(got.sessions, 3);
    EXPECT_DOUBLE_EQ(got.mean_rad, want.mean_rad);
    EXPECT_DOUBLE_EQ(got.std_rad, want.std_rad);
    EXPECT_DOUBLE_EQ(got.spread_rad, want.spread_rad);
    // Spread of 9.5, 100.25, 226.54 deg about their circular mean: far more than a degree.
    EXPECT_GT(got.spread_rad, 100.0 * kDegToRad);
    ASSERT_TRUE(browser->action(ArchiveBrowser::Action::Repeatability)->isEnabled());
    browser->action(ArchiveBrowser::Action::Repeatability)->trigger();
    const QString summary = browser->summaryLabel()->text();
    EXPECT_TRUE(summary.contains(QStringLiteral("3 sessions"))) << summary.toStdString();
    EXPECT_TRUE(summary.contains(op::azimuthText(want.mean_rad, units::AngleUnit::Degrees))) << summary.toStdString();
    EXPECT_TRUE(summary.contains(op::smallAngleText(want.std_rad, units::AngleUnit::Degrees)));
    // One session: nothing to compare.
    browser->selectSessions({ids[0]});
    EXPECT_FALSE(browser->action(ArchiveBrowser::Action::Repeatability)->isEnabled());
    EXPECT_EQ(browser->selectionRepeatability().sessions, 1);
}

TEST_F(Browser, ReprocessWithTheCurrentCalibration) {
    QSignalSpy changed(browser.get(), &ArchiveBrowser::sessionsChanged);
    browser->selectSessions({ids[2]});  // the session with the encoder error
    op::ReprocessOptions o;
    // Without a calibration, compensation is refused with a message box.
    bool boxShown = false;
    QString boxText;
    onNextModal<QMessageBox>(
        [&](QMessageBox* box) {
            boxText = box->text();
            box->accept();
        },
        &boxShown);
    EXPECT_FALSE(browser->reprocessSelected(o, true));
    EXPECT_TRUE(boxShown);
    EXPECT_TRUE(boxText.contains(QStringLiteral("calibration"))) << boxText.toStdString();
    EXPECT_EQ(t.archive.results(ids[2]).size(), 1);

    browser->setCalibration(paperEq12(), QStringLiteral("eq12.json"));
    ASSERT_TRUE(browser->reprocessSelected(o, true));
    EXPECT_EQ(changed.count(), 1);
    const QList<archive::ResultRecord> results = t.archive.results(ids[2]);
    ASSERT_EQ(results.size(), 2);
    EXPECT_TRUE(results[1].compensated);
    EXPECT_EQ(results[1].label, QStringLiteral("reprocess"));
    // Compensation moved the azimuth back to the truth by about the predicted encoder bias.
    const double truth = 226.54 * kDegToRad;
    EXPECT_LT(std::fabs(units::wrapPi(results[1].azimuth_rad - truth)),
              std::fabs(units::wrapPi(results[0].azimuth_rad - truth)));
    EXPECT_EQ(browser->selectedSessionIds(), QList<qint64>{ids[2]});  // still selected
    const QAbstractItemModel* m = browser->table()->model();
    const int row = static_cast<int>(shownIds().indexOf(ids[2]));
    EXPECT_EQ(m->data(m->index(row, SessionTableModel::Compensated)).toString(), QStringLiteral("yes"));
    ASSERT_TRUE(waitUntil([&] { return browser->shownSessionId() == ids[2]; }));
    EXPECT_TRUE(browser->details()->toPlainText().contains(QStringLiteral("reprocess")));

    // The dialog: compensation only with a calibration; its choices come back as options.
    ui::ReprocessDialog none(QStringLiteral("session 1"), QString(), op::ReprocessOptions{}, true);
    EXPECT_FALSE(none.compensationBox()->isEnabled());
    EXPECT_FALSE(none.compensate());
    ui::ReprocessDialog with(QStringLiteral("session 1"), QStringLiteral("eq12.json"), op::ReprocessOptions{}, true);
    EXPECT_TRUE(with.compensate());
    with.wholeTurnsBox()->setChecked(true);
    with.driftBox()->setChecked(true);
    EXPECT_TRUE(with.options().wholeTurns);
    EXPECT_TRUE(with.options().driftTerm);
    EXPECT_TRUE(with.options().biasTerm);
}

TEST_F(Browser, ExportsWriteFilesAndRememberTheFolder) {
    QTemporaryDir out;
    browser->selectSessions(ids);
    const QString pdf = browser->exportSelected(ExportKind::Pdf, out.filePath(QStringLiteral("all.pdf")));
    ASSERT_FALSE(pdf.isEmpty());
    QFile p(pdf);
    ASSERT_TRUE(p.open(QIODevice::ReadOnly));
    EXPECT_EQ(p.read(5), QByteArray("%PDF-"));
    EXPECT_EQ(ui::lastExportFolder(), QFileInfo(out.path()).absoluteFilePath());

    const QString csv = browser->exportSelected(ExportKind::SessionsCsv, out.filePath(QStringLiteral("all.csv")));
    QFile c(csv);
    ASSERT_TRUE(c.open(QIODevice::ReadOnly));
    EXPECT_EQ(c.readAll().count('\n'), 4);  // header + 3 sessions

    // One-session exports refuse a multi-selection (in a message box) and write nothing.
    bool refused = false;
    onNextModal<QMessageBox>([](QMessageBox* box) { box->accept(); }, &refused);
    EXPECT_TRUE(browser->exportSelected(ExportKind::Json, out.filePath(QStringLiteral("x.json"))).isEmpty());
    EXPECT_TRUE(refused);
    EXPECT_FALSE(QFile::exists(out.filePath(QStringLiteral("x.json"))));

    browser->selectSessions({ids[1]});
    const QString json = browser->exportSelected(ExportKind::Json, out.filePath(QStringLiteral("s.json")));
    QFile j(json);
    ASSERT_TRUE(j.open(QIODevice::ReadOnly));
    QJsonParseError perr{};
    const QJsonDocument doc = QJsonDocument::fromJson(j.readAll(), &perr);
    ASSERT_EQ(perr.error, QJsonParseError::NoError);
    EXPECT_EQ(doc.object()["site"].toString(), QStringLiteral("Quarry")) << doc.toJson().left(400).toStdString();
    const QString raw = browser->exportSelected(ExportKind::SamplesCsv, out.filePath(QStringLiteral("raw.csv")));
    QFile r(raw);
    ASSERT_TRUE(r.open(QIODevice::ReadOnly));
    EXPECT_EQ(r.readAll().count('\n'), t.archive.session(ids[1])->sampleCount + 1);
    const QString nfr = browser->exportSelected(ExportKind::Recording, out.filePath(QStringLiteral("s.nfr")));
    EXPECT_GT(QFileInfo(nfr).size(), 32 * t.archive.session(ids[1])->sampleCount);

    // Through the save dialog: it opens in the remembered folder and adds the suffix.
    QTemporaryDir other;
    ui::rememberExportFolder(other.filePath(QStringLiteral("anything.pdf")));
    QString dialogDir;
    bool dialogShown = false;
    onNextModal<QFileDialog>(
        [&](QFileDialog* d) {
            dialogDir = d->directory().absolutePath();
            // Typed as a person would (selectFile() races with the dialog's directory loading).
            auto* name = d->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
            if (!name) {
                ADD_FAILURE() << "the save dialog has no file name field";
                d->reject();
                return;
            }
            name->setText(QStringLiteral("picked"));
            static_cast<QDialog*>(d)
                ->accept();  // QFileDialog::accept() is protected; the QDialog slot dispatches to it
        },
        &dialogShown);
    const QString picked = browser->exportSelected(ExportKind::SessionsCsv);
    EXPECT_TRUE(dialogShown);
    EXPECT_EQ(dialogDir, QFileInfo(other.path()).absoluteFilePath());
    EXPECT_EQ(picked, other.filePath(QStringLiteral("picked.csv")));
    EXPECT_TRUE(QFile::exists(other.filePath(QStringLiteral("picked.csv"))));

    // A file that cannot be written: the error is shown in a message box, naming it.
    QString boxText;
    bool failed = false;
    onNextModal<QMessageBox>(
        [&](QMessageBox* box) {
            boxText = box->text();
            box->accept();
        },
        &failed);
    const QString bad = out.filePath(QStringLiteral("missing-dir/report.pdf"));
    EXPECT_TRUE(browser->exportSelected(ExportKind::Pdf, bad).isEmpty());
    EXPECT_TRUE(failed);
    EXPECT_TRUE(boxText.contains(QStringLiteral("missing-dir"))) << boxText.toStdString();
}

TEST_F(Browser, WithoutAnOpenArchiveItIsEmptyAndQuiet) {
    ArchiveBrowser none(nullptr);  // would block on a message box if it reported an error
    EXPECT_EQ(none.table()->model()->rowCount(), 0);
    EXPECT_FALSE(none.action(ArchiveBrowser::Action::Delete)->isEnabled());
    EXPECT_FALSE(none.action(ArchiveBrowser::Action::ExportPdf)->isEnabled());
    EXPECT_TRUE(none.details()->toPlainText().contains(QStringLiteral("No archive")));
    EXPECT_FALSE(none.deleteSelected());
    EXPECT_EQ(none.selectionRepeatability().sessions, 0);
}

// Typing asks the database once the keys pause; the state and kind choices ask at once; the
// count says how many sessions match.
TEST_F(Browser, TypingWaitsForAPauseAndTheChoicesNarrowAtOnce) {
    EXPECT_EQ(browser->countLabel()->text(), QStringLiteral("Sessions: 3"));
    browser->filterEdit()->setFocus();
    QElapsedTimer typed;
    typed.start();
    QTest::keyClicks(browser->filterEdit(), QStringLiteral("quarry"));
    // Not yet filtered while the keys come (unless the machine took the whole delay to type).
    if (typed.elapsed() < ArchiveBrowser::kFilterDelayMs) {
        EXPECT_EQ(shownIds().size(), 3);
    }
    ASSERT_TRUE(waitUntil([&] { return shownIds() == QList<qint64>{ids[1]}; }, 5000));
    EXPECT_EQ(browser->countLabel()->text(), QStringLiteral("Sessions: 1"));
    browser->filterEdit()->clear();  // set by the program: at once
    EXPECT_EQ(shownIds().size(), 3);

    QComboBox* state = browser->stateFilter();
    state->setCurrentIndex(state->findData(static_cast<int>(archive::SessionState::Failed)));
    EXPECT_TRUE(shownIds().isEmpty());
    state->setCurrentIndex(state->findData(static_cast<int>(archive::SessionState::Done)));
    EXPECT_EQ(shownIds().size(), 3);
    QComboBox* kind = browser->kindFilter();
    kind->setCurrentIndex(kind->findData(QStringLiteral("device")));
    EXPECT_TRUE(shownIds().isEmpty());  // these were simulated
    kind->setCurrentIndex(kind->findData(QStringLiteral("simulator")));
    EXPECT_EQ(shownIds().size(), 3);
    // A selection stays through a new filter that still shows it, and a new order.
    browser->selectSessions({ids[0]});
    browser->filterEdit()->setText(QStringLiteral("hill"));
    EXPECT_EQ(browser->selectedSessionIds(), QList<qint64>{ids[0]});
    browser->table()->sortByColumn(SessionTableModel::Azimuth, Qt::DescendingOrder);
    EXPECT_EQ(shownIds(), (QList<qint64>{ids[2], ids[0]}));
    EXPECT_EQ(browser->selectedSessionIds(), QList<qint64>{ids[0]});
}

// The day range: each ticked end narrows the list to the sessions started on those local
// days (the expectation is worked out from each session's local date); a first day after the
// last is named in the count and leaves the list as it was.
TEST_F(Browser, TheDayRangeNarrowsToTheLocalDaysTickedAndAReversedRangeChangesNothing) {
    SimulatedSession early{QStringLiteral("Early"),
                           QString(),
                           QString(),
                           10.0,
                           20.0,
                           4,
                           false,
                           false,
                           QDateTime(QDate(2026, 2, 20), QTime(12, 0), Qt::UTC)};
    SimulatedSession late{QStringLiteral("Late"),
                          QString(),
                          QString(),
                          20.0,
                          20.0,
                          5,
                          false,
                          false,
                          QDateTime(QDate(2026, 3, 10), QTime(12, 0), Qt::UTC)};
    QList<std::pair<qint64, QDate>> all;  // every session with its local day
    for (const SimulatedSession* s : {&early, &late}) {
        const qint64 id = storeSimulated(t.archive, *s);
        ASSERT_GT(id, 0);
        all.push_back({id, s->createdUtc.toLocalTime().date()});
    }
    for (qint64 id : ids) all.push_back({id, t.archive.session(id)->createdUtc.toLocalTime().date()});
    browser->refresh();
    const auto expected = [&](QDate first, QDate last) {
        QList<qint64> out;
        for (const auto& [id, day] : all)
            if ((!first.isValid() || day >= first) && (!last.isValid() || day <= last)) out << id;
        std::sort(out.begin(), out.end());
        return out;
    };
    const auto shownSorted = [&] {
        QList<qint64> s = shownIds();
        std::sort(s.begin(), s.end());
        return s;
    };
    ASSERT_EQ(shownIds().size(), 5);
    EXPECT_FALSE(browser->fromDayEdit()->isEnabled());  // an end applies only while ticked

    const QDate middle = t.archive.session(ids[0])->createdUtc.toLocalTime().date();
    browser->fromDayEdit()->setDate(middle);  // not ticked yet: nothing changes
    EXPECT_EQ(shownIds().size(), 5);
    browser->fromDayCheck()->setChecked(true);
    EXPECT_TRUE(browser->fromDayEdit()->isEnabled());
    EXPECT_EQ(shownSorted(), expected(middle, QDate()));
    EXPECT_FALSE(shownSorted().contains(all[0].first));  // the early one
    browser->toDayEdit()->setDate(middle);
    browser->toDayCheck()->setChecked(true);
    EXPECT_EQ(shownSorted(), expected(middle, middle));
    EXPECT_EQ(browser->countLabel()->text(), QStringLiteral("Sessions: %1").arg(expected(middle, middle).size()));

    // Reversed: named, and the list and count stay.
    const QList<qint64> before = shownIds();
    browser->toDayEdit()->setDate(middle.addDays(-1));
    EXPECT_NE(browser->countLabel()->text().indexOf(QStringLiteral("after the last day")), -1)
        << browser->countLabel()->text().toStdString();
    EXPECT_EQ(shownIds(), before);

    browser->fromDayCheck()->setChecked(false);
    EXPECT_EQ(shownSorted(), expected(QDate(), middle.addDays(-1)));
    browser->toDayCheck()->setChecked(false);
    EXPECT_EQ(shownIds().size(), 5);
}

// An archive opened read-only: browse, show and export; reprocess and delete are disabled and
// refused, and the browser says so.
TEST_F(Browser, AReadOnlyArchiveDisablesTheWritingActions) {
    t.archive.close();
    ASSERT_EQ(t.archive.open(t.path(QStringLiteral("archive.sqlite")),
                             archive::OpenOptions{.createIfMissing = false, .readOnly = true}),
              QString());
    ArchiveBrowser ro(&t.archive);
    ro.setReadOnly(true);
    ro.resize(1280, 720);
    ro.show();
    EXPECT_TRUE(ro.readOnlyLabel()->isVisible());
    EXPECT_TRUE(ro.readOnlyLabel()->text().contains(QStringLiteral("Read only")));
    ro.selectSessions({ids[1]});
    EXPECT_FALSE(ro.action(ArchiveBrowser::Action::Delete)->isEnabled());
    EXPECT_FALSE(ro.action(ArchiveBrowser::Action::Reprocess)->isEnabled());
    EXPECT_TRUE(ro.action(ArchiveBrowser::Action::ExportJson)->isEnabled());
    ro.setConfirmation([](const QString&, const QString&) { return true; });
    EXPECT_FALSE(ro.deleteSelected());
    EXPECT_FALSE(ro.reprocessSelected(op::ReprocessOptions{}, false));
    EXPECT_EQ(t.archive.listSessions().size(), 3);
    EXPECT_EQ(t.archive.results(ids[1]).size(), 1);
    // Filtering and exporting work as on any archive.
    ro.filterEdit()->setText(QStringLiteral("quarry"));
    ASSERT_EQ(ro.table()->model()->rowCount(), 1);
    QTemporaryDir out;
    ro.selectSessions({ids[1]});
    EXPECT_FALSE(ro.exportSelected(ExportKind::Json, out.filePath(QStringLiteral("s.json"))).isEmpty());
    ASSERT_TRUE(waitUntil([&] { return ro.shownSessionId() == ids[1]; }));
    for (int i = 0; i < 5; ++i) QCoreApplication::processEvents();
    EXPECT_TRUE(ro.grab().toImage().save(QStringLiteral("/tmp/archive_browser_readonly.png")));
}

// A session without site and station is named without an empty field: "session 4 (date)",
// not "session 4 (, date)".
TEST_F(Browser, SessionLabelHasNoEmptyFieldWithoutSiteAndStation) {
    const SimulatedSession bare{QString(), QString(), QString(),
                                50.0,      20.0,      4,
                                false,     false,     QDateTime(QDate(2026, 3, 2), QTime(8, 0), Qt::UTC)};
    const qint64 id = storeSimulated(t.archive, bare);
    ASSERT_GT(id, 0);
    browser->refresh();
    const QString label = browser->sessionLabel(id);
    EXPECT_FALSE(label.contains(QStringLiteral("(,"))) << label.toStdString();
    EXPECT_TRUE(label.startsWith(QStringLiteral("session %1 (2026-").arg(id))) << label.toStdString();
    EXPECT_TRUE(browser->sessionLabel(ids[0]).contains(QStringLiteral("(Hill 7, ")))
        << browser->sessionLabel(ids[0]).toStdString();
}

TEST_F(Browser, RenderToPng) {
    browser->setCalibration(paperEq12(), QStringLiteral("eq12.json"));
    browser->selectSessions({ids[2]});
    ASSERT_TRUE(browser->reprocessSelected(op::ReprocessOptions{}, true));
    ASSERT_TRUE(waitUntil([&] { return browser->shownSessionId() == ids[2]; }));
    for (int i = 0; i < 5; ++i) QCoreApplication::processEvents();
    const QImage image = browser->grab().toImage();
    EXPECT_EQ(image.width(), 1280);
    EXPECT_TRUE(image.save(QStringLiteral("/tmp/archive_browser.png")));
}

// The details load in the background: a result for a session the user has left is dropped,
// so after a quick change of selection only the second session is ever shown.
TEST_F(Browser, SelectingTwoSessionsInQuickSuccessionShowsOnlyTheSecond) {
    SimulatedSession slow;
    slow.site = QStringLiteral("Long haul");
    slow.durationS = 240.0;  // still loading when the second selection comes
    const qint64 longId = storeSimulated(t.archive, slow);
    ASSERT_GT(longId, 0);
    browser->refresh();
    QList<qint64> shown;
    QObject::connect(browser.get(), &ArchiveBrowser::detailsShown, [&](qint64 id) { shown << id; });

    browser->selectSessions({longId});
    ASSERT_TRUE(waitUntil([&] { return browser->loadingSessionId() == longId; }));
    EXPECT_EQ(browser->shownSessionId(), -1);
    EXPECT_TRUE(browser->details()->toPlainText().contains(QStringLiteral("Loading session %1").arg(longId)))
        << browser->details()->toPlainText().toStdString();
    browser->selectSessions({ids[1]});
    ASSERT_TRUE(waitUntil([&] { return browser->shownSessionId() == ids[1]; }));
    waitUntil([] { return false; }, 1500);  // time for the long session's load to finish and be dropped
    EXPECT_EQ(shown, QList<qint64>{ids[1]});
    EXPECT_EQ(browser->shownSessionId(), ids[1]);
    const QString text = browser->details()->toPlainText();
    EXPECT_TRUE(text.contains(QStringLiteral("Quarry"))) << text.toStdString();
    EXPECT_FALSE(text.contains(QStringLiteral("Long haul")));
}

// A session deleted by another program after the list was read: a message in the pane.
TEST_F(Browser, ASessionThatVanishedGivesAMessageInThePane) {
    archive::Archive other;
    ASSERT_EQ(other.open(t.archive.path()), QString());
    ASSERT_EQ(other.deleteSession(ids[0]), QString());
    QList<qint64> shown;
    QObject::connect(browser.get(), &ArchiveBrowser::detailsShown, [&](qint64 id) { shown << id; });
    browser->selectSessions({ids[0]});
    ASSERT_TRUE(waitUntil([&] { return !shown.isEmpty(); }));
    EXPECT_EQ(browser->shownSessionId(), -1);
    const QString text = browser->details()->toPlainText();
    EXPECT_TRUE(text.contains(QStringLiteral("Session %1 cannot be shown").arg(ids[0]))) << text.toStdString();
}

}  // namespace
}  // namespace nf::test
