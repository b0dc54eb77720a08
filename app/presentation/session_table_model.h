// The archive's sessions as a table for the archive browser: one row per session with its
// latest result in the operator's angle unit. The database filters and sorts
// (archive::SessionQuery); the model knows only how many rows match and holds a few pages of
// them, read when the view asks for their rows, so that 100 000 sessions cost what one screen
// of them costs. sort() and setFilter() ask the database again.
#pragma once

#include <QAbstractTableModel>
#include <QList>

#include <list>
#include <optional>
#include <utility>

#include "app/archive/archive.h"
#include "app/archive/session_query.h"
#include "core/units.h"

namespace nf::op {

class SessionTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Date, Site, Azimuth, Sigma, Compensated, State, Id, ColumnCount };
    enum Role {
        SessionIdRole = Qt::UserRole,  ///< the session id, in every column
    };
    /// Rows read from the database at once, and how many such pages are kept.
    static constexpr int kPageRows = 200;
    static constexpr int kCachedPages = 8;

    /// `archive` is not owned and may be null (an empty table).
    explicit SessionTableModel(archive::Archive* archive, QObject* parent = nullptr);

    /// Count the matching sessions again and forget the pages read. "" or the archive's error
    /// (the table then keeps what it showed).
    [[nodiscard]] QString refresh();
    /// Show only the sessions of `filter` (its textStates are set here: the states whose
    /// translated name contains the text). "" or the error (the table keeps its filter then).
    [[nodiscard]] QString setFilter(const archive::SessionFilter& filter);
    const archive::SessionFilter& filter() const { return filter_; }
    /// The column order of the database; an error keeps the previous order (lastError()).
    /// Before the first refresh() it only sets the order that refresh() reads in.
    void sort(int column, Qt::SortOrder order = Qt::AscendingOrder) override;
    const archive::SessionOrder& order() const { return order_; }
    /// The error of the last query ("" when it succeeded).
    const QString& lastError() const { return error_; }

    void setAngleUnit(units::AngleUnit unit);
    units::AngleUnit angleUnit() const { return unit_; }

    /// The session id of a row, or -1 outside the table.
    qint64 sessionId(int row) const;
    /// The row of a session in the current filter and order, or -1.
    int rowOf(qint64 sessionId) const;
    /// The row's summary (nullopt outside the table or when its page cannot be read).
    std::optional<archive::SessionSummary> summary(int row) const;
    /// How many session rows the model holds now (at most kPageRows * kCachedPages).
    qsizetype heldRows() const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    /// The translated name of a state ("Done", "Interrupted", ...).
    static QString stateText(archive::SessionState state);
    /// The database's sort key of a column.
    static archive::SessionSort sortKeyOf(int column);

signals:
    /// A query asked by the view (a sort, a page) failed; the table keeps what it had.
    void queryFailed(const QString& message);

private:
    QVariant display(const archive::SessionSummary& s, int column) const;
    const archive::SessionSummary* rowAt(int row) const;
    /// `recount`: the filter changed (a new order has as many rows).
    [[nodiscard]] QString requery(const archive::SessionFilter& filter, const archive::SessionOrder& order,
                                  bool recount = true);

    archive::Archive* archive_;
    archive::SessionFilter filter_;
    archive::SessionOrder order_;
    qint64 total_ = 0;
    bool loaded_ = false;  ///< a query has succeeded (sort() then asks the database)
    /// The pages read, most recently used first: (page number, its rows).
    mutable std::list<std::pair<qint64, QList<archive::SessionSummary>>> pages_;
    mutable QString error_;
    units::AngleUnit unit_ = units::AngleUnit::Degrees;
};

}  // namespace nf::op
