// The archive's session table: columns, numeric sorting through a proxy, unit formatting,
// the filter text, refresh.
#include <gtest/gtest.h>

#include <QSortFilterProxyModel>

#include "app/presentation/angle_text.h"
#include "app/presentation/session_table_model.h"
#include "archive_sessions.h"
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
    // The sort value does not depend on the unit.
    EXPECT_DOUBLE_EQ(m.data(m.index(quarry, SessionTableModel::Azimuth), SessionTableModel::SortRole).toDouble(),
                     100.25 * kDegToRad);
}

TEST_F(SessionTable, SortingIsNumericNotTextual) {
    SessionTableModel m(&t.archive);
    ASSERT_EQ(m.refresh(), QString());
    QSortFilterProxyModel proxy;
    proxy.setSourceModel(&m);

    // As display text the azimuths would sort 100.25, 359.75, 45, 9.5: the test can tell.
    proxy.setSortRole(Qt::DisplayRole);
    proxy.sort(SessionTableModel::Azimuth, Qt::AscendingOrder);
    const QList<qint64> textual = idsInOrder(proxy);

    proxy.setSortRole(SessionTableModel::SortRole);
    proxy.sort(SessionTableModel::Azimuth, Qt::AscendingOrder);
    const QList<qint64> numeric = idsInOrder(proxy);
    EXPECT_EQ(numeric, (QList<qint64>{failedId, ids[0], ids[2], ids[1], ids[3]}));  // no result first
    EXPECT_NE(numeric, textual);

    proxy.sort(SessionTableModel::Sigma, Qt::DescendingOrder);
    EXPECT_EQ(idsInOrder(proxy), (QList<qint64>{ids[2], ids[0], ids[3], ids[1], failedId}));
    proxy.sort(SessionTableModel::Date, Qt::AscendingOrder);
    EXPECT_EQ(idsInOrder(proxy), (QList<qint64>{ids[0], ids[1], ids[2], ids[3], failedId}));
    proxy.sort(SessionTableModel::Id, Qt::DescendingOrder);
    EXPECT_EQ(idsInOrder(proxy).first(), failedId);
}

TEST_F(SessionTable, FilterTextHasStationSiteNotesAndState) {
    SessionTableModel m(&t.archive);
    ASSERT_EQ(m.refresh(), QString());
    QSortFilterProxyModel proxy;
    proxy.setSourceModel(&m);
    proxy.setFilterRole(SessionTableModel::FilterRole);
    proxy.setFilterKeyColumn(0);
    proxy.setFilterCaseSensitivity(Qt::CaseInsensitive);
    proxy.setFilterFixedString(QStringLiteral("hill"));
    EXPECT_EQ(proxy.rowCount(), 2);
    proxy.setFilterFixedString(QStringLiteral("reference PILLAR"));  // notes
    ASSERT_EQ(proxy.rowCount(), 1);
    EXPECT_EQ(proxy.data(proxy.index(0, 0), SessionTableModel::SessionIdRole).toLongLong(), ids[1]);
    proxy.setFilterFixedString(QStringLiteral("bm-2"));  // station
    EXPECT_EQ(proxy.rowCount(), 1);
    proxy.setFilterFixedString(QStringLiteral("failed"));  // state
    ASSERT_EQ(proxy.rowCount(), 1);
    EXPECT_EQ(proxy.data(proxy.index(0, 0), SessionTableModel::SessionIdRole).toLongLong(), failedId);
    proxy.setFilterFixedString(QStringLiteral("nowhere"));
    EXPECT_EQ(proxy.rowCount(), 0);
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

}  // namespace
}  // namespace nf::test
