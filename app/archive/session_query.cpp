#include "app/archive/session_query.h"

#include <QSqlQuery>
#include <QVariant>
#include <QVariantList>

#include <algorithm>

#include "app/archive/column_values.h"
#include "app/archive/dialect.h"
#include "app/archive/sql_helpers.h"

namespace nf::archive {
namespace {

// A WHERE clause with its bound values, in order.
struct Where {
    QString sql;
    QVariantList values;
};

// The escape character of the LIKE patterns: '!' rather than a backslash, which PostgreSQL
// strings could otherwise treat specially.
constexpr QChar kEscape = u'!';

// The user's text as a LIKE pattern that matches it anywhere, its wildcards taken literally.
QString containsPattern(const QString& text) {
    QString p;
    p.reserve(text.size() + 2);
    p += u'%';
    for (QChar c : text) {
        if (c == u'%' || c == u'_' || c == kEscape) p += kEscape;
        p += c;
    }
    p += u'%';
    return p;
}

// Case-insensitive matching: the dialect says how (app/archive/dialect.h).
QString containsCondition(const QString& column, const QSqlDatabase& db) {
    return QStringLiteral("%1 %2 ? ESCAPE '%3'").arg(column, caseInsensitiveLike(dialectOf(db))).arg(kEscape);
}

// The columns the text filter searches: what the browser shows of a session, and the
// instrument it was measured with (the devices' identities).
const QStringList kTextColumns = {
    QStringLiteral("s.station_id"), QStringLiteral("s.site_name"),      QStringLiteral("s.notes"),
    QStringLiteral("s.state"),      QStringLiteral("s.board_identity"), QStringLiteral("s.turntable_identity"),
};

Where whereOf(const SessionFilter& f, const QSqlDatabase& db) {
    QStringList terms;
    Where w;
    const QString text = f.text.trimmed();
    if (!text.isEmpty()) {
        QStringList any;
        for (const QString& column : kTextColumns) {
            any << containsCondition(column, db);
            w.values << containsPattern(text);
        }
        for (SessionState state : f.textStates) {
            any << QStringLiteral("s.state = ?");
            w.values << stateName(state);
        }
        terms << QStringLiteral("(") + any.join(QStringLiteral(" OR ")) + QStringLiteral(")");
    }
    // Timestamps are stored as fixed-format UTC text (column_values.h): text order is time order.
    if (f.fromUtc.isValid()) {
        terms << QStringLiteral("s.created_utc >= ?");
        w.values << toDbTime(f.fromUtc);
    }
    if (f.toUtc.isValid()) {
        terms << QStringLiteral("s.created_utc < ?");
        w.values << toDbTime(f.toUtc);
    }
    if (f.state) {
        terms << QStringLiteral("s.state = ?");
        w.values << stateName(*f.state);
    }
    if (!f.source.isEmpty()) {
        terms << QStringLiteral("s.source = ?");
        w.values << f.source;
    }
    if (!terms.isEmpty()) w.sql = QStringLiteral(" WHERE ") + terms.join(QStringLiteral(" AND "));
    return w;
}

// Each session's latest result as `r`, for the rows of a page.
QString latestResultJoin(const QString& sessions) {
    return QStringLiteral(" LEFT JOIN results r ON r.id = (SELECT MAX(id) FROM results WHERE session_id = %1.id)")
        .arg(sessions);
}

// A figure of the session's latest result, read from the index results_latest alone (schema
// step 3): one lookup per session when a sort needs it for every matching session.
QString latestResultValue(const QString& column) {
    return QStringLiteral("(SELECT lr.%1 FROM results lr WHERE lr.session_id = s.id ORDER BY lr.id DESC LIMIT 1)")
        .arg(column);
}

// The value a column sorts by, never NULL (so that comparisons in position() hold): sessions
// without a result sort before every azimuth and sigma (which are >= 0); the site column as
// the browser shows it ("station / site"), in lower case; states in their enum order. The
// latest result's figures come from the session row's copy (schema step 5, read in index
// order) or, on an older archive read as it is, from one lookup per session.
QString keyExpression(SessionSort key, bool latestOnRow) {
    if (latestOnRow) {
        switch (key) {
        case SessionSort::Azimuth: return QStringLiteral("s.latest_azimuth_rad");
        case SessionSort::Sigma: return QStringLiteral("s.latest_sigma_rad");
        case SessionSort::Compensated: return QStringLiteral("s.latest_compensated");
        default: break;
        }
    }
    switch (key) {
    case SessionSort::Date: return QStringLiteral("s.created_utc");
    case SessionSort::Site:
        return QStringLiteral(
            "lower(CASE WHEN s.station_id = '' THEN s.site_name WHEN s.site_name = '' THEN s.station_id "
            "ELSE s.station_id || ' / ' || s.site_name END)");
    case SessionSort::Azimuth:
        return QStringLiteral("COALESCE(%1, -1.0)").arg(latestResultValue(QStringLiteral("azimuth_rad")));
    case SessionSort::Sigma:
        return QStringLiteral("COALESCE(%1, -1.0)").arg(latestResultValue(QStringLiteral("sigma_rad")));
    case SessionSort::Compensated:
        return QStringLiteral("COALESCE(%1, -1)").arg(latestResultValue(QStringLiteral("compensated")));
    case SessionSort::State: {
        QString e = QStringLiteral("CASE s.state");
        for (SessionState st : {SessionState::Running, SessionState::Done, SessionState::Failed, SessionState::Aborted,
                                SessionState::Interrupted})
            e += QStringLiteral(" WHEN '%1' THEN %2").arg(stateName(st)).arg(static_cast<int>(st));
        return e + QStringLiteral(" ELSE 99 END");
    }
    case SessionSort::Id: return QStringLiteral("s.id");
    }
    return QStringLiteral("s.id");
}

const QString kFrom = QStringLiteral(" FROM sessions s");

QString orderClause(const QString& key, const QString& id, bool descending) {
    const QString dir = descending ? QStringLiteral(" DESC") : QStringLiteral(" ASC");
    return QStringLiteral(" ORDER BY ") + key + dir + QStringLiteral(", ") + id + dir;
}

[[nodiscard]] bool run(QSqlQuery& q, const QString& sql, const QVariantList& values) {
    q.setForwardOnly(true);
    if (!q.prepare(sql)) return false;
    for (const QVariant& v : values) q.addBindValue(v);
    return q.exec();
}

}  // namespace

QString SessionQuery::count(const SessionFilter& filter, qint64& total) {
    if (!archive_.open_) return archive_.fail(QStringLiteral("no archive is open"));
    QSqlDatabase db = QSqlDatabase::database(archive_.connection_, false);
    const Where w = whereOf(filter, db);
    QSqlQuery q(db);
    if (!run(q, QStringLiteral("SELECT COUNT(*) FROM sessions s") + w.sql, w.values) || !q.next())
        return archive_.fail(QStringLiteral("cannot count the sessions: %1").arg(sqlMessage(q.lastError())));
    total = q.value(0).toLongLong();
    return archive_.succeed();
}

QString SessionQuery::page(const SessionFilter& filter, const SessionOrder& order, qint64 offset, int limit,
                           QList<SessionSummary>& out) {
    if (!archive_.open_) return archive_.fail(QStringLiteral("no archive is open"));
    if (offset < 0 || limit < 0)
        return archive_.fail(
            QStringLiteral("a page of sessions needs an offset and a size >= 0, not %1 and %2").arg(offset).arg(limit));
    QSqlDatabase db = QSqlDatabase::database(archive_.connection_, false);
    const Where w = whereOf(filter, db);
    const QString key = keyExpression(order.key, archive_.latestFigures_);
    // The inner query picks the page's ids in order (the only part that sees every matching
    // row, so it carries nothing else); the outer one adds what a row shows for those alone.
    const QString inner = QStringLiteral("SELECT s.id AS id, %1 AS sort_key").arg(key) + kFrom + w.sql +
                          orderClause(key, QStringLiteral("s.id"), order.descending) +
                          QStringLiteral(" LIMIT ? OFFSET ?");
    const QString sql = QStringLiteral(
                            "SELECT s.id, s.uuid, s.created_utc, s.site_name, s.station_id, s.state, "
                            "(SELECT COALESCE(SUM(sample_count), 0) FROM chunks WHERE session_id = s.id), "
                            "(SELECT COUNT(*) FROM results WHERE session_id = s.id), "
                            "r.azimuth_rad, r.sigma_rad, r.compensated, s.notes FROM (") +
                        inner + QStringLiteral(") p JOIN sessions s ON s.id = p.id") +
                        latestResultJoin(QStringLiteral("s")) +
                        orderClause(QStringLiteral("p.sort_key"), QStringLiteral("p.id"), order.descending);
    QVariantList values = w.values;
    values << limit << offset;
    QSqlQuery q(db);
    if (!run(q, sql, values))
        return archive_.fail(QStringLiteral("cannot list the sessions: %1").arg(sqlMessage(q.lastError())));
    QList<SessionSummary> rows;
    rows.reserve(std::min(limit, 1024));  // a page, or the whole list (listSessions())
    while (q.next()) {
        SessionSummary s;
        s.id = q.value(0).toLongLong();
        s.uuid = q.value(1).toString();
        s.createdUtc = fromDbTime(q.value(2));
        s.siteName = q.value(3).toString();
        s.stationId = q.value(4).toString();
        s.state = stateFromName(q.value(5).toString()).value_or(SessionState::Interrupted);
        s.sampleCount = q.value(6).toLongLong();
        s.resultCount = q.value(7).toLongLong();
        s.azimuth_rad = realOrNull(q.value(8));
        s.sigma_rad = realOrNull(q.value(9));
        s.compensated = q.value(10).toInt() != 0;
        s.notes = q.value(11).toString();
        // Samples this object still buffers belong to the recording too.
        if (auto it = archive_.recordings_.find(s.id); it != archive_.recordings_.end())
            s.sampleCount += static_cast<qint64>(it->second.pending.size());
        rows.push_back(s);
    }
    if (q.lastError().isValid())
        return archive_.fail(QStringLiteral("cannot list the sessions: %1").arg(sqlMessage(q.lastError())));
    out = std::move(rows);
    return archive_.succeed();
}

QString SessionQuery::position(const SessionFilter& filter, const SessionOrder& order, qint64 sessionId, qint64& pos) {
    if (!archive_.open_) return archive_.fail(QStringLiteral("no archive is open"));
    QSqlDatabase db = QSqlDatabase::database(archive_.connection_, false);
    const Where w = whereOf(filter, db);
    const QString key = keyExpression(order.key, archive_.latestFigures_);
    const QString& from = kFrom;
    QVariant sessionKey;
    {
        QSqlQuery q(db);
        QVariantList values = w.values;
        values << sessionId;
        const QString idTerm = w.sql.isEmpty() ? QStringLiteral(" WHERE s.id = ?") : QStringLiteral(" AND s.id = ?");
        if (!run(q, QStringLiteral("SELECT ") + key + from + w.sql + idTerm, values))
            return archive_.fail(
                QStringLiteral("cannot find session %1: %2").arg(sessionId).arg(sqlMessage(q.lastError())));
        if (!q.next()) {
            pos = -1;
            return archive_.succeed();
        }
        sessionKey = q.value(0);
    }
    // The rows before it: a key further in the order's direction, or the same key and an id so.
    const QString before = order.descending ? QStringLiteral(">") : QStringLiteral("<");
    const QString term = QStringLiteral("(%1 %2 ? OR (%1 = ? AND s.id %2 ?))").arg(key, before);
    QVariantList values = w.values;
    values << sessionKey << sessionKey << sessionId;
    QSqlQuery q(db);
    const QString sql = QStringLiteral("SELECT COUNT(*)") + from + w.sql +
                        (w.sql.isEmpty() ? QStringLiteral(" WHERE ") : QStringLiteral(" AND ")) + term;
    if (!run(q, sql, values) || !q.next())
        return archive_.fail(
            QStringLiteral("cannot find session %1: %2").arg(sessionId).arg(sqlMessage(q.lastError())));
    pos = q.value(0).toLongLong();
    return archive_.succeed();
}

}  // namespace nf::archive
