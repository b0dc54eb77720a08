// Test helper: many sessions written straight into an archive file in one transaction (a few
// seconds for 100 000), each with a known site, station, instrument, state, kind, time and
// latest result, so that the browser's queries can be timed and checked against the list kept
// here. No raw samples: the browser's list never reads them.
#pragma once

#include <QDateTime>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QString>

#include <optional>
#include <random>
#include <vector>

#include "app/archive/column_values.h"
#include "app/archive/dialect.h"
#include "app/archive/records.h"

namespace nf::test {

struct BulkSession {
    qint64 id = 0;
    QString siteName, stationId, notes, boardIdentity, source;
    archive::SessionState state = archive::SessionState::Done;
    QDateTime createdUtc;
    std::optional<double> azimuth_rad, sigma_rad;  ///< of the latest result
    bool compensated = false;
    int results = 0;
};

/// The sessions a seed makes: sites from a list of 40, 12 instruments, times spread over two
/// years, most Done with one or two results (the second is the latest).
inline std::vector<BulkSession> makeBulkSessions(int n, unsigned seed = 17) {
    static const char* const kSites[] = {"Hill", "Quarry", "Roof",  "Tunnel", "Pillar", "Bridge", "Dam",
                                         "Mine", "Portal", "Shaft", "Harbor", "Tower",  "Ridge",  "Valley",
                                         "Pier", "Depot",  "Mast",  "Crane",  "Gate",   "Field"};
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const QDateTime start(QDate(2025, 1, 1), QTime(0, 0), Qt::UTC);
    std::vector<BulkSession> out;
    out.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        BulkSession s;
        s.id = i + 1;
        s.siteName = QStringLiteral("%1 %2").arg(QLatin1String(kSites[rng() % 20])).arg(rng() % 2 + 1);
        s.stationId = rng() % 3 == 0 ? QString() : QStringLiteral("BM-%1").arg(rng() % 500);
        s.notes = rng() % 10 == 0 ? QStringLiteral("reference pillar") : QString();
        s.boardIdentity = QStringLiteral("NF-GYRO-%1").arg(rng() % 12 + 1, 4, 10, QLatin1Char('0'));
        s.source = rng() % 5 == 0 ? QStringLiteral("simulator") : QStringLiteral("device");
        const unsigned st = rng() % 20;
        s.state = st < 16   ? archive::SessionState::Done
                  : st < 18 ? archive::SessionState::Failed
                  : st < 19 ? archive::SessionState::Aborted
                            : archive::SessionState::Interrupted;
        // Distinct times (whole seconds apart), in random order of id.
        s.createdUtc = start.addSecs(static_cast<qint64>(unit(rng) * 63'000'000.0)).addMSecs(i % 1000);
        if (s.state == archive::SessionState::Done) {
            s.results = 1 + static_cast<int>(rng() % 2);
            s.azimuth_rad = unit(rng) * 6.283185307179586;
            s.sigma_rad = unit(rng) * 1e-4;
            s.compensated = rng() % 2 == 0;
        }
        out.push_back(s);
    }
    return out;
}

/// Writes `sessions` (their ids must be new to the archive) through `db`, an open connection to
/// an archive at this program's schema (a file, or an office archive's server), in one
/// transaction. "" or the error.
inline QString insertBulkSessions(QSqlDatabase& db, const std::vector<BulkSession>& sessions) {
    QString error;
    {
        const QString plan = archive::planToJson(AcquisitionPlan{});
        const QString instrument = archive::instrumentColumn(Instrument{}, {});
        // An archive from before schema step 4 (the step-3 test's) has no result uuids.
        bool uuids = false;
        if (QString e = archive::columnExists(db, QStringLiteral("results"), QStringLiteral("uuid"), uuids);
            !e.isEmpty())
            return e;
        db.transaction();
        QSqlQuery s(db), r(db);
        s.prepare(QStringLiteral(
            "INSERT INTO sessions (id, uuid, created_utc, finished_utc, state, source, site_name, latitude_rad, "
            "station_id, notes, plan_json, instrument_json, board_identity) "
            "VALUES (?, ?, ?, ?, ?, ?, ?, 0.8, ?, ?, ?, ?, ?)"));
        r.prepare(QStringLiteral(
                      "INSERT INTO results (session_id, created_utc, label, options_json, compensated, azimuth_rad, "
                      "sigma_rad, earth_rate_ratio, residual_rms_rad, samples, turns, dropped_samples, rate_stability, "
                      "tilt_rad%1) VALUES (?, ?, 'live', '{}', ?, ?, ?, 1.0, 0.0, 1000, 1.0, 0, 0.0, 0.0%2)")
                      .arg(uuids ? QStringLiteral(", uuid") : QString(), uuids ? QStringLiteral(", ?") : QString()));
        for (const BulkSession& b : sessions) {
            s.addBindValue(b.id);
            s.addBindValue(QStringLiteral("00000000-0000-4000-8000-%1").arg(b.id, 12, 10, QLatin1Char('0')));
            s.addBindValue(archive::toDbTime(b.createdUtc));
            s.addBindValue(archive::toDbTime(b.createdUtc.addSecs(600)));
            s.addBindValue(archive::stateName(b.state));
            s.addBindValue(b.source);
            s.addBindValue(archive::text(b.siteName));
            s.addBindValue(archive::text(b.stationId));
            s.addBindValue(archive::text(b.notes));
            s.addBindValue(plan);
            s.addBindValue(instrument);
            s.addBindValue(archive::text(b.boardIdentity));
            if (!s.exec()) {
                error = s.lastError().text();
                break;
            }
            // An earlier result with other figures: the browser must show the latest.
            for (int k = b.results; k >= 1; --k) {
                r.addBindValue(b.id);
                r.addBindValue(archive::toDbTime(b.createdUtc.addSecs(600 + k)));
                r.addBindValue(k == 1 ? (b.compensated ? 1 : 0) : 0);
                r.addBindValue(k == 1 ? *b.azimuth_rad : 0.5);
                r.addBindValue(k == 1 ? *b.sigma_rad : 1.0);
                if (uuids)
                    r.addBindValue(QStringLiteral("00000000-0000-4000-9%1-%2")
                                       .arg(k, 3, 10, QLatin1Char('0'))
                                       .arg(b.id, 12, 10, QLatin1Char('0')));
                if (!r.exec()) {
                    error = r.lastError().text();
                    break;
                }
            }
            if (!error.isEmpty()) break;
        }
        s.finish();
        r.finish();
        if (error.isEmpty() && !db.commit()) error = db.lastError().text();
        if (!error.isEmpty()) db.rollback();
    }
    return error;
}

/// The same into the archive file at `path`.
inline QString insertBulkSessions(const QString& path, const std::vector<BulkSession>& sessions) {
    const QString name = QStringLiteral("bulk-sessions");
    QString error;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
        db.setDatabaseName(path);
        if (!db.open()) return db.lastError().text();
        // A cache that holds the whole transaction: spilling it would cost most of the time.
        QSqlQuery(db).exec(QStringLiteral("PRAGMA cache_size = -262144"));
        error = insertBulkSessions(db, sessions);
        db.close();
    }
    QSqlDatabase::removeDatabase(name);
    return error;
}

}  // namespace nf::test
