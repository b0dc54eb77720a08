#include "app/presentation/session_table_model.h"

#include "app/presentation/angle_text.h"

namespace nf::op {

using archive::SessionState;
using archive::SessionSummary;

SessionTableModel::SessionTableModel(archive::Archive* archive, QObject* parent)
    : QAbstractTableModel(parent), archive_(archive) {}

QString SessionTableModel::refresh() {
    if (!archive_ || !archive_->isOpen()) return tr("no archive is open");
    QList<SessionSummary> rows = archive_->listSessions();
    // An empty list is also what an error returns: lastError() tells them apart.
    if (!archive_->lastError().isEmpty()) return archive_->lastError();
    beginResetModel();
    rows_ = std::move(rows);
    endResetModel();
    return {};
}

void SessionTableModel::setAngleUnit(units::AngleUnit unit) {
    if (unit == unit_) return;
    unit_ = unit;
    if (!rows_.isEmpty())
        emit dataChanged(index(0, Azimuth), index(static_cast<int>(rows_.size()) - 1, Sigma),
                         {Qt::DisplayRole, Qt::ToolTipRole});
    emit headerDataChanged(Qt::Horizontal, Azimuth, Sigma);
}

qint64 SessionTableModel::sessionId(int row) const { return row >= 0 && row < rows_.size() ? rows_.at(row).id : -1; }

int SessionTableModel::rowOf(qint64 id) const {
    for (int i = 0; i < rows_.size(); ++i)
        if (rows_.at(i).id == id) return i;
    return -1;
}

int SessionTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int SessionTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QString SessionTableModel::stateText(SessionState state) {
    switch (state) {
    case SessionState::Running: return tr("Running");
    case SessionState::Done: return tr("Done");
    case SessionState::Failed: return tr("Failed");
    case SessionState::Aborted: return tr("Aborted");
    case SessionState::Interrupted: return tr("Interrupted");
    }
    return {};
}

QVariant SessionTableModel::display(const SessionSummary& s, int column) const {
    switch (column) {
    case Date: return s.createdUtc.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"));
    case Site:
        if (s.stationId.isEmpty()) return s.siteName;
        if (s.siteName.isEmpty()) return s.stationId;
        return tr("%1 / %2").arg(s.stationId, s.siteName);
    case Azimuth: return s.azimuth_rad ? azimuthText(*s.azimuth_rad, unit_) : QStringLiteral("—");
    case Sigma: return s.sigma_rad ? smallAngleText(*s.sigma_rad, unit_) : QStringLiteral("—");
    case Compensated:
        if (s.resultCount == 0) return QStringLiteral("—");
        return s.compensated ? tr("yes") : tr("no");
    case State: return stateText(s.state);
    case Id: return s.id;
    default: break;
    }
    return {};
}

// Sessions without a result sort before every azimuth and sigma (which are >= 0).
QVariant SessionTableModel::sortValue(const SessionSummary& s, int column) const {
    switch (column) {
    case Date: return s.createdUtc.toMSecsSinceEpoch();
    case Site: return display(s, Site).toString().toLower();
    case Azimuth: return s.azimuth_rad.value_or(-1.0);
    case Sigma: return s.sigma_rad.value_or(-1.0);
    case Compensated: return s.resultCount == 0 ? -1 : (s.compensated ? 1 : 0);
    case State: return static_cast<int>(s.state);
    case Id: return s.id;
    default: break;
    }
    return {};
}

QVariant SessionTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rows_.size() || index.column() >= ColumnCount) return {};
    const SessionSummary& s = rows_.at(index.row());
    switch (role) {
    case Qt::DisplayRole: return display(s, index.column());
    case SortRole: return sortValue(s, index.column());
    case SessionIdRole: return s.id;
    case FilterRole:
        // Both the translated and the stored state name, so "Done" finds done sessions in
        // any language.
        return QStringList{s.stationId, s.siteName, s.notes, stateText(s.state), archive::stateName(s.state)}.join(
            QLatin1Char('\n'));
    case Qt::TextAlignmentRole:
        if (index.column() == Azimuth || index.column() == Sigma || index.column() == Id)
            return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
        return {};
    case Qt::ToolTipRole:
        if (index.column() == Date) return s.createdUtc.toString(Qt::ISODateWithMs);
        if (!s.notes.isEmpty()) return s.notes;
        return {};
    default: break;
    }
    return {};
}

QVariant SessionTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
    case Date: return tr("Date / time");
    case Site: return tr("Station / site");
    case Azimuth: return tr("Azimuth");
    case Sigma: return tr("σ");
    case Compensated: return tr("Compensated");
    case State: return tr("State");
    case Id: return tr("Id");
    default: break;
    }
    return {};
}

}  // namespace nf::op
