#include "app/presentation/session_table_model.h"

#include <QMetaObject>

#include <algorithm>
#include <limits>

#include "app/presentation/angle_text.h"

namespace nf::op {

using archive::SessionState;
using archive::SessionSummary;

namespace {

constexpr SessionState kStates[] = {SessionState::Running, SessionState::Done, SessionState::Failed,
                                    SessionState::Aborted, SessionState::Interrupted};

}  // namespace

SessionTableModel::SessionTableModel(archive::Archive* archive, QObject* parent)
    : QAbstractTableModel(parent), archive_(archive) {}

QString SessionTableModel::requery(const archive::SessionFilter& filter, const archive::SessionOrder& order,
                                   bool recount) {
    if (!archive_ || !archive_->isOpen()) return error_ = tr("no archive is open");
    qint64 total = total_;
    archive::SessionQuery query(*archive_);
    if (recount)
        if (QString e = query.count(filter, total); !e.isEmpty()) return error_ = e;
    // The first page now: a failure shows here, not as an empty table.
    QList<SessionSummary> first;
    if (QString e = query.page(filter, order, 0, kPageRows, first); !e.isEmpty()) return error_ = e;
    beginResetModel();
    filter_ = filter;
    order_ = order;
    total_ = total;
    pages_.clear();
    pages_.emplace_front(0, std::move(first));
    endResetModel();
    loaded_ = true;
    error_.clear();
    return {};
}

QString SessionTableModel::refresh() { return requery(filter_, order_); }

QString SessionTableModel::setFilter(const archive::SessionFilter& filter) {
    archive::SessionFilter f = filter;
    f.textStates.clear();
    // The stored names are searched by the database; the translated ones are known only here.
    const QString text = f.text.trimmed();
    if (!text.isEmpty())
        for (SessionState s : kStates)
            if (stateText(s).contains(text, Qt::CaseInsensitive)) f.textStates << s;
    return requery(f, order_);
}

archive::SessionSort SessionTableModel::sortKeyOf(int column) {
    switch (column) {
    case Date: return archive::SessionSort::Date;
    case Site: return archive::SessionSort::Site;
    case Azimuth: return archive::SessionSort::Azimuth;
    case Sigma: return archive::SessionSort::Sigma;
    case Compensated: return archive::SessionSort::Compensated;
    case State: return archive::SessionSort::State;
    default: break;
    }
    return archive::SessionSort::Id;
}

void SessionTableModel::sort(int column, Qt::SortOrder order) {
    const archive::SessionOrder o{sortKeyOf(column), order == Qt::DescendingOrder};
    if (!loaded_) {
        order_ = o;  // what the first refresh() reads in
        return;
    }
    if (QString e = requery(filter_, o, false); !e.isEmpty()) emit queryFailed(e);
}

void SessionTableModel::setAngleUnit(units::AngleUnit unit) {
    if (unit == unit_) return;
    unit_ = unit;
    if (rowCount() > 0)
        emit dataChanged(index(0, Azimuth), index(rowCount() - 1, Sigma), {Qt::DisplayRole, Qt::ToolTipRole});
    emit headerDataChanged(Qt::Horizontal, Azimuth, Sigma);
}

const SessionSummary* SessionTableModel::rowAt(int row) const {
    if (row < 0 || row >= rowCount()) return nullptr;
    const qint64 page = row / kPageRows;
    const auto within = static_cast<qsizetype>(row % kPageRows);
    auto it = std::find_if(pages_.begin(), pages_.end(), [&](const auto& p) { return p.first == page; });
    if (it != pages_.end()) {
        pages_.splice(pages_.begin(), pages_, it);  // most recently used first
    } else {
        if (!archive_ || !archive_->isOpen()) return nullptr;
        QList<SessionSummary> rows;
        archive::SessionQuery query(*archive_);
        if (QString e = query.page(filter_, order_, page * kPageRows, kPageRows, rows); !e.isEmpty()) {
            // Said once, after the view's paint (a model may not emit from data()).
            if (e != error_) {
                auto* self = const_cast<SessionTableModel*>(this);
                QMetaObject::invokeMethod(
                    self, [self, e] { emit self->queryFailed(e); }, Qt::QueuedConnection);
            }
            error_ = e;
            return nullptr;
        }
        pages_.emplace_front(page, std::move(rows));
        while (pages_.size() > static_cast<std::size_t>(kCachedPages)) pages_.pop_back();
    }
    // The archive may have lost sessions since it was counted: such rows stay empty until a refresh.
    const QList<SessionSummary>& rows = pages_.front().second;
    return within < rows.size() ? &rows[within] : nullptr;
}

qint64 SessionTableModel::sessionId(int row) const {
    const SessionSummary* s = rowAt(row);
    return s ? s->id : -1;
}

int SessionTableModel::rowOf(qint64 id) const {
    // Rows already read first: no query for the rows on screen.
    for (const auto& [page, rows] : pages_)
        for (qsizetype i = 0; i < rows.size(); ++i)
            if (rows[i].id == id) return static_cast<int>(page * kPageRows + i);
    if (!archive_ || !archive_->isOpen()) return -1;
    qint64 pos = -1;
    if (QString e = archive::SessionQuery(*archive_).position(filter_, order_, id, pos); !e.isEmpty()) return -1;
    return pos >= 0 && pos < rowCount() ? static_cast<int>(pos) : -1;
}

std::optional<SessionSummary> SessionTableModel::summary(int row) const {
    const SessionSummary* s = rowAt(row);
    if (!s) return std::nullopt;
    return *s;
}

qsizetype SessionTableModel::heldRows() const {
    qsizetype n = 0;
    for (const auto& p : pages_) n += p.second.size();
    return n;
}

int SessionTableModel::rowCount(const QModelIndex& parent) const {
    if (parent.isValid()) return 0;
    return static_cast<int>(std::min<qint64>(total_, std::numeric_limits<int>::max()));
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

QVariant SessionTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.column() >= ColumnCount) return {};
    // Alignment needs no row: the header's size hint asks for it without reading a page.
    if (role == Qt::TextAlignmentRole) {
        if (index.column() == Azimuth || index.column() == Sigma || index.column() == Id)
            return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
        return {};
    }
    if (role != Qt::DisplayRole && role != SessionIdRole && role != Qt::ToolTipRole) return {};
    const SessionSummary* s = rowAt(index.row());
    if (!s) return {};
    switch (role) {
    case Qt::DisplayRole: return display(*s, index.column());
    case SessionIdRole: return s->id;
    case Qt::ToolTipRole:
        if (index.column() == Date) return s->createdUtc.toString(Qt::ISODateWithMs);
        if (!s->notes.isEmpty()) return s->notes;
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
