// The archive's schema and its history: what a new file is bootstrapped with, the migration
// steps, and how Archive runs them (one transaction per step, with the version bump).
#pragma once

#include <QString>
#include <QStringList>

#include <vector>

#include "app/archive/archive.h"
#include "app/archive/dialect.h"

namespace nf::archive {

/// The application named in every archive's nf_meta table.
inline const QString kArchiveApplicationName = QStringLiteral("northfinder-archive");

/// The statements that make an empty database an archive (SQLite's application id, the meta
/// table), run once before the first migration.
QStringList bootstrapStatements(Dialect d);
/// The nf_meta rows of a new archive (application, created_utc, created_by).
[[nodiscard]] QString writeMetaRows(QSqlDatabase& db);

/// The refusal of an archive written by a newer program (file or office archive).
QString newerSchemaMessage(const QString& where, int version, int known);

/// "" when the steps are numbered 1, 2, ... and each can run; otherwise an internal error.
[[nodiscard]] QString validateMigrations(const std::vector<Migration>& m);

}  // namespace nf::archive
