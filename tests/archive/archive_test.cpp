// The archive's contract: sessions round-trip with every field and their raw samples bit for
// bit, results are only ever added, listing order and content, deletion, recovery of
// orphaned sessions, chunk checksums, export to .nfr, and the errors of the API.
#include <gtest/gtest.h>

#include <QDir>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <chrono>
#include <cmath>
#include <map>
#include <thread>

#include "archive_fixtures.h"
#include "core/checksum.h"
#include "core/recording/binary_recording.h"
#include "qt_wait.h"

namespace nf::archive {
namespace {

using namespace nf::archive::test;
using namespace std::chrono_literals;

class ArchiveTest : public TempArchiveTest {};

qint64 rawCount(const QString& path, const QString& sql) {
    qint64 n = -1;
    withRawDb(path, [&](QSqlDatabase& db) { n = rawScalar(db, sql).toLongLong(); });
    return n;
}

TEST_F(ArchiveTest, NewArchiveIsCreatedComplete) {
    Archive a;
    ASSERT_EQ(a.open(path_), "");
    EXPECT_TRUE(a.isOpen());
    EXPECT_EQ(a.path(), path_);
    a.close();
    EXPECT_FALSE(a.isOpen());
    // Only the archive itself is left: the temporary it was built under is gone.
    EXPECT_EQ(QDir(dir_.path()).entryList(QDir::Files), QStringList{QStringLiteral("archive.sqlite")});
    withRawDb(path_, [](QSqlDatabase& db) {
        EXPECT_EQ(rawScalar(db, QStringLiteral("PRAGMA application_id")).toLongLong(), Archive::kApplicationId);
        EXPECT_EQ(rawScalar(db, QStringLiteral("PRAGMA user_version")).toInt(), Archive::schemaVersion());
        EXPECT_EQ(rawScalar(db, QStringLiteral("PRAGMA journal_mode")).toString(), QStringLiteral("wal"));
        EXPECT_EQ(rawScalar(db, QStringLiteral("SELECT value FROM nf_meta WHERE key = 'application'")).toString(),
                  QStringLiteral("northfinder-archive"));
    });
    // Opening an existing archive again works and does not recreate it.
    Archive b;
    ASSERT_EQ(b.open(path_, OpenOptions{.createIfMissing = false, .check = OpenOptions::Check::Full}), "");
}

TEST_F(ArchiveTest, DefaultPathIsInTheSharedDataLocation) {
    // One archive for the GUI and the CLI, whatever the program's own name.
    const QString p = Archive::defaultPath();
    EXPECT_EQ(p, QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation) +
                     QStringLiteral("/northfinder/archive.sqlite"));
}

TEST_F(ArchiveTest, SessionRoundTripWithEveryFieldAndSamplesBitExact) {
    const SessionRecord in = fullSession();
    const std::vector<Sample> samples = randomSamples(12'345, 7, 1000);
    qint64 id = 0;
    QDateTime before = QDateTime::currentDateTimeUtc().addMSecs(-1);
    {
        Archive a;
        ASSERT_EQ(a.open(path_), "");
        id = a.createSession(in);
        ASSERT_GT(id, 0) << str(a.lastError());
        // Irregular batches: chunk boundaries must not depend on how samples arrive.
        std::size_t at = 0;
        const std::size_t sizes[] = {1, 7, 100, 4096, 5000, 33, 4095, 2};
        for (std::size_t k = 0; at < samples.size(); ++k) {
            const std::size_t n = std::min(sizes[k % std::size(sizes)], samples.size() - at);
            ASSERT_EQ(a.appendSamples(id, std::span(samples).subspan(at, n)), "");
            at += n;
        }
        EXPECT_EQ(a.session(id)->sampleCount, static_cast<qint64>(samples.size()));
        ASSERT_EQ(a.finishSession(id, SessionState::Done, QStringLiteral("")), "");
    }
    Archive b;
    ASSERT_EQ(b.open(path_), "");
    const std::optional<SessionRecord> out = b.session(id);
    ASSERT_TRUE(out) << str(b.lastError());
    EXPECT_EQ(out->id, id);
    EXPECT_EQ(out->uuid.size(), 36);
    EXPECT_GE(out->createdUtc, before);
    EXPECT_EQ(out->createdUtc.timeSpec(), Qt::UTC);
    EXPECT_TRUE(out->finishedUtc.isValid());
    EXPECT_GE(out->finishedUtc, out->createdUtc);
    EXPECT_EQ(out->state, SessionState::Done);
    EXPECT_EQ(out->failureReason, "");
    EXPECT_EQ(out->sampleCount, 12'345);
    EXPECT_EQ(out->siteName, in.siteName);
    EXPECT_EQ(out->latitude_rad, in.latitude_rad);  // bit-exact, not approximately
    EXPECT_EQ(out->stationId, in.stationId);
    EXPECT_EQ(out->operatorName, in.operatorName);
    EXPECT_EQ(out->notes, in.notes);
    EXPECT_EQ(out->plan, in.plan);
    EXPECT_EQ(out->instrument.tilt_rad, in.instrument.tilt_rad);
    EXPECT_EQ(out->instrument.scale_factor_rad, in.instrument.scale_factor_rad);
    EXPECT_EQ(out->instrument.sample_rate_hz, in.instrument.sample_rate_hz);
    EXPECT_EQ(out->instrument.counts_per_turn, in.instrument.counts_per_turn);
    EXPECT_EQ(out->instrument.table_rate_rad_s, in.instrument.table_rate_rad_s);
    EXPECT_EQ(out->instrument.arw_rad_sqrt_s, in.instrument.arw_rad_sqrt_s);
    EXPECT_EQ(out->calibration, in.calibration);
    EXPECT_EQ(out->turntableIdentity, in.turntableIdentity);
    EXPECT_EQ(out->boardIdentity, in.boardIdentity);
    EXPECT_EQ(out->source, in.source);

    std::vector<Sample> back;
    ASSERT_EQ(b.readSamples(id, back), "");
    EXPECT_TRUE(sameSamples(back, samples));

    // Stored as chunks of at most 4096 samples in order, each with the CRC-32 of its
    // payload, and the payload is the .nfr block layout (little-endian records).
    withRawDb(path_, [&](QSqlDatabase& db) {
        QSqlQuery q(db);
        ASSERT_TRUE(q.exec(QStringLiteral("SELECT chunk_index, first_sample, sample_count, crc32, payload FROM chunks "
                                          "WHERE session_id = %1 ORDER BY chunk_index")
                               .arg(id)));
        qint64 index = 0, first = 0;
        while (q.next()) {
            EXPECT_EQ(q.value(0).toLongLong(), index);
            EXPECT_EQ(q.value(1).toLongLong(), first);
            const qint64 n = q.value(2).toLongLong();
            EXPECT_GE(n, 1);
            EXPECT_LE(n, 4096);
            const QByteArray payload = q.value(4).toByteArray();
            ASSERT_EQ(payload.size(), n * 32);
            EXPECT_EQ(static_cast<std::uint32_t>(q.value(3).toLongLong()), crc32(payload.constData(), payload.size()));
            const auto* p = reinterpret_cast<const unsigned char*>(payload.constData());
            const std::uint32_t seq = p[0] | p[1] << 8 | p[2] << 16 | static_cast<std::uint32_t>(p[3]) << 24;
            EXPECT_EQ(seq, samples[static_cast<std::size_t>(first)].sequence);
            ++index;
            first += n;
        }
        EXPECT_EQ(first, 12'345);
        EXPECT_GE(index, 4);  // 12345 / 4096 rounded up, and the irregular batches add more
    });
}

TEST_F(ArchiveTest, CalibrationHashIsComputedFromTheContentWhenNotGiven) {
    Archive a;
    ASSERT_EQ(a.open(path_), "");
    SessionRecord s = fullSession();
    s.calibration.sha256.clear();
    const qint64 id = a.createSession(s);
    ASSERT_GT(id, 0);
    EXPECT_EQ(
        a.session(id)->calibration.sha256,
        QString::fromLatin1(QCryptographicHash::hash(s.calibration.json.toUtf8(), QCryptographicHash::Sha256).toHex()));
    EXPECT_EQ(Archive::sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST_F(ArchiveTest, ResultsAreAddedNeverOverwritten) {
    Archive a;
    ASSERT_EQ(a.open(path_), "");
    const qint64 id = a.createSession(fullSession());
    ASSERT_GT(id, 0);
    ASSERT_EQ(a.appendSamples(id, randomSamples(100, 1)), "");
    ASSERT_EQ(a.finishSession(id, SessionState::Done), "");

    ResultRecord live;
    live.label = QStringLiteral("live");
    live.optionsJson = QStringLiteral(R"({"compensation":true,"whole_turns":true})");
    live.compensated = true;
    live.azimuth_rad = 1.2345678901234567;
    live.sigma_rad = 2.5e-5;
    live.earthRateRatio = 1.0012;
    live.residualRms_rad = 3.3e-6;
    live.samples = 599'000;
    live.turns = 16.5;
    live.droppedSamples = 3;
    live.rateStability = 2.1e-4;
    live.tilt_rad = 1.5e-5;
    live.uncompensatedAzimuth_rad = 1.2346;
    live.uncompensatedSigma_rad = 2.6e-5;
    const qint64 r1 = a.addResult(id, live);
    ASSERT_GT(r1, 0) << str(a.lastError());

    ResultRecord re;
    re.label = QStringLiteral("reprocess");
    re.optionsJson = QStringLiteral(R"({"compensation":false,"latitude_rad":0.7})");
    re.compensated = false;
    re.azimuth_rad = 1.3;
    re.sigma_rad = 3e-5;
    const qint64 r2 = a.addResult(id, re);
    ASSERT_GT(r2, r1);
    const qint64 r3 = a.addResult(id, re);  // the same options again: another row, not a replacement
    ASSERT_GT(r3, r2);

    const QList<ResultRecord> rs = a.results(id);
    ASSERT_EQ(rs.size(), 3);
    EXPECT_EQ(rs[0].id, r1);
    EXPECT_EQ(rs[0].sessionId, id);
    EXPECT_EQ(rs[0].label, "live");
    EXPECT_EQ(rs[0].optionsJson, live.optionsJson);
    EXPECT_TRUE(rs[0].compensated);
    EXPECT_EQ(rs[0].azimuth_rad, live.azimuth_rad);
    EXPECT_EQ(rs[0].sigma_rad, live.sigma_rad);
    EXPECT_EQ(rs[0].earthRateRatio, live.earthRateRatio);
    EXPECT_EQ(rs[0].residualRms_rad, live.residualRms_rad);
    EXPECT_EQ(rs[0].samples, live.samples);
    EXPECT_EQ(rs[0].turns, live.turns);
    EXPECT_EQ(rs[0].droppedSamples, live.droppedSamples);
    EXPECT_EQ(rs[0].rateStability, live.rateStability);
    EXPECT_EQ(rs[0].tilt_rad, live.tilt_rad);
    EXPECT_EQ(rs[0].uncompensatedAzimuth_rad, live.uncompensatedAzimuth_rad);
    EXPECT_EQ(rs[0].uncompensatedSigma_rad, live.uncompensatedSigma_rad);
    EXPECT_TRUE(rs[0].createdUtc.isValid());
    EXPECT_EQ(rs[1].label, "reprocess");
    EXPECT_FALSE(rs[1].compensated);
    EXPECT_FALSE(rs[1].uncompensatedAzimuth_rad.has_value());
    EXPECT_FALSE(rs[1].uncompensatedSigma_rad.has_value());
    EXPECT_EQ(rs[2].id, r3);

    // Not even SQL written behind the archive's back can overwrite a result or the samples.
    withRawDb(path_, [&](QSqlDatabase& db) {
        QString e;
        EXPECT_FALSE(rawExec(db, QStringLiteral("UPDATE results SET azimuth_rad = 0 WHERE id = %1").arg(r1), &e));
        EXPECT_TRUE(e.contains(QStringLiteral("never overwritten"))) << str(e);
        EXPECT_FALSE(rawExec(db, QStringLiteral("UPDATE chunks SET crc32 = 0"), &e));
        EXPECT_FALSE(rawExec(db, QStringLiteral("UPDATE sessions SET state = 'Running' WHERE id = %1").arg(id), &e));
        EXPECT_TRUE(e.contains(QStringLiteral("keeps its state"))) << str(e);
    });
    EXPECT_EQ(a.results(id)[0].azimuth_rad, live.azimuth_rad);

    // The listing shows the newest result.
    const QList<SessionSummary> list = a.listSessions();
    ASSERT_EQ(list.size(), 1);
    EXPECT_EQ(list[0].resultCount, 3);
    EXPECT_EQ(list[0].azimuth_rad, 1.3);
    EXPECT_EQ(list[0].sigma_rad, 3e-5);
    EXPECT_FALSE(list[0].compensated);
}

TEST_F(ArchiveTest, ResultsOfARunningSessionAndInvalidResults) {
    Archive a;
    ASSERT_EQ(a.open(path_), "");
    const qint64 id = a.createSession(fullSession());
    ResultRecord r;
    r.azimuth_rad = 0.5;
    r.sigma_rad = 1e-5;
    EXPECT_GT(a.addResult(id, r), 0);  // a live estimate while still running is fine

    ResultRecord bad = r;
    bad.sigma_rad = std::nan("");
    EXPECT_EQ(a.addResult(id, bad), -1);
    EXPECT_TRUE(a.lastError().contains(QStringLiteral("sigma is not a finite number"))) << str(a.lastError());
    bad = r;
    bad.uncompensatedAzimuth_rad = INFINITY;
    EXPECT_EQ(a.addResult(id, bad), -1);
    bad = r;
    bad.optionsJson = QStringLiteral("[1, 2]");
    EXPECT_EQ(a.addResult(id, bad), -1);
    EXPECT_TRUE(a.lastError().contains(QStringLiteral("JSON object"))) << str(a.lastError());
    bad = r;
    bad.label.clear();
    EXPECT_EQ(a.addResult(id, bad), -1);
    EXPECT_EQ(a.addResult(id + 100, r), -1);
    EXPECT_TRUE(a.lastError().contains(QStringLiteral("no session"))) << str(a.lastError());
    EXPECT_EQ(a.results(id).size(), 1);
    r.optionsJson.clear();  // empty options are stored as {}
    const qint64 rid = a.addResult(id, r);
    ASSERT_GT(rid, 0);
    EXPECT_EQ(a.results(id).last().optionsJson, QStringLiteral("{}"));
}

TEST_F(ArchiveTest, ListSessionsNewestFirstWithLatestResult) {
    Archive a;
    ASSERT_EQ(a.open(path_), "");
    const QDateTime t0 = QDateTime(QDate(2026, 12, 13), QTime(10, 0, 0, 250), Qt::UTC);
    struct Spec {
        QString site;
        QDateTime created;
        SessionState end;
        int samples;
        std::optional<double> azimuth;
    };
    const Spec specs[] = {
        {QStringLiteral("A"), t0, SessionState::Done, 5000, 0.25},
        {QStringLiteral("B"), t0.addSecs(3600), SessionState::Failed, 10, std::nullopt},
        {QStringLiteral("C"), t0.addDays(-1), SessionState::Aborted, 0, 2.5},
        {QStringLiteral("D"), t0.addMSecs(1), SessionState::Running, 300, std::nullopt},
    };
    std::map<QString, qint64> ids;
    for (const Spec& sp : specs) {
        SessionRecord s = fullSession(sp.site);
        s.stationId = sp.site + QStringLiteral("-mark");
        s.createdUtc = sp.created;
        const qint64 id = a.createSession(s);
        ASSERT_GT(id, 0) << str(a.lastError());
        ids[sp.site] = id;
        if (sp.samples) {
            ASSERT_EQ(a.appendSamples(id, randomSamples(static_cast<std::size_t>(sp.samples), 3)), "");
        }
        if (sp.azimuth) {
            ResultRecord r;
            r.azimuth_rad = *sp.azimuth - 0.1;
            r.sigma_rad = 1e-4;
            ASSERT_GT(a.addResult(id, r), 0);
            r.azimuth_rad = *sp.azimuth;
            r.sigma_rad = 2e-5;
            r.compensated = true;
            ASSERT_GT(a.addResult(id, r), 0);
        }
        if (sp.end != SessionState::Running) {
            ASSERT_EQ(a.finishSession(id, sp.end, QStringLiteral("why")), "");
        }
    }
    const QList<SessionSummary> list = a.listSessions();
    ASSERT_EQ(list.size(), 4) << str(a.lastError());
    EXPECT_EQ(list[0].siteName, "B");
    EXPECT_EQ(list[1].siteName, "D");  // one millisecond after A
    EXPECT_EQ(list[2].siteName, "A");
    EXPECT_EQ(list[3].siteName, "C");
    EXPECT_EQ(list[0].state, SessionState::Failed);
    EXPECT_EQ(list[1].state, SessionState::Running);
    EXPECT_EQ(list[2].state, SessionState::Done);
    EXPECT_EQ(list[3].state, SessionState::Aborted);
    EXPECT_EQ(list[0].createdUtc, t0.addSecs(3600));
    EXPECT_EQ(list[2].createdUtc, t0);
    EXPECT_EQ(list[2].id, ids["A"]);
    EXPECT_EQ(list[2].stationId, "A-mark");
    EXPECT_EQ(list[2].sampleCount, 5000);
    EXPECT_EQ(list[1].sampleCount, 300);  // still buffered in this object, counted all the same
    EXPECT_EQ(list[3].sampleCount, 0);
    EXPECT_EQ(list[2].resultCount, 2);
    EXPECT_EQ(list[2].azimuth_rad, 0.25);
    EXPECT_EQ(list[2].sigma_rad, 2e-5);
    EXPECT_TRUE(list[2].compensated);
    EXPECT_EQ(list[3].azimuth_rad, 2.5);
    EXPECT_FALSE(list[0].azimuth_rad.has_value());
    EXPECT_FALSE(list[0].sigma_rad.has_value());
    EXPECT_EQ(list[0].resultCount, 0);
    EXPECT_EQ(a.session(ids["B"])->failureReason, "why");
}

TEST_F(ArchiveTest, SamplesAreWrittenWithinTheFlushInterval) {
    Archive a;
    ASSERT_EQ(a.open(path_), "");
    a.setFlushInterval(200ms);
    const qint64 id = a.createSession(fullSession());
    const QString count = QStringLiteral("SELECT COALESCE(SUM(sample_count), 0) FROM chunks");
    ASSERT_EQ(a.appendSamples(id, randomSamples(10, 1)), "");
    EXPECT_EQ(rawCount(path_, count), 0);  // buffered, not yet a chunk
    ASSERT_EQ(a.appendSamples(id, randomSamples(4100, 2)), "");
    EXPECT_EQ(rawCount(path_, count), 4096);  // a whole chunk goes at once
    // With an event loop the timer writes the rest even when no more samples arrive.
    EXPECT_TRUE(nf::test::waitFor([&] { return rawCount(path_, count) == 4110; }, 3000));
    // Without one, the next append writes what has waited longer than the interval.
    ASSERT_EQ(a.appendSamples(id, randomSamples(5, 3)), "");
    EXPECT_EQ(rawCount(path_, count), 4110);
    std::this_thread::sleep_for(250ms);
    ASSERT_EQ(a.appendSamples(id, randomSamples(1, 4)), "");
    EXPECT_EQ(rawCount(path_, count), 4116);
    ASSERT_EQ(a.appendSamples(id, randomSamples(3, 5)), "");
    ASSERT_EQ(a.flush(), "");
    EXPECT_EQ(rawCount(path_, count), 4119);
    EXPECT_EQ(rawCount(path_, QStringLiteral("SELECT COUNT(*) FROM chunks")), 4);  // 4096, 14, 6, 3
}

TEST_F(ArchiveTest, FinishRulesAndAppendRules) {
    Archive a;
    ASSERT_EQ(a.open(path_), "");
    const qint64 id = a.createSession(fullSession());
    ASSERT_EQ(a.appendSamples(id, randomSamples(50, 1)), "");
    EXPECT_NE(a.finishSession(id, SessionState::Running), "");
    ASSERT_EQ(a.finishSession(id, SessionState::Failed, QStringLiteral("turntable: encoder fault")), "");
    EXPECT_EQ(a.session(id)->sampleCount, 50);  // buffered samples were written first
    EXPECT_EQ(a.session(id)->failureReason, "turntable: encoder fault");
    const QString again = a.finishSession(id, SessionState::Done);
    EXPECT_TRUE(again.contains(QStringLiteral("already Failed"))) << str(again);
    EXPECT_NE(a.appendSamples(id, randomSamples(5, 1)), "");
    EXPECT_EQ(a.session(id)->sampleCount, 50);
    EXPECT_TRUE(a.finishSession(9999, SessionState::Done).contains(QStringLiteral("no session 9999")));
    EXPECT_NE(a.appendSamples(9999, randomSamples(5, 1)), "");
    EXPECT_FALSE(a.session(9999).has_value());
    EXPECT_TRUE(a.lastError().contains(QStringLiteral("no session 9999")));
    std::vector<Sample> s;
    EXPECT_NE(a.readSamples(9999, s), "");

    // A session is appended to only by the object that created it.
    const qint64 running = a.createSession(fullSession());
    Archive b;
    ASSERT_EQ(b.open(path_), "");
    EXPECT_NE(b.appendSamples(running, randomSamples(5, 1)), "");
    ASSERT_EQ(a.appendSamples(running, randomSamples(5, 1)), "");
    EXPECT_EQ(b.listSessions().size(), 2);
}

TEST_F(ArchiveTest, InvalidSessionsAreRefused) {
    Archive a;
    ASSERT_EQ(a.open(path_), "");
    SessionRecord s = fullSession();
    s.latitude_rad = 95.0 * kPi / 180.0;
    EXPECT_EQ(a.createSession(s), -1);
    EXPECT_TRUE(a.lastError().contains(QStringLiteral("latitude"))) << str(a.lastError());
    s = fullSession();
    s.instrument.sample_rate_hz = 0;
    EXPECT_EQ(a.createSession(s), -1);
    EXPECT_TRUE(a.lastError().contains(QStringLiteral("instrument"))) << str(a.lastError());
    s = fullSession();
    s.plan.direction = 0;
    EXPECT_EQ(a.createSession(s), -1);
    s = fullSession();
    s.plan.duration_s = std::nan("");
    EXPECT_EQ(a.createSession(s), -1);
    s = fullSession();
    s.calibration.sha256 = QStringLiteral("abc");
    EXPECT_EQ(a.createSession(s), -1);
    s = fullSession();
    const qint64 first = a.createSession(s);
    ASSERT_GT(first, 0);
    s.uuid = a.session(first)->uuid;  // uuids are unique
    EXPECT_EQ(a.createSession(s), -1);
    EXPECT_EQ(a.listSessions().size(), 1);
}

TEST_F(ArchiveTest, NothingWorksBeforeOpen) {
    Archive a;
    EXPECT_EQ(a.createSession(fullSession()), -1);
    EXPECT_NE(a.appendSamples(1, randomSamples(1, 1)), "");
    EXPECT_NE(a.flush(), "");
    EXPECT_TRUE(a.listSessions().isEmpty());
    EXPECT_EQ(a.lastError(), "no archive is open");
    EXPECT_NE(a.deleteSession(1), "");
    EXPECT_TRUE(a.recoverInterrupted().isEmpty());
}

TEST_F(ArchiveTest, DeleteSessionRemovesItsResultsAndSamples) {
    Archive a;
    ASSERT_EQ(a.open(path_), "");
    const qint64 keep = a.createSession(fullSession(QStringLiteral("keep")));
    const qint64 drop = a.createSession(fullSession(QStringLiteral("drop")));
    ASSERT_EQ(a.appendSamples(keep, randomSamples(5000, 1)), "");
    ASSERT_EQ(a.appendSamples(drop, randomSamples(9000, 2)), "");
    EXPECT_TRUE(a.deleteSession(drop).contains(QStringLiteral("being recorded")));
    ASSERT_EQ(a.finishSession(drop, SessionState::Aborted, QStringLiteral("operator")), "");
    ASSERT_EQ(a.finishSession(keep, SessionState::Done), "");
    ResultRecord r;
    ASSERT_GT(a.addResult(drop, r), 0);
    ASSERT_GT(a.addResult(keep, r), 0);
    ASSERT_EQ(a.deleteSession(drop), "");
    EXPECT_TRUE(a.deleteSession(drop).contains(QStringLiteral("no session")));
    EXPECT_FALSE(a.session(drop).has_value());
    EXPECT_EQ(rawCount(path_, QStringLiteral("SELECT COUNT(*) FROM chunks WHERE session_id = %1").arg(drop)), 0);
    EXPECT_EQ(rawCount(path_, QStringLiteral("SELECT COUNT(*) FROM results WHERE session_id = %1").arg(drop)), 0);
    const QList<SessionSummary> list = a.listSessions();
    ASSERT_EQ(list.size(), 1);
    EXPECT_EQ(list[0].id, keep);
    std::vector<Sample> s;
    ASSERT_EQ(a.readSamples(keep, s), "");
    EXPECT_TRUE(sameSamples(s, randomSamples(5000, 1)));
    EXPECT_EQ(a.results(keep).size(), 1);
}

TEST_F(ArchiveTest, RecoveryLeavesLiveSessionsAloneAndMarksOrphans) {
    Archive writer;
    ASSERT_EQ(writer.open(path_), "");
    const qint64 live = writer.createSession(fullSession(QStringLiteral("live")));
    const qint64 orphan = writer.createSession(fullSession(QStringLiteral("orphan")));
    ASSERT_EQ(writer.appendSamples(live, randomSamples(100, 1)), "");
    ASSERT_EQ(writer.appendSamples(orphan, randomSamples(6000, 2)), "");
    ASSERT_EQ(writer.flush(), "");

    // Another object (as another process would) sees both Running sessions owned by a live
    // process: nothing to recover.
    Archive other;
    ASSERT_EQ(other.open(path_), "");
    EXPECT_TRUE(other.recoverInterrupted().isEmpty());
    EXPECT_EQ(other.lastError(), "");
    EXPECT_TRUE(other.deleteSession(live).contains(QStringLiteral("being recorded")));

    // Make `orphan` look as if its process had died (a pid that no process has now).
    withRawDb(path_, [&](QSqlDatabase& db) {
        ASSERT_TRUE(
            rawExec(db, QStringLiteral("UPDATE sessions SET owner_pid = 2147483000 WHERE id = %1").arg(orphan)));
    });
    EXPECT_EQ(other.recoverInterrupted(), QList<qint64>{orphan});
    EXPECT_TRUE(other.recoverInterrupted().isEmpty());  // once only
    const auto s = other.session(orphan);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->state, SessionState::Interrupted);
    EXPECT_TRUE(s->failureReason.startsWith(QStringLiteral("interrupted:"))) << str(s->failureReason);
    EXPECT_TRUE(s->failureReason.contains(QStringLiteral("6000 samples kept"))) << str(s->failureReason);
    EXPECT_FALSE(s->finishedUtc.isValid());
    std::vector<Sample> samples;
    ASSERT_EQ(other.readSamples(orphan, samples), "");
    EXPECT_TRUE(sameSamples(samples, randomSamples(6000, 2)));
    EXPECT_EQ(other.session(live)->state, SessionState::Running);

    // Closing the writer ends its remaining session as Interrupted: nobody could finish it.
    ASSERT_EQ(writer.appendSamples(live, randomSamples(7, 3)), "");
    writer.close();
    const auto l = other.session(live);
    EXPECT_EQ(l->state, SessionState::Interrupted);
    EXPECT_EQ(l->sampleCount, 107);
    EXPECT_TRUE(l->failureReason.contains(QStringLiteral("closed"))) << str(l->failureReason);
}

TEST_F(ArchiveTest, ABadChunkIsAnErrorNamingIt) {
    const std::vector<Sample> samples = randomSamples(3 * 4096, 11);
    qint64 id = 0;
    {
        Archive a;
        ASSERT_EQ(a.open(path_), "");
        id = a.createSession(fullSession());
        ASSERT_EQ(a.appendSamples(id, samples), "");
        ASSERT_EQ(a.finishSession(id, SessionState::Done), "");
    }
    ASSERT_FALSE(QFileInfo::exists(path_ + "-wal"));  // checkpointed into the main file on close
    // Flip one bit of a sample in chunk 1, in the file itself (bit rot under SQLite's nose:
    // its structure stays intact, so only the chunk CRC can notice).
    QFile f(path_);
    ASSERT_TRUE(f.open(QIODevice::ReadWrite));
    QByteArray bytes = f.readAll();
    qsizetype at = -1;
    for (std::size_t k = 4096 + 100; k < 4096 + 200 && at < 0; ++k)
        at = bytes.indexOf(QByteArray(reinterpret_cast<const char*>(&samples[k]), 32));
    ASSERT_GE(at, 0);
    bytes[at + 9] = static_cast<char>(bytes[at + 9] ^ 0x10);
    ASSERT_TRUE(f.seek(0));
    ASSERT_EQ(f.write(bytes), bytes.size());
    f.close();

    Archive b;
    ASSERT_EQ(b.open(path_), "");  // structurally sound
    std::vector<Sample> out;
    const QString e = b.readSamples(id, out);
    EXPECT_TRUE(e.contains(QStringLiteral("chunk 1 (samples 4096..8191)"))) << str(e);
    EXPECT_TRUE(e.contains(QStringLiteral("checksum mismatch"))) << str(e);
    EXPECT_TRUE(out.empty());
    const QString nfr = dir_.filePath(QStringLiteral("out.nfr"));
    EXPECT_TRUE(b.exportRecording(id, nfr).contains(QStringLiteral("chunk 1")));
    EXPECT_FALSE(QFileInfo::exists(nfr));
    EXPECT_FALSE(QFileInfo::exists(nfr + ".part"));
}

TEST_F(ArchiveTest, ExportWritesANfrRecordingFromTheStoredSession) {
    Archive a;
    ASSERT_EQ(a.open(path_), "");
    const SessionRecord in = fullSession();
    const qint64 id = a.createSession(in);
    const std::vector<Sample> samples = randomSamples(10'001, 5);
    ASSERT_EQ(a.appendSamples(id, samples), "");  // partly still buffered: export includes it
    const QString nfr = dir_.filePath(QStringLiteral("session.nfr"));
    ASSERT_EQ(a.exportRecording(id, nfr), "");

    RecordingHeader header;
    std::vector<Sample> back;
    bool truncated = true;
    ASSERT_EQ(readBinaryRecording(nfr.toStdString(), header, back, &truncated), "");
    EXPECT_FALSE(truncated);
    EXPECT_TRUE(sameSamples(back, samples));
    EXPECT_EQ(header.site.name, in.siteName.toStdString());
    EXPECT_EQ(header.site.latitude_rad, in.latitude_rad);
    EXPECT_EQ(header.instrument.tilt_rad, in.instrument.tilt_rad);
    EXPECT_EQ(header.instrument.scale_factor_rad, in.instrument.scale_factor_rad);
    EXPECT_EQ(header.instrument.counts_per_turn, in.instrument.counts_per_turn);
    EXPECT_EQ(header.instrument.arw_rad_sqrt_s, in.instrument.arw_rad_sqrt_s);
    EXPECT_EQ(header.source, "device");
    EXPECT_EQ(header.device_identity, "TT-7 fw 2.1 sn 77; NF-ACQ-2 sn 0042");
    EXPECT_NE(header.notes.find("station: BM-0042"), std::string::npos) << header.notes;
    EXPECT_NE(header.notes.find("operator: A. Surveyor"), std::string::npos) << header.notes;
    EXPECT_NE(header.notes.find(in.notes.toStdString()), std::string::npos) << header.notes;
    EXPECT_FALSE(header.truth.has_value());
    EXPECT_EQ(header.created_utc.size(), 20u) << header.created_utc;  // 2026-12-13T10:00:00Z
    EXPECT_FALSE(QFileInfo::exists(nfr + ".part"));
    EXPECT_NE(a.exportRecording(id + 1, dir_.filePath(QStringLiteral("none.nfr"))), "");
    EXPECT_NE(a.exportRecording(id, dir_.filePath(QStringLiteral("no/such/dir/x.nfr"))), "");
}

TEST_F(ArchiveTest, TwoObjectsOnOneFile) {
    Archive a, b;
    ASSERT_EQ(a.open(path_), "");
    ASSERT_EQ(b.open(path_), "");
    const qint64 ia = a.createSession(fullSession(QStringLiteral("a")));
    const qint64 ib = b.createSession(fullSession(QStringLiteral("b")));
    for (int k = 0; k < 5; ++k) {
        ASSERT_EQ(a.appendSamples(ia, randomSamples(3000, 100 + k, 3000u * static_cast<std::uint32_t>(k))), "");
        ASSERT_EQ(b.appendSamples(ib, randomSamples(2000, 200 + k)), "");
    }
    ASSERT_EQ(a.finishSession(ia, SessionState::Done), "");
    ASSERT_EQ(b.finishSession(ib, SessionState::Done), "");
    EXPECT_EQ(a.listSessions().size(), 2);
    EXPECT_EQ(b.session(ia)->sampleCount, 15000);
    EXPECT_EQ(a.session(ib)->sampleCount, 10000);
}

TEST_F(ArchiveTest, StateNames) {
    for (SessionState s : {SessionState::Running, SessionState::Done, SessionState::Failed, SessionState::Aborted,
                           SessionState::Interrupted})
        EXPECT_EQ(stateFromName(stateName(s)), s);
    EXPECT_EQ(stateName(SessionState::Interrupted), "Interrupted");
    EXPECT_FALSE(stateFromName(QStringLiteral("done")).has_value());
}

}  // namespace
}  // namespace nf::archive
