// Shared pieces of the archive tests: a fully populated session, reproducible samples with
// every bit pattern, byte-level snapshots of files, and raw SQL access behind the archive's back.
#pragma once

#include <gtest/gtest.h>

#include <QCryptographicHash>
#include <QFile>
#include <QFileInfo>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QString>
#include <QTemporaryDir>
#include <QVariant>

#include <atomic>
#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <numbers>
#include <vector>

#include "app/archive/archive.h"
#include "app/archive/records.h"
#include "core/random.h"
#include "core/sample.h"
#include "qt_wait.h"

namespace nf::archive::test {

inline constexpr double kPi = std::numbers::pi;

/// Every field set to something other than its default.
inline SessionRecord fullSession(const QString& site = QStringLiteral("Pillar 3 / 北京")) {
    SessionRecord s;
    s.siteName = site;
    s.latitude_rad = 39.9042 * kPi / 180.0;
    s.stationId = QStringLiteral("BM-0042");
    s.operatorName = QStringLiteral("A. Surveyor");
    s.notes = QStringLiteral("windy, \"quoted\", 'single', line\nbreak");
    s.plan.duration_s = 600.0;
    s.plan.sigmaTarget_rad = 10.0 / 3600.0 * kPi / 180.0;
    s.plan.tableRate_rad_s = 10.0 * kPi / 180.0;
    s.plan.direction = -1;
    s.plan.reversal = true;
    s.plan.wholeTurns = true;
    s.plan.compensation = true;
    s.instrument.tilt_rad = 0.1 + 30.0 * kPi / 180.0;
    s.instrument.scale_factor_rad = 0.466 * kPi / (180.0 * 3600.0) * (1.0 + 1e-7);
    s.instrument.sample_rate_hz = 1000.0;
    s.instrument.counts_per_turn = (std::int64_t{1} << 24) + 3;
    s.instrument.table_rate_rad_s = 10.0 * kPi / 180.0;
    s.instrument.arw_rad_sqrt_s = 0.003 * kPi / 180.0 / 60.0;
    s.calibration.name = QStringLiteral("turntable TT-7 2026-11-30");
    s.calibration.json = QStringLiteral(R"({"format": "northfinder-calibration", "version": 1})");
    s.calibration.sha256 = Archive::sha256Hex(s.calibration.json.toUtf8());
    s.turntableIdentity = QStringLiteral("TT-7 fw 2.1 sn 77");
    s.boardIdentity = QStringLiteral("NF-ACQ-2 sn 0042");
    s.source = QStringLiteral("device");
    return s;
}

/// Samples with random bits in every field, floats included (NaNs with payloads, negative
/// zeros, denormals): a round trip that changes any bit shows.
inline std::vector<Sample> randomSamples(std::size_t n, std::uint64_t seed, std::uint32_t firstSequence = 0) {
    Random rng(seed);
    std::vector<Sample> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        Sample& s = out[i];
        const std::uint64_t a = rng.next(), b = rng.next(), c = rng.next();
        s.sequence = firstSequence + static_cast<std::uint32_t>(i);
        s.time_us = static_cast<std::uint32_t>(a);
        s.gyro_count = static_cast<std::uint32_t>(a >> 32);
        s.encoder_count = static_cast<std::uint32_t>(b);
        s.flags = static_cast<std::uint16_t>(b >> 32);
        s.reserved = static_cast<std::uint16_t>(b >> 48);
        s.temperature_c = std::bit_cast<float>(static_cast<std::uint32_t>(c));
        s.tilt_x_rad = std::bit_cast<float>(static_cast<std::uint32_t>(c >> 32));
        s.tilt_y_rad = std::bit_cast<float>(static_cast<std::uint32_t>(rng.next()));
    }
    return out;
}

inline ::testing::AssertionResult sameSamples(const std::vector<Sample>& got, const std::vector<Sample>& want) {
    if (got.size() != want.size())
        return ::testing::AssertionFailure() << got.size() << " samples, expected " << want.size();
    for (std::size_t i = 0; i < got.size(); ++i)
        if (std::memcmp(&got[i], &want[i], sizeof(Sample)) != 0)
            return ::testing::AssertionFailure() << "sample " << i << " differs";
    return ::testing::AssertionSuccess();
}

/// Size, modification time and content hash of a file, and which SQLite side files exist.
struct FileSnapshot {
    bool exists = false;
    std::uintmax_t size = 0;
    std::filesystem::file_time_type mtime{};
    QByteArray sha256;
    bool wal = false, shm = false, journal = false;
    bool operator==(const FileSnapshot&) const = default;
};

inline FileSnapshot snapshot(const QString& path) {
    namespace fs = std::filesystem;
    FileSnapshot s;
    const fs::path p = path.toStdString();
    std::error_code ec;
    s.exists = fs::exists(p, ec);
    if (s.exists && fs::is_regular_file(p, ec)) {
        s.size = fs::file_size(p, ec);
        s.mtime = fs::last_write_time(p, ec);
        QFile f(path);
        if (f.open(QIODevice::ReadOnly)) s.sha256 = QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256);
    }
    s.wal = fs::exists(path.toStdString() + "-wal", ec);
    s.shm = fs::exists(path.toStdString() + "-shm", ec);
    s.journal = fs::exists(path.toStdString() + "-journal", ec);
    return s;
}

/// A QSqlDatabase connection of the test's own (behind the archive's back); removed again
/// when the callback returns.
inline void withRawDb(const QString& path, const std::function<void(QSqlDatabase&)>& body,
                      const QString& options = {}) {
    static std::atomic<int> counter{0};
    const QString name = QStringLiteral("raw-test-%1").arg(++counter);
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
        db.setDatabaseName(path);
        db.setConnectOptions(options);
        ASSERT_TRUE(db.open()) << db.lastError().text().toStdString();
        body(db);
        db.close();
    }
    QSqlDatabase::removeDatabase(name);
}

/// The first column of the first row (an invalid QVariant on an error).
inline QVariant rawScalar(QSqlDatabase& db, const QString& sql) {
    QSqlQuery q(db);
    if (!q.exec(sql) || !q.next()) return {};
    return q.value(0);
}

inline bool rawExec(QSqlDatabase& db, const QString& sql, QString* error = nullptr) {
    QSqlQuery q(db);
    const bool ok = q.exec(sql);
    if (!ok && error) *error = q.lastError().text();
    return ok;
}

inline std::string str(const QString& s) { return s.toStdString(); }

/// A version-1 archive made by hand with the version-1 statements, the way version 1 of the
/// program made it (the migration tests start from it).
inline void makeVersionOneArchive(const QString& path) {
    withRawDb(path, [](QSqlDatabase& db) {
        ASSERT_EQ(rawScalar(db, QStringLiteral("PRAGMA journal_mode = WAL")).toString(), "wal");
        ASSERT_TRUE(rawExec(db, QStringLiteral("PRAGMA application_id = %1").arg(Archive::kApplicationId)));
        ASSERT_TRUE(
            rawExec(db, QStringLiteral("CREATE TABLE nf_meta (key TEXT PRIMARY KEY NOT NULL, value TEXT NOT NULL)")));
        ASSERT_TRUE(rawExec(db, QStringLiteral("INSERT INTO nf_meta VALUES ('application', 'northfinder-archive')")));
        ASSERT_EQ(Archive::schemaMigrations()[0].version, 1);
        ASSERT_EQ(Archive::schemaMigrations()[0].apply(db), "");
        ASSERT_TRUE(rawExec(db, QStringLiteral("PRAGMA user_version = 1")));
    });
}

/// Session `id` of `a` is still fullSession()'s, with exactly `samples` (after a migration).
inline void expectFullSessionKept(Archive& a, qint64 id, const std::vector<Sample>& samples) {
    const auto s = a.session(id);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->notes, fullSession().notes);
    std::vector<Sample> back;
    ASSERT_EQ(a.readSamples(id, back), "");
    EXPECT_TRUE(sameSamples(back, samples));
}

/// A test with a QCoreApplication and a fresh directory holding `path_` (not created yet).
class TempArchiveTest : public ::testing::Test {
protected:
    void SetUp() override {
        nf::test::qtApp();
        ASSERT_TRUE(dir_.isValid());
        path_ = dir_.filePath(QStringLiteral("archive.sqlite"));
    }
    QTemporaryDir dir_;
    QString path_;
};

}  // namespace nf::archive::test

// Readable QStrings in gtest's failure messages (found by argument-dependent lookup).
QT_BEGIN_NAMESPACE
inline void PrintTo(const QString& s, std::ostream* os) { *os << '"' << s.toStdString() << '"'; }
QT_END_NAMESPACE
