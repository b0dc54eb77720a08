// The archive's sessions as a table for the archive browser: one row per session (newest
// first, as Archive::listSessions() gives them), its latest result in the operator's angle
// unit. SortRole gives numbers (times, angles in rad, ids), so that a sort proxy orders
// azimuths numerically and not as text; FilterRole (column 0) gives the text a filter
// searches: station, site, notes and state.
#pragma once

#include <QAbstractTableModel>
#include <QList>

#include "app/archive/archive.h"
#include "core/units.h"

namespace nf::op {

class SessionTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Date, Site, Azimuth, Sigma, Compensated, State, Id, ColumnCount };
    enum Role {
        SortRole = Qt::UserRole,  ///< a number (or lower-case text for the site)
        FilterRole,               ///< station, site, notes and state of the row, one text
        SessionIdRole,            ///< the session id, in every column
    };

    /// `archive` is not owned and may be null (an empty table).
    explicit SessionTableModel(archive::Archive* archive, QObject* parent = nullptr);

    /// Read the list again. "" or the archive's error (the table then keeps what it showed).
    [[nodiscard]] QString refresh();
    void setAngleUnit(units::AngleUnit unit);
    units::AngleUnit angleUnit() const { return unit_; }

    /// The session id of a row, or -1 outside the table.
    qint64 sessionId(int row) const;
    /// The row of a session, or -1.
    int rowOf(qint64 sessionId) const;
    /// The row's summary (row must be in range).
    const archive::SessionSummary& summary(int row) const { return rows_.at(row); }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    /// The translated name of a state ("Done", "Interrupted", ...).
    static QString stateText(archive::SessionState state);

private:
    QVariant display(const archive::SessionSummary& s, int column) const;
    QVariant sortValue(const archive::SessionSummary& s, int column) const;

    archive::Archive* archive_;
    QList<archive::SessionSummary> rows_;
    units::AngleUnit unit_ = units::AngleUnit::Degrees;
};

}  // namespace nf::op
