// Schema step 4, a stable uuid on every result: a version-3 file with results is migrated (each
// result gets a distinct uuid, derived from what it is, and nothing else changes), read as it is
// when opened read-only (the same uuids), and afterwards the database itself keeps every result
// with a unique uuid and never changed.
#include <gtest/gtest.h>

#include <QRegularExpression>
#include <QSet>
#include <QSqlRecord>
#include <QUuid>

#include <bit>

#include "archive_fixtures.h"

namespace nf::archive::test {
namespace {

using ResultUuidTest = TempArchiveTest;

/// The schema as version 3 of the program had it.
std::vector<Migration> versionThree() {
    const auto& real = Archive::schemaMigrations();
    return {real.begin(), real.begin() + 3};
}

/// Every row of `table` in id order, all columns but `skip`, as text (doubles by their bits).
QStringList dumpRows(QSqlDatabase& db, const QString& table, const QString& skip = {}) {
    QStringList rows;
    QSqlQuery q(db);
    EXPECT_TRUE(q.exec(QStringLiteral("SELECT * FROM %1 ORDER BY 1").arg(table))) << str(q.lastError().text());
    while (q.next()) {
        QStringList cells;
        for (int c = 0; c < q.record().count(); ++c) {
            if (q.record().fieldName(c) == skip) continue;
            const QVariant v = q.value(c);
            cells << (v.typeId() == QMetaType::Double ? QString::number(std::bit_cast<quint64>(v.toDouble()), 16)
                                                      : v.toString());
        }
        rows << cells.join(QChar(0x1f));
    }
    return rows;
}

/// The documented derivation of an older result's uuid (docs/archive.md section 2), written
/// out here again: it must never change, or a laptop and its server would disagree.
QString documentedUuid(const QString& sessionUuid, const QString& created, const QString& label, const QString& options,
                       double azimuth, double sigma, int occurrence) {
    const QChar sep(0x1f);
    const QString name = QStringList{sessionUuid,
                                     created,
                                     label,
                                     options,
                                     QString::number(std::bit_cast<quint64>(azimuth), 16),
                                     QString::number(std::bit_cast<quint64>(sigma), 16),
                                     QString::number(occurrence)}
                             .join(sep);
    return QUuid::createUuidV5(QUuid(QStringLiteral("3f0c2a5e-8d1b-4c6e-9a47-52e1b7d90c14")), name)
        .toString(QUuid::WithoutBraces);
}

TEST_F(ResultUuidTest, AVersionThreeArchiveIsMigratedEachResultGetsADistinctUuidAndNothingElseChanges) {
    const QDateTime at = QDateTime::fromString(QStringLiteral("2026-12-01T08:00:00.125Z"), Qt::ISODateWithMs);
    QList<qint64> sessions;
    {
        Archive v3(versionThree());
        ASSERT_EQ(v3.open(path_), "");
        for (int i = 0; i < 2; ++i) {
            const qint64 id = v3.createSession(fullSession());
            ASSERT_EQ(v3.appendSamples(id, randomSamples(5000, 40 + i)), "");
            ASSERT_EQ(v3.finishSession(id, SessionState::Done), "");
            // Twice the same result in one session, and the same again in the other session:
            // every one of them is a result of its own and gets a uuid of its own.
            ResultRecord r;
            r.createdUtc = at;
            r.azimuth_rad = 1.0 / 3.0;
            r.sigma_rad = 4.8e-6;
            r.optionsJson = QStringLiteral(R"({"whole_turns": true})");
            ASSERT_GT(v3.addResult(id, r), 0);
            ASSERT_GT(v3.addResult(id, r), 0);
            r.label = QStringLiteral("reprocess");
            r.azimuth_rad = 2.5;
            ASSERT_GT(v3.addResult(id, r), 0);
            sessions << id;
        }
    }
    QStringList before[5];
    const QString tables[5] = {QStringLiteral("sessions"), QStringLiteral("results"), QStringLiteral("chunks"),
                               QStringLiteral("jobs"), QStringLiteral("nf_meta")};
    withRawDb(path_, [&](QSqlDatabase& db) {
        EXPECT_EQ(rawScalar(db, QStringLiteral("PRAGMA user_version")).toInt(), 3);
        for (int t = 0; t < 5; ++t) before[t] = dumpRows(db, tables[t]);
    });
    EXPECT_EQ(before[1].size(), 6);

    // Read only, as it is: nothing is written, and the results have the uuids the migration gives.
    QHash<qint64, QStringList> readOnlyUuids;
    {
        Archive reader;
        ASSERT_EQ(reader.open(path_, OpenOptions{.createIfMissing = false, .readOnly = true}), "");
        for (qint64 id : sessions)
            for (const ResultRecord& r : reader.results(id)) readOnlyUuids[id] << r.uuid;
    }
    withRawDb(path_,
              [](QSqlDatabase& db) { EXPECT_EQ(rawScalar(db, QStringLiteral("PRAGMA user_version")).toInt(), 3); });

    // Up to step 4 alone, so that "nothing else changes" holds for the tables step 5 adds to.
    const auto& real = Archive::schemaMigrations();
    Archive a(std::vector<Migration>(real.begin(), real.begin() + 4));
    ASSERT_EQ(a.open(path_), "");
    QSet<QString> all;
    for (qint64 id : sessions) {
        const QString sessionUuid = a.session(id)->uuid;
        const QList<ResultRecord> results = a.results(id);
        ASSERT_EQ(results.size(), 3);
        QStringList uuids;
        for (const ResultRecord& r : results) {
            uuids << r.uuid;
            all.insert(r.uuid);
            EXPECT_EQ(QUuid::fromString(r.uuid).version(), QUuid::Sha1) << str(r.uuid);
        }
        EXPECT_EQ(uuids, readOnlyUuids.value(id));
        const QString created = QStringLiteral("2026-12-01T08:00:00.125Z");
        const QString options = QStringLiteral(R"({"whole_turns": true})");
        EXPECT_EQ(uuids[0], documentedUuid(sessionUuid, created, "live", options, 1.0 / 3.0, 4.8e-6, 0));
        EXPECT_EQ(uuids[1], documentedUuid(sessionUuid, created, "live", options, 1.0 / 3.0, 4.8e-6, 1));
        EXPECT_EQ(uuids[2], documentedUuid(sessionUuid, created, "reprocess", options, 2.5, 4.8e-6, 0));
    }
    EXPECT_EQ(all.size(), 6);  // distinct, also between the two alike sessions
    // A result stored now gets a random uuid.
    ResultRecord later;
    later.azimuth_rad = 2.0;
    ASSERT_GT(a.addResult(sessions[0], later), 0);
    const QString fresh = a.results(sessions[0]).last().uuid;
    EXPECT_EQ(QUuid::fromString(fresh).version(), QUuid::Random) << str(fresh);
    EXPECT_FALSE(all.contains(fresh));
    a.close();

    withRawDb(path_, [&](QSqlDatabase& db) {
        EXPECT_EQ(rawScalar(db, QStringLiteral("PRAGMA user_version")).toInt(), 4);
        for (int t = 0; t < 5; ++t) {
            QStringList after = dumpRows(db, tables[t], t == 1 ? QStringLiteral("uuid") : QString());
            if (t == 1) after.removeLast();  // the result added after the migration
            EXPECT_EQ(after, before[t]) << str(tables[t]);
        }
    });
}

TEST_F(ResultUuidTest, TheDatabaseKeepsEveryResultWithAUniqueUuidAndNeverChanged) {
    Archive a;
    ASSERT_EQ(a.open(path_), "");
    const qint64 id = a.createSession(fullSession());
    ASSERT_EQ(a.finishSession(id, SessionState::Done), "");
    ResultRecord r;
    r.uuid = QStringLiteral("{6A1D3C2B-0E4F-4A5B-8C7D-9E0F1A2B3C4D}");
    ASSERT_GT(a.addResult(id, r), 0) << str(a.lastError());
    EXPECT_EQ(a.results(id).front().uuid, "6a1d3c2b-0e4f-4a5b-8c7d-9e0f1a2b3c4d");  // as the program writes uuids
    EXPECT_EQ(a.addResult(id, r), -1);
    EXPECT_TRUE(a.lastError().contains(QStringLiteral("UNIQUE constraint failed: results.uuid"))) << str(a.lastError());
    r.uuid = QStringLiteral("not-a-uuid");
    EXPECT_EQ(a.addResult(id, r), -1);
    EXPECT_EQ(a.lastError(), "result: the uuid \"not-a-uuid\" is not a UUID");
    EXPECT_EQ(a.results(id).size(), 1);
    a.close();
    withRawDb(path_, [&](QSqlDatabase& db) {
        QString e;
        EXPECT_FALSE(rawExec(db, QStringLiteral("UPDATE results SET label = 'x'"), &e));
        EXPECT_TRUE(e.contains(QStringLiteral("results are never overwritten"))) << str(e);
        EXPECT_FALSE(rawExec(db, QStringLiteral("UPDATE results SET uuid = 'x'"), &e));
        EXPECT_FALSE(rawExec(db,
                             QStringLiteral("INSERT INTO results (session_id, created_utc, label, options_json, "
                                            "compensated, azimuth_rad, sigma_rad, earth_rate_ratio, residual_rms_rad, "
                                            "samples, turns, dropped_samples, rate_stability, tilt_rad) VALUES "
                                            "(%1, 'now', 'raw', '{}', 0, 0, 0, 0, 0, 0, 0, 0, 0, 0)")
                                 .arg(id),
                             &e));
        EXPECT_TRUE(e.contains(QStringLiteral("a result needs its uuid"))) << str(e);
        EXPECT_EQ(rawScalar(db, QStringLiteral("SELECT count(*) FROM results")).toInt(), 1);
    });
}

}  // namespace
}  // namespace nf::archive::test
