// The archive browser's server-side queries (app/archive/session_query.h): every sort key in
// both directions, with filters, paged, against the same filter and order computed here in C++
// over the list the sessions were made from; the text filter's wildcards taken literally; and
// schema steps 3 (its indexes) and 5 (the latest result's figures on the session row): an old
// archive migrates, a read-only open of an older archive still works.
#include <gtest/gtest.h>

#include <QTemporaryDir>

#include <algorithm>
#include <tuple>

#include "app/archive/archive.h"
#include "app/archive/session_query.h"
#include "archive_fixtures.h"
#include "bulk_sessions.h"

namespace nf::archive {
namespace {

using ::nf::test::BulkSession;
using test::rawScalar;
using test::withRawDb;

// The browser's site column as it shows it, lower case (the Site sort key).
QString siteKey(const BulkSession& b) {
    if (b.stationId.isEmpty()) return b.siteName.toLower();
    if (b.siteName.isEmpty()) return b.stationId.toLower();
    return (b.stationId + QStringLiteral(" / ") + b.siteName).toLower();
}

// The filter, decided here without SQL.
bool matches(const BulkSession& b, const SessionFilter& f) {
    const QString text = f.text.trimmed();
    if (!text.isEmpty()) {
        bool any = false;
        for (const QString& field : {b.stationId, b.siteName, b.notes, stateName(b.state), b.boardIdentity})
            any = any || field.contains(text, Qt::CaseInsensitive);
        any = any || f.textStates.contains(b.state);
        if (!any) return false;
    }
    if (f.fromUtc.isValid() && b.createdUtc < f.fromUtc) return false;
    if (f.toUtc.isValid() && b.createdUtc >= f.toUtc) return false;
    if (f.state && b.state != *f.state) return false;
    if (!f.source.isEmpty() && b.source != f.source) return false;
    return true;
}

// The order, decided here: each key as a number or a text, ties by id in the same direction.
QList<qint64> expectedIds(std::vector<BulkSession> all, const SessionFilter& f, const SessionOrder& o) {
    std::erase_if(all, [&](const BulkSession& b) { return !matches(b, f); });
    const auto number = [&](const BulkSession& b) -> double {
        switch (o.key) {
        case SessionSort::Date: return static_cast<double>(b.createdUtc.toMSecsSinceEpoch());
        case SessionSort::Azimuth: return b.azimuth_rad.value_or(-1.0);
        case SessionSort::Sigma: return b.sigma_rad.value_or(-1.0);
        case SessionSort::Compensated: return b.results == 0 ? -1.0 : (b.compensated ? 1.0 : 0.0);
        case SessionSort::State: return static_cast<double>(b.state);
        case SessionSort::Id: return static_cast<double>(b.id);
        case SessionSort::Site: return 0.0;
        }
        return 0.0;
    };
    // The Site key compares text, every other key a number; the id breaks ties.
    const auto key = [&](const BulkSession& b) {
        return o.key == SessionSort::Site ? std::make_tuple(0.0, siteKey(b), b.id)
                                          : std::make_tuple(number(b), QString(), b.id);
    };
    std::sort(all.begin(), all.end(), [&](const BulkSession& a, const BulkSession& b) {
        return o.descending ? key(b) < key(a) : key(a) < key(b);
    });
    QList<qint64> ids;
    for (const BulkSession& b : all) ids << b.id;
    return ids;
}

class SessionQueryTest : public ::testing::Test {
protected:
    void SetUp() override {
        ::nf::test::qtApp();
        path_ = dir_.filePath(QStringLiteral("archive.sqlite"));
        {
            Archive create;
            ASSERT_EQ(create.open(path_), "");
        }
        sessions_ = ::nf::test::makeBulkSessions(300);
        ASSERT_EQ(::nf::test::insertBulkSessions(path_, sessions_), "");
        ASSERT_EQ(archive_.open(path_), "");
    }

    QList<qint64> queriedIds(const SessionFilter& f, const SessionOrder& o, int pageRows) {
        SessionQuery q(archive_);
        QList<qint64> ids;
        for (qint64 offset = 0;; offset += pageRows) {
            QList<SessionSummary> page;
            EXPECT_EQ(q.page(f, o, offset, pageRows, page), "");
            for (const SessionSummary& s : page) ids << s.id;
            if (page.size() < pageRows) break;
        }
        return ids;
    }

    QTemporaryDir dir_;
    QString path_;
    std::vector<BulkSession> sessions_;
    Archive archive_;
};

TEST_F(SessionQueryTest, EveryKeyBothWaysFilteredAndPagedAsComputedHere) {
    std::vector<SessionFilter> filters(5);
    filters[1].text = QStringLiteral("  HILL ");  // blanks ignored, any case
    filters[2].text = QStringLiteral("bm-1");
    filters[2].state = SessionState::Done;
    filters[3].fromUtc = QDateTime(QDate(2025, 6, 1), QTime(0, 0), Qt::UTC);
    filters[3].toUtc = QDateTime(QDate(2026, 1, 1), QTime(0, 0), Qt::UTC);
    filters[3].source = QStringLiteral("simulator");
    filters[4].text = QStringLiteral("gyro-0003");  // the instrument
    filters[4].textStates = {SessionState::Aborted};
    SessionQuery q(archive_);
    for (const SessionFilter& f : filters) {
        const QList<qint64> all = expectedIds(sessions_, f, {SessionSort::Id, false});
        ASSERT_GT(all.size(), 3) << f.text.toStdString();  // every filter leaves something to order
        qint64 total = -1;
        ASSERT_EQ(q.count(f, total), "");
        EXPECT_EQ(total, all.size()) << f.text.toStdString();
        for (SessionSort key : {SessionSort::Date, SessionSort::Site, SessionSort::Azimuth, SessionSort::Sigma,
                                SessionSort::Compensated, SessionSort::State, SessionSort::Id})
            for (bool descending : {false, true}) {
                const SessionOrder o{key, descending};
                const QList<qint64> want = expectedIds(sessions_, f, o);
                const QList<qint64> got = queriedIds(f, o, 37);
                EXPECT_EQ(got, want) << "key " << static_cast<int>(key) << (descending ? " desc" : " asc")
                                     << ", filter '" << f.text.toStdString() << "'";
                // A session's position is its index in that order; one outside the filter has none.
                for (qsizetype i : {qsizetype(0), want.size() / 2, want.size() - 1}) {
                    qint64 pos = -2;
                    ASSERT_EQ(q.position(f, o, want[i], pos), "");
                    EXPECT_EQ(pos, i) << "key " << static_cast<int>(key) << " session " << want[i];
                }
            }
        for (const BulkSession& b : sessions_)
            if (!matches(b, f)) {
                qint64 pos = -2;
                ASSERT_EQ(q.position(f, {}, b.id, pos), "");
                EXPECT_EQ(pos, -1);
                break;
            }
    }
}

TEST_F(SessionQueryTest, ARowCarriesItsLatestResult) {
    QList<SessionSummary> page;
    ASSERT_EQ(SessionQuery(archive_).page({}, {SessionSort::Id, false}, 0, 1000, page), "");
    ASSERT_EQ(page.size(), static_cast<qsizetype>(sessions_.size()));
    for (qsizetype i = 0; i < page.size(); ++i) {
        const BulkSession& b = sessions_[static_cast<std::size_t>(i)];
        const SessionSummary& s = page[i];
        ASSERT_EQ(s.id, b.id);
        EXPECT_EQ(s.siteName, b.siteName);
        EXPECT_EQ(s.stationId, b.stationId);
        EXPECT_EQ(s.state, b.state);
        EXPECT_EQ(s.createdUtc, b.createdUtc);
        EXPECT_EQ(s.resultCount, b.results);
        EXPECT_EQ(s.azimuth_rad, b.azimuth_rad);  // the latest of two, not the first
        EXPECT_EQ(s.sigma_rad, b.sigma_rad);
        if (b.results > 0) {
            EXPECT_EQ(s.compensated, b.compensated);
        }
    }
}

TEST_F(SessionQueryTest, WildcardsInTheTextAreLiteral) {
    SessionRecord r;
    r.siteName = QStringLiteral("Lab");
    r.latitude_rad = 0.5;
    r.notes = QStringLiteral("100% done_ok");
    const qint64 literal = archive_.createSession(r);
    r.notes = QStringLiteral("1000 done-ok");  // what % and _ as wildcards would also find
    const qint64 other = archive_.createSession(r);
    ASSERT_GT(literal, 0);
    ASSERT_GT(other, 0);
    SessionQuery q(archive_);
    for (const QString& text : {QStringLiteral("0%"), QStringLiteral("e_o"), QStringLiteral("100% DONE_")}) {
        SessionFilter f;
        f.text = text;
        QList<SessionSummary> page;
        ASSERT_EQ(q.page(f, {}, 0, 10, page), "");
        ASSERT_EQ(page.size(), 1) << text.toStdString();
        EXPECT_EQ(page[0].id, literal);
    }
    SessionFilter f;
    f.text = QStringLiteral("!");  // the escape character itself
    qint64 total = -1;
    ASSERT_EQ(q.count(f, total), "");
    EXPECT_EQ(total, 0);
}

TEST_F(SessionQueryTest, BadPagesAndAClosedArchiveAreRefused) {
    QList<SessionSummary> page{SessionSummary{}};
    SessionQuery q(archive_);
    EXPECT_TRUE(q.page({}, {}, -1, 10, page).contains(QStringLiteral("offset")));
    EXPECT_EQ(page.size(), 1);  // left as it was
    archive_.close();
    qint64 total = 7;
    EXPECT_EQ(q.count({}, total), QStringLiteral("no archive is open"));
    EXPECT_EQ(total, 7);
}

// ---- schema step 3 ----------------------------------------------------------------------------

const QStringList kStepThreeIndexes = {QStringLiteral("sessions_by_instrument"), QStringLiteral("sessions_by_station"),
                                       QStringLiteral("sessions_by_state"), QStringLiteral("results_latest")};

int indexCount(QSqlDatabase& db) {
    return rawScalar(db, QStringLiteral("SELECT COUNT(*) FROM sqlite_master WHERE type = 'index' AND name IN "
                                        "('sessions_by_instrument', 'sessions_by_station', 'sessions_by_state', "
                                        "'results_latest')"))
        .toInt();
}

TEST(SchemaStepThree, AVersionTwoArchiveIsReadAsItIsAndMigratesOnAWritingOpen) {
    ::nf::test::qtApp();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("v2.sqlite"));
    const auto& real = Archive::schemaMigrations();
    ASSERT_GE(real.size(), 3u);
    {
        Archive v2(std::vector<Migration>(real.begin(), real.begin() + 2));
        ASSERT_EQ(v2.open(path), "");
    }
    ASSERT_EQ(::nf::test::insertBulkSessions(path, ::nf::test::makeBulkSessions(50)), "");
    withRawDb(path, [](QSqlDatabase& db) {
        EXPECT_EQ(rawScalar(db, QStringLiteral("PRAGMA user_version")).toInt(), 2);
        EXPECT_EQ(indexCount(db), 0);
    });
    qint64 readOnlyTotal = -1;
    QList<SessionSummary> readOnlyPage;
    {
        // Read only: no migration (nothing is written), and the browser's queries work on it.
        Archive reader;
        ASSERT_EQ(reader.open(path, OpenOptions{.createIfMissing = false, .readOnly = true}), "");
        SessionFilter f;
        f.text = QStringLiteral("bm-");
        ASSERT_EQ(SessionQuery(reader).count(f, readOnlyTotal), "");
        ASSERT_EQ(SessionQuery(reader).page(f, {SessionSort::Site, false}, 0, 100, readOnlyPage), "");
        EXPECT_GT(readOnlyTotal, 0);
        EXPECT_EQ(readOnlyPage.size(), readOnlyTotal);
    }
    withRawDb(path, [](QSqlDatabase& db) {
        EXPECT_EQ(rawScalar(db, QStringLiteral("PRAGMA user_version")).toInt(), 2);
        EXPECT_EQ(indexCount(db), 0);
    });
    {
        Archive writer(std::vector<Migration>(real.begin(), real.begin() + 3));  // up to step 3
        ASSERT_EQ(writer.open(path), "");
        SessionFilter f;
        f.text = QStringLiteral("bm-");
        qint64 total = -1;
        QList<SessionSummary> page;
        ASSERT_EQ(SessionQuery(writer).count(f, total), "");
        ASSERT_EQ(SessionQuery(writer).page(f, {SessionSort::Site, false}, 0, 100, page), "");
        EXPECT_EQ(total, readOnlyTotal);  // the indexes change the speed, never the rows
        ASSERT_EQ(page.size(), readOnlyPage.size());
        for (qsizetype i = 0; i < page.size(); ++i) EXPECT_EQ(page[i].id, readOnlyPage[i].id);
    }
    withRawDb(path, [](QSqlDatabase& db) {
        EXPECT_EQ(rawScalar(db, QStringLiteral("PRAGMA user_version")).toInt(), 3);
        EXPECT_EQ(indexCount(db), kStepThreeIndexes.size());
        // The instrument filter of a pull and the state filter of the browser use their index.
        QSqlQuery plan(db);
        ASSERT_TRUE(plan.exec(QStringLiteral(
            "EXPLAIN QUERY PLAN SELECT id FROM sessions WHERE board_identity = 'NF-GYRO-0001' ORDER BY created_utc")));
        QString steps;
        while (plan.next()) steps += plan.value(3).toString() + QLatin1Char('\n');
        EXPECT_TRUE(steps.contains(QStringLiteral("sessions_by_instrument"))) << steps.toStdString();
        EXPECT_FALSE(steps.contains(QStringLiteral("TEMP B-TREE"))) << steps.toStdString();  // no sort needed
        ASSERT_TRUE(plan.exec(QStringLiteral("EXPLAIN QUERY PLAN SELECT COUNT(*) FROM sessions WHERE state = 'Done'")));
        steps.clear();
        while (plan.next()) steps += plan.value(3).toString() + QLatin1Char('\n');
        EXPECT_TRUE(steps.contains(QStringLiteral("sessions_by_state"))) << steps.toStdString();
        // A sort by the latest result's azimuth reads it from its index, not from the table.
        ASSERT_TRUE(
            plan.exec(QStringLiteral("EXPLAIN QUERY PLAN SELECT (SELECT lr.azimuth_rad FROM results lr "
                                     "WHERE lr.session_id = 1 ORDER BY lr.id DESC LIMIT 1)")));
        steps.clear();
        while (plan.next()) steps += plan.value(3).toString() + QLatin1Char('\n');
        EXPECT_TRUE(steps.contains(QStringLiteral("COVERING INDEX results_latest"))) << steps.toStdString();
    });
}

}  // namespace
}  // namespace nf::archive

// ---- schema step 5 ----------------------------------------------------------------------------

namespace nf::archive {
namespace {

QString planOf(QSqlDatabase& db, const QString& sql) {
    QSqlQuery plan(db);
    EXPECT_TRUE(plan.exec(QStringLiteral("EXPLAIN QUERY PLAN ") + sql)) << plan.lastError().text().toStdString();
    QString steps;
    while (plan.next()) steps += plan.value(3).toString() + QLatin1Char('\n');
    return steps;
}

// A version-4 archive is sorted by its latest results as it is (read only) and after the
// migration, in the order computed here; the migration copies each session's latest figures
// (checked against the list the sessions were made from), a new result moves its session, and
// the sort reads the new index in order instead of sorting.
TEST(SchemaStepFive, TheLatestFiguresAreCopiedKeptAndSortedByIndex) {
    ::nf::test::qtApp();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("v4.sqlite"));
    const auto& real = Archive::schemaMigrations();
    ASSERT_GE(real.size(), 5u);
    {
        Archive v4(std::vector<Migration>(real.begin(), real.begin() + 4));
        ASSERT_EQ(v4.open(path), "");
    }
    std::vector<::nf::test::BulkSession> sessions = ::nf::test::makeBulkSessions(200);
    ASSERT_EQ(::nf::test::insertBulkSessions(path, sessions), "");
    const auto allPages = [](Archive& a, const SessionOrder& o) {
        QList<qint64> ids;
        for (qint64 offset = 0;; offset += 64) {
            QList<SessionSummary> page;
            EXPECT_EQ(SessionQuery(a).page({}, o, offset, 64, page), "");
            for (const SessionSummary& s : page) ids << s.id;
            if (page.size() < 64) break;
        }
        return ids;
    };
    const SessionOrder byAzimuth{SessionSort::Azimuth, true};
    {
        Archive reader;
        ASSERT_EQ(reader.open(path, OpenOptions{.createIfMissing = false, .readOnly = true}), "");
        EXPECT_EQ(allPages(reader, byAzimuth), expectedIds(sessions, {}, byAzimuth));
        EXPECT_EQ(allPages(reader, {SessionSort::Sigma, false}),
                  expectedIds(sessions, {}, {SessionSort::Sigma, false}));
    }
    withRawDb(path,
              [](QSqlDatabase& db) { EXPECT_EQ(rawScalar(db, QStringLiteral("PRAGMA user_version")).toInt(), 4); });

    Archive writer(std::vector<Migration>(real.begin(), real.begin() + 5));
    ASSERT_EQ(writer.open(path), "");
    withRawDb(path, [&](QSqlDatabase& db) {
        EXPECT_EQ(rawScalar(db, QStringLiteral("PRAGMA user_version")).toInt(), 5);
        for (const ::nf::test::BulkSession& b : sessions) {
            const QString where = QStringLiteral(" FROM sessions WHERE id = %1").arg(b.id);
            EXPECT_EQ(rawScalar(db, QStringLiteral("SELECT latest_azimuth_rad") + where).toDouble(),
                      b.azimuth_rad.value_or(-1.0));
            EXPECT_EQ(rawScalar(db, QStringLiteral("SELECT latest_sigma_rad") + where).toDouble(),
                      b.sigma_rad.value_or(-1.0));
            EXPECT_EQ(rawScalar(db, QStringLiteral("SELECT latest_compensated") + where).toInt(),
                      b.results == 0 ? -1 : (b.compensated ? 1 : 0));
        }
        const QString steps = planOf(db, QStringLiteral("SELECT s.id FROM sessions s ORDER BY s.latest_azimuth_rad "
                                                        "DESC, s.id DESC LIMIT 200"));
        EXPECT_TRUE(steps.contains(QStringLiteral("sessions_by_latest_azimuth"))) << steps.toStdString();
        EXPECT_FALSE(steps.contains(QStringLiteral("TEMP B-TREE"))) << steps.toStdString();
    });
    for (SessionSort key : {SessionSort::Azimuth, SessionSort::Sigma, SessionSort::Compensated})
        for (bool descending : {true, false})
            EXPECT_EQ(allPages(writer, {key, descending}), expectedIds(sessions, {}, {key, descending}));

    // A reprocess of a session without a result, and a later result of one with results: each
    // session now sorts by its new latest figures.
    const auto noResult = std::find_if(sessions.begin(), sessions.end(), [](const auto& b) { return b.results == 0; });
    const auto withResult = std::find_if(sessions.begin(), sessions.end(), [](const auto& b) { return b.results > 0; });
    ASSERT_NE(noResult, sessions.end());
    ASSERT_NE(withResult, sessions.end());
    for (auto it : {noResult, withResult}) {
        ResultRecord r;
        r.label = QStringLiteral("reprocess");
        r.azimuth_rad = it == noResult ? 6.5 : 0.001;  // past every azimuth of the list, then before all
        r.sigma_rad = 1e-6;
        r.compensated = true;
        ASSERT_GT(writer.addResult(it->id, r), 0) << writer.lastError().toStdString();
        it->azimuth_rad = r.azimuth_rad;
        it->sigma_rad = r.sigma_rad;
        it->compensated = true;
        it->results += 1;
    }
    EXPECT_EQ(allPages(writer, byAzimuth).first(), noResult->id);
    for (SessionSort key : {SessionSort::Azimuth, SessionSort::Sigma, SessionSort::Compensated})
        EXPECT_EQ(allPages(writer, {key, true}), expectedIds(sessions, {}, {key, true}));
    qint64 pos = -1;
    ASSERT_EQ(SessionQuery(writer).position({}, byAzimuth, withResult->id, pos), "");
    EXPECT_EQ(pos, expectedIds(sessions, {}, byAzimuth).indexOf(withResult->id));
}

}  // namespace
}  // namespace nf::archive
