// The archive's session table: columns, numeric sorting and filtering by the database, unit
// formatting, refresh, and paging (the model holds pages, not every session).
#include <gtest/gtest.h>

#include <QTemporaryDir>

#include <algorithm>
#include <tuple>

#include "app/presentation/angle_text.h"
#include "app/presentation/session_table_model.h"
#include "archive_sessions.h"
#include "bulk_sessions.h"
#include "qt_wait.h"

namespace nf::test {
namespace {

using op::SessionTableModel;
using units::AngleUnit;

QDateTime at(int minutes) { return QDateTime(QDate(2026, 3, 1), QTime(8, 0), Qt::UTC).addSecs(60 * minutes); }

// Sessions whose azimuths sort differently as text ("100..." < "45..." < "9...") and as numbers.
class SessionTable : public ::testing::Test {
protected:
    void SetUp() override {
        qtApp();
        struct Row {
            const char* site;
            const char* station;
            const char* notes;
            double azimuthDeg, sigmaArcsec;
        };
        const Row rows[] = {{"Hill 7", "BM-1", "windy", 9.5, 12.0},
                            {"Quarry", "", "calm; reference pillar", 100.25, 3.5},
                            {"Hill 7", "BM-2", "", 45.0, 40.0},
                            {"Roof", "", "", 359.75, 8.0}};
        int minute = 0;
        for (const Row& r : rows) {
            archive::SessionRecord s;
            s.siteName = QString::fromUtf8(r.site);
            s.stationId = QString::fromUtf8(r.station);
            s.notes = QString::fromUtf8(r.notes);
            s.latitude_rad = 0.5;
            s.createdUtc = at(minute++);
            const qint64 id = t.archive.createSession(s);
            ASSERT_GT(id, 0);
            archive::ResultRecord res;
            res.azimuth_rad = r.azimuthDeg * kDegToRad;
            res.sigma_rad = r.sigmaArcsec * kArcsecToRad;
            res.compensated = r.azimuthDeg > 100.0;
            ASSERT_GT(t.archive.addResult(id, res), 0);
            ASSERT_EQ(t.archive.finishSession(id, archive::SessionState::Done), QString());
            ids.push_back(id);
        }
        // A failed session without a result, the newest.
        archive::SessionRecord failed;
        failed.siteName = QStringLiteral("Tunnel");
        failed.latitude_rad = 0.5;
        failed.createdUtc = at(minute++);
        failedId = t.archive.createSession(failed);
        ASSERT_GT(failedId, 0);
        ASSERT_EQ(t.archive.finishSession(failedId, archive::SessionState::Failed, QStringLiteral("link lost")),
                  QString());
    }

    QString text(const QAbstractItemModel& m, int row, int column) const {
        return m.data(m.index(row, column)).toString();
    }
    QList<qint64> idsInOrder(const QAbstractItemModel& m) const {
        QList<qint64> out;
        for (int r = 0; r < m.rowCount(); ++r)
            out << m.data(m.index(r, 0), SessionTableModel::SessionIdRole).toLongLong();
        return out;
    }

    TempArchive t;
    QList<qint64> ids;
    qint64 failedId = 0;
};

TEST_F(SessionTable, ColumnsShowTheLatestResultNewestFirst) {
    SessionTableModel m(&t.archive);
    ASSERT_EQ(m.refresh(), QString());
    ASSERT_EQ(m.rowCount(), 5);
    ASSERT_EQ(m.columnCount(), SessionTableModel::ColumnCount);
    EXPECT_EQ(m.headerData(SessionTableModel::Azimuth, Qt::Horizontal).toString(), QStringLiteral("Azimuth"));
    EXPECT_EQ(m.headerData(SessionTableModel::State, Qt::Horizontal).toString(), QStringLiteral("State"));

    // Newest first: the failed session, then the roof (359.75 deg).
    EXPECT_EQ(m.sessionId(0), failedId);
    EXPECT_EQ(m.sessionId(1), ids[3]);
    EXPECT_EQ(m.sessionId(5), -1);
    EXPECT_EQ(m.rowOf(ids[0]), 4);
    EXPECT_EQ(m.rowOf(9999), -1);

    EXPECT_EQ(text(m, 0, SessionTableModel::State), QStringLiteral("Failed"));
    EXPECT_EQ(text(m, 0, SessionTableModel::Azimuth), QStringLiteral("—"));
    EXPECT_EQ(text(m, 0, SessionTableModel::Compensated), QStringLiteral("—"));
    EXPECT_EQ(text(m, 1, SessionTableModel::Azimuth), QStringLiteral("359.75000°"));
    EXPECT_EQ(text(m, 1, SessionTableModel::Sigma), QStringLiteral("8.0\""));
    EXPECT_EQ(text(m, 1, SessionTableModel::Compensated), QStringLiteral("yes"));
    EXPECT_EQ(text(m, 1, SessionTableModel::State), QStringLiteral("Done"));
    EXPECT_EQ(text(m, 1, SessionTableModel::Id), QString::number(ids[3]));
    EXPECT_EQ(text(m, 4, SessionTableModel::Site), QStringLiteral("BM-1 / Hill 7"));
    EXPECT_EQ(text(m, 3, SessionTableModel::Site), QStringLiteral("Quarry"));
    EXPECT_EQ(text(m, 4, SessionTableModel::Compensated), QStringLiteral("no"));
    // Local time display of the UTC creation time.
    EXPECT_EQ(text(m, 4, SessionTableModel::Date), at(0).toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss")));
}

TEST_F(SessionTable, TheAngleUnitReformatsAzimuthAndSigma) {
    SessionTableModel m(&t.archive);
    ASSERT_EQ(m.refresh(), QString());
    int changed = 0;
    QObject::connect(&m, &QAbstractItemModel::dataChanged, [&] { ++changed; });
    m.setAngleUnit(AngleUnit::Mil);
    EXPECT_EQ(changed, 1);
    const int quarry = m.rowOf(ids[1]);
    // 100.25 deg = 1782.222 mil; 3.5" = 0.0173 mil.
    EXPECT_EQ(text(m, quarry, SessionTableModel::Azimuth), QStringLiteral("1782.222 mil"));
    EXPECT_EQ(text(m, quarry, SessionTableModel::Sigma), QStringLiteral("0.017 mil"));
    m.setAngleUnit(AngleUnit::Dms);
    EXPECT_EQ(text(m, quarry, SessionTableModel::Azimuth), QStringLiteral("100°15'00.00\""));
    EXPECT_EQ(text(m, quarry, SessionTableModel::Sigma), QStringLiteral("3.5\""));
    m.setAngleUnit(AngleUnit::Gon);
    EXPECT_EQ(text(m, quarry, SessionTableModel::Azimuth), op::azimuthText(100.25 * kDegToRad, AngleUnit::Gon));
    EXPECT_TRUE(text(m, quarry, SessionTableModel::Azimuth).startsWith(QStringLiteral("111.38889")));
    // The order does not depend on the unit: it is the database's, over radians.
    m.sort(SessionTableModel::Azimuth, Qt::AscendingOrder);
    EXPECT_EQ(idsInOrder(m), (QList<qint64>{failedId, ids[0], ids[2], ids[1], ids[3]}));
}

TEST_F(SessionTable, SortingIsNumericNotTextual) {
    SessionTableModel m(&t.archive);
    ASSERT_EQ(m.refresh(), QString());
    // As display text the azimuths would sort 100.25, 359.75, 45, 9.5: the test can tell.
    m.sort(SessionTableModel::Azimuth, Qt::AscendingOrder);
    QList<QString> shown;
    for (int r = 0; r < m.rowCount(); ++r) shown << text(m, r, SessionTableModel::Azimuth);
    QList<QString> textual = shown;
    std::sort(textual.begin(), textual.end());
    const QList<qint64> numeric = idsInOrder(m);
    EXPECT_EQ(numeric, (QList<qint64>{failedId, ids[0], ids[2], ids[1], ids[3]}));  // no result first
    EXPECT_NE(shown, textual);

    m.sort(SessionTableModel::Sigma, Qt::DescendingOrder);
    EXPECT_EQ(idsInOrder(m), (QList<qint64>{ids[2], ids[0], ids[3], ids[1], failedId}));
    m.sort(SessionTableModel::Date, Qt::AscendingOrder);
    EXPECT_EQ(idsInOrder(m), (QList<qint64>{ids[0], ids[1], ids[2], ids[3], failedId}));
    m.sort(SessionTableModel::Id, Qt::DescendingOrder);
    EXPECT_EQ(idsInOrder(m).first(), failedId);
    // The site column as shown, in any case: "bm-1 / hill 7" < "bm-2 / hill 7" < "quarry" < ...
    m.sort(SessionTableModel::Site, Qt::AscendingOrder);
    EXPECT_EQ(idsInOrder(m), (QList<qint64>{ids[0], ids[2], ids[1], ids[3], failedId}));
    EXPECT_EQ(m.rowOf(ids[1]), 2);  // the row of a session follows the order
}

TEST_F(SessionTable, TheFilterSearchesStationSiteNotesAndStateInTheDatabase) {
    SessionTableModel m(&t.archive);
    ASSERT_EQ(m.refresh(), QString());
    const auto filtered = [&](const QString& text) {
        archive::SessionFilter f;
        f.text = text;
        EXPECT_EQ(m.setFilter(f), QString());
        return idsInOrder(m);
    };
    EXPECT_EQ(filtered(QStringLiteral("hill")).size(), 2);
    EXPECT_EQ(filtered(QStringLiteral("reference PILLAR")), QList<qint64>{ids[1]});  // notes
    EXPECT_EQ(filtered(QStringLiteral("bm-2")), QList<qint64>{ids[2]});              // station
    EXPECT_EQ(filtered(QStringLiteral("failed")), QList<qint64>{failedId});          // state
    EXPECT_EQ(filtered(QStringLiteral("nowhere")), QList<qint64>{});
    EXPECT_EQ(m.rowOf(ids[0]), -1);  // not in the filter
    // The filter stays through a new order and a refresh.
    EXPECT_EQ(filtered(QStringLiteral("hill")).size(), 2);
    m.sort(SessionTableModel::Azimuth, Qt::DescendingOrder);
    EXPECT_EQ(idsInOrder(m), (QList<qint64>{ids[2], ids[0]}));
    ASSERT_EQ(m.refresh(), QString());
    EXPECT_EQ(idsInOrder(m), (QList<qint64>{ids[2], ids[0]}));
    // State alone, and the kind.
    archive::SessionFilter done;
    done.state = archive::SessionState::Done;
    ASSERT_EQ(m.setFilter(done), QString());
    EXPECT_EQ(m.rowCount(), 4);
    archive::SessionFilter simulated;
    simulated.source = QStringLiteral("simulator");
    ASSERT_EQ(m.setFilter(simulated), QString());
    EXPECT_EQ(m.rowCount(), 0);
}

// The states whose translated name holds the text go to the database with the filter (in
// English they are the stored names, which it searches anyway).
TEST_F(SessionTable, TheFilterFindsATranslatedStateName) {
    SessionTableModel m(&t.archive);
    ASSERT_EQ(m.refresh(), QString());
    archive::SessionFilter f;
    f.text = SessionTableModel::stateText(archive::SessionState::Failed).toUpper();
    ASSERT_EQ(m.setFilter(f), QString());
    EXPECT_EQ(m.filter().textStates, QList<archive::SessionState>{archive::SessionState::Failed});
    EXPECT_EQ(idsInOrder(m), QList<qint64>{failedId});
}

TEST_F(SessionTable, RefreshSeesNewSessionsAndKeepsTheTableOnAnError) {
    SessionTableModel m(&t.archive);
    ASSERT_EQ(m.refresh(), QString());
    ASSERT_EQ(m.rowCount(), 5);
    SimulatedSession s;
    s.site = QStringLiteral("Simulated");
    s.durationS = 20.0;
    const qint64 sim = storeSimulated(t.archive, s);
    ASSERT_GT(sim, 0);
    EXPECT_EQ(m.rowCount(), 5);  // until refreshed
    ASSERT_EQ(m.refresh(), QString());
    EXPECT_EQ(m.rowCount(), 6);
    EXPECT_EQ(m.sessionId(0), sim);
    EXPECT_EQ(text(m, 0, SessionTableModel::Azimuth),
              op::azimuthText(*t.archive.listSessions()[0].azimuth_rad, AngleUnit::Degrees));

    t.archive.close();
    const QString e = m.refresh();
    EXPECT_FALSE(e.isEmpty());
    EXPECT_EQ(m.rowCount(), 6);

    SessionTableModel none(nullptr);
    EXPECT_FALSE(none.refresh().isEmpty());
    EXPECT_EQ(none.rowCount(), 0);
}

// 5000 sessions: the model counts them all but holds only the pages the view asked for, and
// each row is the one the order puts there.
TEST(SessionTablePaging, HoldsPagesNotEverySession) {
    qtApp();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("many.sqlite"));
    {
        archive::Archive create;
        ASSERT_EQ(create.open(path), QString());
    }
    std::vector<BulkSession> sessions = makeBulkSessions(5000);
    ASSERT_EQ(insertBulkSessions(path, sessions), QString());
    // Newest first: the independent order of the list the sessions were made from.
    std::sort(sessions.begin(), sessions.end(), [](const BulkSession& a, const BulkSession& b) {
        return std::tie(b.createdUtc, b.id) < std::tie(a.createdUtc, a.id);
    });
    archive::Archive a;
    ASSERT_EQ(a.open(path), QString());
    SessionTableModel m(&a);
    ASSERT_EQ(m.refresh(), QString());
    ASSERT_EQ(m.rowCount(), 5000);
    EXPECT_EQ(m.heldRows(), SessionTableModel::kPageRows);  // the first page only
    const qsizetype bound = SessionTableModel::kPageRows * SessionTableModel::kCachedPages;
    for (int r = 0; r < m.rowCount(); ++r) {
        ASSERT_EQ(m.sessionId(r), sessions[static_cast<std::size_t>(r)].id) << "row " << r;
        ASSERT_LE(m.heldRows(), bound);
    }
    EXPECT_EQ(m.heldRows(), bound);
    // Back to the top: read again, still bounded.
    EXPECT_EQ(m.sessionId(0), sessions[0].id);
    EXPECT_LE(m.heldRows(), bound);
    // A session far from the rows held is found by the database.
    EXPECT_EQ(m.rowOf(sessions[2500].id), 2500);
    // A new unit reformats every row without reading one.
    int changed = 0;
    QObject::connect(&m, &QAbstractItemModel::dataChanged, [&] { ++changed; });
    const qsizetype before = m.heldRows();
    m.setAngleUnit(AngleUnit::Gon);
    EXPECT_EQ(changed, 1);
    EXPECT_EQ(m.heldRows(), before);
}

}  // namespace
}  // namespace nf::test
