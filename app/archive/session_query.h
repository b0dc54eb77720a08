// The archive browser's questions to the database: which sessions match a filter, in which
// order, one page at a time, and how many there are. The database filters, sorts and pages,
// so a browser over 100 000 sessions reads only the rows it shows (docs/archive.md §6).
//
// Standard SQL only (LIMIT/OFFSET, bound parameters, lower() ... LIKE, ||, COALESCE, CASE), so
// that the same statements run on the SQLite archive and on the PostgreSQL office archive.
//
// Error convention, as Archive: "" on success, otherwise a sentence naming the problem (also the
// archive's lastError()); the outputs are then left as they were.
#pragma once

#include <QDateTime>
#include <QList>
#include <QString>

#include <optional>

#include "app/archive/archive.h"
#include "app/archive/records.h"

namespace nf::archive {

/// Which sessions. Every field that is set narrows the set; a default filter matches all.
struct SessionFilter {
    /// A substring, in any letter case, of the station, site, notes, state name or instrument
    /// (board and turntable identities). Blanks at either end are ignored.
    QString text;
    /// Sessions in these states match the text too (the caller's translated state names).
    QList<SessionState> textStates;
    QDateTime fromUtc;  ///< created at or after (invalid: no lower bound)
    QDateTime toUtc;    ///< created before (invalid: no upper bound)
    std::optional<SessionState> state;
    QString source;  ///< the session's kind: "device", "simulator", ... (empty: any)
};

/// The browser's columns a query can sort by.
enum class SessionSort { Date, Site, Azimuth, Sigma, Compensated, State, Id };

/// In which order. Ties are broken by the session id in the same direction, so that the order
/// (and so every page) is always the same for the same archive.
struct SessionOrder {
    SessionSort key = SessionSort::Date;
    bool descending = true;
    bool operator==(const SessionOrder&) const = default;
};

/// The session queries of one open Archive (it must outlive this object and stay on its thread).
class SessionQuery {
public:
    explicit SessionQuery(Archive& archive) : archive_(archive) {}

    /// How many sessions match.
    [[nodiscard]] QString count(const SessionFilter& filter, qint64& total);
    /// At most `limit` matching sessions from position `offset` of `order` (0: the first),
    /// each with its latest result.
    [[nodiscard]] QString page(const SessionFilter& filter, const SessionOrder& order, qint64 offset, int limit,
                               QList<SessionSummary>& out);
    /// The position of a session in `order` among the matching ones, or -1 when it does not
    /// match (or no longer exists).
    [[nodiscard]] QString position(const SessionFilter& filter, const SessionOrder& order, qint64 sessionId,
                                   qint64& pos);

private:
    Archive& archive_;
};

}  // namespace nf::archive
