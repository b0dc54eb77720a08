// How the archive's values sit in its columns: timestamps as sortable text, the plan and the
// instrument as JSON objects, optional reals as NULL. Written by createSession()/addResult(),
// read by session()/results()/listSessions().
#pragma once

#include <QDateTime>
#include <QJsonObject>
#include <QString>
#include <QVariant>

#include <optional>

#include "app/archive/records.h"
#include "core/params.h"

namespace nf::archive {

/// One fixed format (ISO 8601, UTC, milliseconds), so that the text sorts in time order.
QString toDbTime(const QDateTime& t);
/// toDbTime() text back; invalid for NULL or unreadable text.
QDateTime fromDbTime(const QVariant& v);
QDateTime nowUtc();

/// Qt binds a null QString as SQL NULL, which the NOT NULL text columns refuse; a
/// default-constructed QString in a record means "empty".
QString text(const QString& s);

QString jsonText(const QJsonObject& o);
/// The JSON object in `text`, or an empty one.
QJsonObject parseObject(const QString& text);

QString planToJson(const AcquisitionPlan& p);
/// Missing keys take the default: a row written by an older program simply lacks them.
AcquisitionPlan planFromJson(const QString& text);
/// The instrument_json column (core's instrument JSON); a damaged column reads as the default.
Instrument instrumentFromColumn(const QString& text);
/// The instrument_json column: core's instrument JSON, with the board's frame profile as
/// "gyro_profile": {"name", "sha256"} and the turntable's as "turntable_profile" when there
/// is one (core ignores the keys).
QString instrumentColumn(const Instrument& instrument, const ProfileIdentity& gyroProfile,
                         const ProfileIdentity& turntableProfile = {});
/// The frame profile kept in an instrument_json column (empty when there is none).
ProfileIdentity gyroProfileFromColumn(const QString& text);
/// The turntable profile kept in an instrument_json column (empty when there is none).
ProfileIdentity turntableProfileFromColumn(const QString& text);

/// A real or SQL NULL.
QVariant optionalReal(const std::optional<double>& v);
std::optional<double> realOrNull(const QVariant& v);

}  // namespace nf::archive
