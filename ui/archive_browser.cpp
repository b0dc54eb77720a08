#include "ui/archive_browser.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QEvent>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMenu>
#include <QMessageBox>
#include <QSplitter>
#include <QTableView>
#include <QTextBrowser>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <utility>
#include <cmath>

#include "app/presentation/angle_text.h"
#include "app/presentation/date_range.h"
#include "app/station/session_detail_loader.h"
#include "app/presentation/session_table_model.h"
#include "ui/plot/time_plot.h"
#include "ui/reprocess_dialog.h"

namespace nf::ui {

using op::SessionTableModel;

namespace {

QString row(const QString& label, const QString& value) {
    return QStringLiteral("<tr><td><b>%1</b></td><td>%2</td></tr>").arg(label.toHtmlEscaped(), value.toHtmlEscaped());
}

QString localTime(const QDateTime& t) {
    return t.isValid() ? t.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss")) : QStringLiteral("—");
}

}  // namespace

ArchiveBrowser::ArchiveBrowser(archive::Archive* archive, QWidget* parent)
    : QWidget(parent),
      archive_(archive),
      model_(new SessionTableModel(archive, this)),
      filterTimer_(new QTimer(this)),
      detailTimer_(new QTimer(this)),
      loader_(new op::SessionDetailLoader(this)) {
    // Each query reads the database: typing asks once the keys pause.
    filterTimer_->setSingleShot(true);
    filterTimer_->setInterval(kFilterDelayMs);
    connect(filterTimer_, &QTimer::timeout, this, &ArchiveBrowser::applyFilter);
    connect(model_, &SessionTableModel::queryFailed, this,
            [this](const QString& e) { countLabel_->setText(tr("The session list cannot be read: %1").arg(e)); });
    confirm_ = [this](const QString& title, const QString& text) {
        return QMessageBox::question(this, title, text, QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Cancel) ==
               QMessageBox::Yes;
    };
    // Loading a session reads all its samples and runs the estimator for the plots: wait
    // until the selection settles (keyboard scrolling passes many rows).
    detailTimer_->setSingleShot(true);
    detailTimer_->setInterval(120);
    connect(detailTimer_, &QTimer::timeout, this, &ArchiveBrowser::showDetails);
    connect(loader_, &op::SessionDetailLoader::loaded, this, &ArchiveBrowser::detailsLoaded);
    buildActions();
    buildLayout();
    retranslate();
    refresh();
}

ArchiveBrowser::~ArchiveBrowser() = default;

void ArchiveBrowser::buildActions() {
    auto add = [this](auto slot) {
        auto* a = new QAction(this);
        connect(a, &QAction::triggered, this, slot);
        actions_ << a;
    };
    // In the order of enum Action; the texts are set in retranslate().
    add([this] { refresh(); });
    add([this] { askReprocess(); });
    add([this] { deleteSelected(); });
    add([this] { exportSelected(ExportKind::Pdf); });
    add([this] { exportSelected(ExportKind::SessionsCsv); });
    add([this] { exportSelected(ExportKind::Json); });
    add([this] { exportSelected(ExportKind::SamplesCsv); });
    add([this] { exportSelected(ExportKind::Recording); });
    add([this] { showRepeatability(); });
    action(Action::Delete)->setShortcut(QKeySequence::Delete);
    action(Action::Delete)->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    // Not QKeySequence::Refresh: that is F5, the main window's Find North.
    action(Action::Refresh)->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    action(Action::Refresh)->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    addActions(actions_);
}

QAction* ArchiveBrowser::action(Action which) const { return actions_.at(static_cast<int>(which)); }

// The texts of the actions and of the filter row, again on a language change (live switching).
void ArchiveBrowser::retranslate() {
    const std::pair<QString, QString> texts[] = {
        {tr("Refresh"), tr("Read the session list from the archive again")},
        {tr("Reprocess…"), tr("Run the estimator again over the selected session's raw samples with other options")},
        {tr("Delete…"), tr("Delete the selected sessions with their results and raw samples")},
        {tr("PDF report…"), tr("A PDF report of the selected sessions (several: with a repeatability table)")},
        {tr("Sessions CSV…"), tr("One CSV row per selected session with its latest result")},
        {tr("Session JSON…"), tr("The selected session with all its results as JSON")},
        {tr("Raw samples CSV…"), tr("The raw samples of the selected session as CSV")},
        {tr("Raw recording (.nfr)…"), tr("The raw recording of the selected session as a .nfr file")},
        {tr("Repeatability"), tr("Mean, standard deviation and spread of the selected sessions' azimuths")},
    };
    for (int i = 0; i < actions_.size(); ++i) {
        actions_[i]->setText(texts[i].first);
        actions_[i]->setToolTip(texts[i].second);
        actions_[i]->setStatusTip(texts[i].second);
    }
    filter_->setPlaceholderText(tr("Filter: station, site, notes, state, instrument"));
    filter_->setToolTip(tr("Show only the sessions whose station, site, notes, state or instrument contain this text"));
    fillFilterChoices();
    fromCheck_->setText(tr("From"));
    fromCheck_->setToolTip(tr("Show only the sessions started on this day or later (local time)"));
    toCheck_->setText(tr("to"));
    toCheck_->setToolTip(tr("Show only the sessions started on this day or earlier (local time)"));
    for (QDateEdit* edit : {fromDay_, toDay_}) edit->setDisplayFormat(QLocale().dateFormat(QLocale::ShortFormat));
    readOnlyLabel_->setText(tr("Read only: sessions cannot be reprocessed or deleted here"));
    readOnlyLabel_->setToolTip(
        tr("This archive is opened read-only (an office archive, or a file you may not "
           "write): browse, show and export only"));
    updateCount();
    exportButton_->setText(tr("Export"));
    exportButton_->setToolTip(tr("Export the selected sessions: PDF report, CSV, JSON or raw data"));
    if (!convergencePlot_) return;  // not built yet
    convergencePlot_->setTitle(tr("Azimuth convergence (minus the final value, ±1σ)"));
    convergencePlot_->setBandName(convergenceBand_, tr("±1σ"));
    convergencePlot_->setSeriesName(convergenceSeries_, tr("azimuth"));
    residualPlot_->setTitle(tr("Residual rate (1 s means)"));
    residualPlot_->setAxisTitles(tr("time (s)"), tr("residual (°/h)"));
    residualPlot_->setSeriesName(residualSeries_, tr("residual"));
    // The details and the axis titles are texts built from the session: build them again.
    setAngleUnit(unit_);
    if (loadingId_ > 0) showLoading();
    else if (shownId_ <= 0) details_->setHtml(tr("<p>Select a session to see its details.</p>"));
}

void ArchiveBrowser::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(event);
}

void ArchiveBrowser::buildLayout() {
    auto* top = new QHBoxLayout;
    filter_ = new QLineEdit(this);
    filter_->setObjectName(QStringLiteral("archiveFilter"));
    filter_->setClearButtonEnabled(true);
    // A key typed waits for the next (textEdited comes before textChanged); a text set by the
    // program, or Return, asks at once.
    connect(filter_, &QLineEdit::textEdited, this, [this] {
        typed_ = true;
        filterTimer_->start();
    });
    connect(filter_, &QLineEdit::textChanged, this, [this] {
        if (std::exchange(typed_, false)) return;
        applyFilter();
    });
    connect(filter_, &QLineEdit::returnPressed, this, &ArchiveBrowser::applyFilter);
    top->addWidget(filter_, 1);
    stateFilter_ = new QComboBox(this);
    stateFilter_->setObjectName(QStringLiteral("archiveStateFilter"));
    kindFilter_ = new QComboBox(this);
    kindFilter_->setObjectName(QStringLiteral("archiveKindFilter"));
    fillFilterChoices();
    for (QComboBox* box : {stateFilter_, kindFilter_}) {
        connect(box, &QComboBox::currentIndexChanged, this, &ArchiveBrowser::applyFilter);
        top->addWidget(box);
    }
    buildDayRange(top);
    auto button = [this, top](Action a) {
        auto* b = new QToolButton(this);
        b->setDefaultAction(action(a));
        b->setToolButtonStyle(Qt::ToolButtonTextOnly);
        top->addWidget(b);
        return b;
    };
    button(Action::Refresh);
    button(Action::Reprocess);
    button(Action::Delete);
    auto* exportButton = new QToolButton(this);
    exportButton_ = exportButton;
    exportButton->setObjectName(QStringLiteral("archiveExport"));
    exportButton->setPopupMode(QToolButton::InstantPopup);
    auto* menu = new QMenu(exportButton);
    for (Action a :
         {Action::ExportPdf, Action::ExportCsv, Action::ExportJson, Action::ExportSamples, Action::ExportRecording})
        menu->addAction(action(a));
    menu->setToolTipsVisible(true);
    exportButton->setMenu(menu);
    top->addWidget(exportButton);
    button(Action::Repeatability);

    table_ = new QTableView(this);
    table_->setObjectName(QStringLiteral("archiveTable"));
    table_->setModel(model_);
    // A new filter, order or refresh resets the model, which drops the selection without a
    // selectionChanged signal: the sessions still shown stay selected. Connected after
    // setModel(), so that this runs after the view and its selection model have reset.
    connect(model_, &QAbstractItemModel::modelAboutToBeReset, this, [this] { keptSelection_ = selectedSessionIds(); });
    connect(model_, &QAbstractItemModel::modelReset, this, [this] {
        if (!convergencePlot_) return;  // still being built
        selectSessions(keptSelection_);
        selectionChanged();
        updateCount();
    });
    // Before the first refresh this only sets the order the model reads in.
    table_->setSortingEnabled(true);
    table_->sortByColumn(SessionTableModel::Date, Qt::DescendingOrder);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setAlternatingRowColors(true);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setStretchLastSection(false);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(SessionTableModel::Site, QHeaderView::Stretch);
    // Sizing the columns to their contents reads the rows it measures: a page, not 1000 rows.
    table_->horizontalHeader()->setResizeContentsPrecision(SessionTableModel::kPageRows);
    connect(table_->selectionModel(), &QItemSelectionModel::selectionChanged, this, &ArchiveBrowser::selectionChanged);

    details_ = new QTextBrowser(this);
    details_->setObjectName(QStringLiteral("archiveDetails"));
    details_->setOpenLinks(false);
    summary_ = new QLabel(this);
    summary_->setObjectName(QStringLiteral("repeatabilitySummary"));
    summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    summary_->setWordWrap(true);
    summary_->hide();

    convergencePlot_ = createTimePlot(this);
    convergencePlot_->setObjectName(QStringLiteral("archiveConvergencePlot"));
    convergencePlot_->setTitle(tr("Azimuth convergence (minus the final value, ±1σ)"));
    convergenceBand_ = convergencePlot_->addBand(tr("±1σ"), QColor(70, 130, 180, 70));
    convergenceSeries_ = convergencePlot_->addSeries(tr("azimuth"), QColor(20, 60, 140));
    residualPlot_ = createTimePlot(this);
    residualPlot_->setObjectName(QStringLiteral("archiveResidualPlot"));
    residualPlot_->setTitle(tr("Residual rate (1 s means)"));
    residualPlot_->setAxisTitles(tr("time (s)"), tr("residual (°/h)"));
    residualSeries_ = residualPlot_->addSeries(tr("residual"), QColor(160, 40, 40));
    // Below about 200 px Qt Charts elides the axis labels of a plot with a legend.
    convergencePlot_->setMinimumHeight(200);
    residualPlot_->setMinimumHeight(200);

    // The two plots side by side under the details: stacked, their minimum heights made the
    // docked archive ask for 904 px of window, more than a 1280x720 screen has.
    auto* plotsRow = new QSplitter(Qt::Horizontal, this);
    plotsRow->addWidget(convergencePlot_);
    plotsRow->addWidget(residualPlot_);
    auto* right = new QSplitter(Qt::Vertical, this);
    right->addWidget(details_);
    right->addWidget(plotsRow);
    auto* rightBox = new QWidget(this);
    auto* rightLayout = new QVBoxLayout(rightBox);
    rightLayout->setContentsMargins(0, 0, 0, 0);
    rightLayout->addWidget(summary_);
    rightLayout->addWidget(right, 1);

    countLabel_ = new QLabel(this);
    countLabel_->setObjectName(QStringLiteral("archiveCount"));
    countLabel_->setWordWrap(true);
    readOnlyLabel_ = new QLabel(this);
    readOnlyLabel_->setObjectName(QStringLiteral("archiveReadOnly"));
    readOnlyLabel_->hide();
    auto* leftBox = new QWidget(this);
    auto* leftLayout = new QVBoxLayout(leftBox);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    leftLayout->addWidget(table_, 1);
    auto* status = new QHBoxLayout;
    status->addWidget(countLabel_, 1);
    status->addWidget(readOnlyLabel_);
    leftLayout->addLayout(status);

    auto* split = new QSplitter(Qt::Horizontal, this);
    split->addWidget(leftBox);
    split->addWidget(rightBox);
    split->setStretchFactor(0, 1);
    split->setStretchFactor(1, 1);
    right->setStretchFactor(0, 2);
    right->setStretchFactor(1, 3);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addWidget(split, 1);
    setAngleUnit(unit_);
    clearPlots();
    details_->setHtml(tr("<p>Select a session to see its details.</p>"));
}

void ArchiveBrowser::setAngleUnit(units::AngleUnit unit) {
    unit_ = unit;
    model_->setAngleUnit(unit);
    convergencePlot_->setAxisTitles(tr("time (s)"), tr("Δ azimuth (%1)").arg(op::unitSymbol(op::smallAngleUnit(unit))));
    if (shownId_ > 0) {
        showSessionText(shown_, shownPlotProblem_);
        showPlots(shown_);
    }
    if (summary_->isVisible()) showRepeatability();
}

void ArchiveBrowser::setCalibration(const HarmonicSeries& series, const QString& name) {
    calibration_ = series;
    calibrationName_ = series.empty() ? QString() : (name.isEmpty() ? tr("unnamed") : name);
}

void ArchiveBrowser::setConfirmation(Confirmation confirm) { confirm_ = std::move(confirm); }

void ArchiveBrowser::setReadOnly(bool readOnly) {
    readOnly_ = readOnly;
    readOnlyLabel_->setVisible(readOnly);
    updateActions();
}

void ArchiveBrowser::refresh() {
    if (!archive_ || !archive_->isOpen()) {
        // Not an error to shout about: the station may open the archive later.
        details_->setHtml(tr("<p>No archive is open.</p>"));
        updateActions();
        updateCount();
        return;
    }
    // The model's reset keeps the selection and updates the count (see the constructor).
    if (QString e = model_->refresh(); !e.isEmpty())
        showError(tr("Archive"), tr("The session list cannot be read: %1").arg(e));
}

// Two days, each end on only while ticked: a session list over years is narrowed to a month
// without typing. The dates start at the last 30 days, the most asked-for range.
void ArchiveBrowser::buildDayRange(QHBoxLayout* row) {
    const QDate today = QDate::currentDate();
    const auto day = [this, row](QCheckBox*& check, QDateEdit*& edit, const char* name, QDate initial) {
        check = new QCheckBox(this);
        check->setObjectName(QStringLiteral("archive%1DayCheck").arg(QLatin1String(name)));
        edit = new QDateEdit(initial, this);
        edit->setObjectName(QStringLiteral("archive%1Day").arg(QLatin1String(name)));
        edit->setCalendarPopup(true);
        // No taller than the choices beside it: the row's height is the docked archive's
        // minimum, which must still fit a 1280x720 screen.
        edit->setMaximumHeight(stateFilter_->sizeHint().height());
        edit->setEnabled(false);
        connect(check, &QCheckBox::toggled, edit, &QWidget::setEnabled);
        connect(check, &QCheckBox::toggled, this, &ArchiveBrowser::applyFilter);
        connect(edit, &QDateEdit::dateChanged, this, [this, check] {
            if (check->isChecked()) applyFilter();
        });
        row->addWidget(check);
        row->addWidget(edit);
    };
    day(fromCheck_, fromDay_, "From", today.addDays(-30));
    day(toCheck_, toDay_, "To", today);
}

void ArchiveBrowser::fillFilterChoices() {
    // Texts only, again on a language change: the choice the user made stays.
    const auto fill = [](QComboBox* box, const QList<std::pair<QString, QVariant>>& items) {
        const QSignalBlocker block(box);
        const int current = std::max(0, box->currentIndex());
        box->clear();
        for (const auto& [text, value] : items) box->addItem(text, value);
        box->setCurrentIndex(current);
    };
    QList<std::pair<QString, QVariant>> states{{tr("All states"), QVariant()}};
    for (archive::SessionState s :
         {archive::SessionState::Done, archive::SessionState::Failed, archive::SessionState::Aborted,
          archive::SessionState::Interrupted, archive::SessionState::Running})
        states.push_back({SessionTableModel::stateText(s), static_cast<int>(s)});
    fill(stateFilter_, states);
    // The session's source column: what it was measured with.
    fill(kindFilter_, {{tr("All kinds"), QString()},
                       {tr("Instrument"), QStringLiteral("device")},
                       {tr("Simulator"), QStringLiteral("simulator")}});
    stateFilter_->setToolTip(tr("Show only the sessions in this state"));
    kindFilter_->setToolTip(tr("Show only the sessions measured on an instrument, or only the simulated ones"));
}

void ArchiveBrowser::applyFilter() {
    filterTimer_->stop();
    typed_ = false;
    if (!archive_ || !archive_->isOpen()) return;
    archive::SessionFilter f;
    f.text = filter_->text();
    if (const QVariant state = stateFilter_->currentData(); state.isValid())
        f.state = static_cast<archive::SessionState>(state.toInt());
    f.source = kindFilter_->currentData().toString();
    const op::DayRange days{fromCheck_->isChecked() ? fromDay_->date() : QDate(),
                            toCheck_->isChecked() ? toDay_->date() : QDate()};
    // A reversed range is named and the list stays as it was.
    if (QString e = op::setCreatedDays(days, QTimeZone::systemTimeZone(), f); !e.isEmpty()) {
        countLabel_->setText(tr("The date range cannot be used: %1").arg(e));
        return;
    }
    if (QString e = model_->setFilter(f); !e.isEmpty())
        countLabel_->setText(tr("The session list cannot be read: %1").arg(e));
}

void ArchiveBrowser::updateCount() {
    if (!archive_ || !archive_->isOpen()) {
        countLabel_->clear();
        return;
    }
    countLabel_->setText(tr("Sessions: %1").arg(QLocale().toString(model_->rowCount())));
}

QList<qint64> ArchiveBrowser::selectedSessionIds() const {
    QList<qint64> ids;
    QModelIndexList rows = table_->selectionModel()->selectedRows();
    std::sort(rows.begin(), rows.end(), [](const QModelIndex& a, const QModelIndex& b) { return a.row() < b.row(); });
    for (const QModelIndex& i : rows) ids << i.data(SessionTableModel::SessionIdRole).toLongLong();
    return ids;
}

void ArchiveBrowser::selectSessions(const QList<qint64>& ids) {
    QItemSelection selection;
    for (qint64 id : ids) {
        const int row = model_->rowOf(id);
        if (row < 0) continue;
        const QModelIndex i = model_->index(row, 0);
        selection.select(i, i);
    }
    table_->selectionModel()->select(selection, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    if (!selection.isEmpty())
        table_->selectionModel()->setCurrentIndex(selection.indexes().first(), QItemSelectionModel::NoUpdate);
}

void ArchiveBrowser::selectionChanged() {
    updateActions();
    const QList<qint64> ids = selectedSessionIds();
    if (ids.size() >= 2) {
        showRepeatability();
    } else {
        summary_->hide();
    }
    if (ids.size() == 1) {
        if (ids.first() != shownId_ && ids.first() != loadingId_) {
            // A load still running for the previous selection must not land in the pane.
            loader_->cancel();
            loadingId_ = -1;
            detailTimer_->start();
        }
        return;
    }
    detailTimer_->stop();
    loader_->cancel();
    loadingId_ = -1;
    shownId_ = -1;
    shown_ = {};
    clearPlots();
    details_->setHtml(ids.isEmpty() ? tr("<p>Select a session to see its details.</p>")
                                    : tr("<p>%n sessions selected.</p>", nullptr, static_cast<int>(ids.size())));
}

void ArchiveBrowser::updateActions() {
    const qsizetype n = table_->selectionModel()->selectedRows().size();
    action(Action::Reprocess)->setEnabled(n == 1 && !readOnly_);
    action(Action::Delete)->setEnabled(n >= 1 && !readOnly_);
    action(Action::ExportPdf)->setEnabled(n >= 1);
    action(Action::ExportCsv)->setEnabled(n >= 1);
    action(Action::ExportJson)->setEnabled(n == 1);
    action(Action::ExportSamples)->setEnabled(n == 1);
    action(Action::ExportRecording)->setEnabled(n == 1);
    action(Action::Repeatability)->setEnabled(n >= 2);
}

// The samples are read and the plots computed in the loader's thread: the list stays
// responsive, and a result that arrives for an older selection is never shown.
void ArchiveBrowser::showDetails() {
    const QList<qint64> ids = selectedSessionIds();
    if (ids.size() != 1 || !archive_ || !archive_->isOpen()) return;
    loadingId_ = ids.first();
    shownId_ = -1;
    shown_ = {};
    clearPlots();
    showLoading();
    loader_->load(archive_->path(), loadingId_);
}

void ArchiveBrowser::showLoading() {
    details_->setHtml(
        QStringLiteral("<p><i>%1</i></p>").arg(tr("Loading session %1…").arg(loadingId_).toHtmlEscaped()));
}

void ArchiveBrowser::detailsLoaded(const op::SessionDetail& detail) {
    // The loader delivers only its newest request; this also drops one the selection has left.
    if (detail.sessionId != loadingId_) return;
    loadingId_ = -1;
    if (!detail.error.isEmpty()) {
        shownId_ = -1;
        clearPlots();
        details_->setHtml(
            QStringLiteral("<p>%1</p>")
                .arg(tr("Session %1 cannot be shown: %2").arg(detail.sessionId).arg(detail.error).toHtmlEscaped()));
        emit detailsShown(detail.sessionId);
        return;
    }
    shownId_ = detail.sessionId;
    shown_ = detail.session;
    shownPlotProblem_ = detail.plotProblem;
    showSessionText(shown_, shownPlotProblem_);
    showPlots(shown_);
    emit detailsShown(detail.sessionId);
}

void ArchiveBrowser::showSessionText(const report::ReportSession& rs, const QString& plotProblem) {
    const archive::SessionRecord& s = rs.session;
    const auto small = [this](double rad) { return op::smallAngleText(rad, unit_); };
    QString h = QStringLiteral("<h3>%1</h3><table cellspacing='2'>").arg(tr("Session %1").arg(s.id).toHtmlEscaped());
    h += row(tr("Site"), s.siteName);
    if (!s.stationId.isEmpty()) h += row(tr("Station"), s.stationId);
    h += row(tr("Latitude"), QString::fromStdString(units::formatLatitude(s.latitude_rad)));
    if (!s.operatorName.isEmpty()) h += row(tr("Operator"), s.operatorName);
    h += row(tr("Started"), localTime(s.createdUtc));
    h += row(tr("Finished"), localTime(s.finishedUtc));
    QString state = SessionTableModel::stateText(s.state);
    if (!s.failureReason.isEmpty()) state += QStringLiteral(" — ") + s.failureReason;
    h += row(tr("State"), state);
    h += row(tr("Source"), s.source);
    h += row(tr("Raw samples"), QString::number(s.sampleCount));
    QString plan =
        tr("%1 s at %2 °/s").arg(s.plan.duration_s, 0, 'f', 0).arg(units::radToDeg(s.plan.tableRate_rad_s), 0, 'f', 1);
    if (s.plan.reversal) plan += tr(", reversal");
    if (s.plan.wholeTurns) plan += tr(", whole turns");
    if (s.plan.compensation) plan += tr(", compensated");
    h += row(tr("Plan"), plan);
    h += row(tr("Gyro tilt θ"),
             QString::fromStdString(units::formatAngle(s.instrument.tilt_rad, units::AngleUnit::Degrees, 4)));
    h += row(tr("Calibration"), s.calibration.name.isEmpty()
                                    ? tr("none")
                                    : tr("%1 (SHA-256 %2…)").arg(s.calibration.name, s.calibration.sha256.left(12)));
    if (!s.turntableIdentity.isEmpty()) h += row(tr("Turntable"), s.turntableIdentity);
    if (!s.boardIdentity.isEmpty()) h += row(tr("Acquisition board"), s.boardIdentity);
    if (!s.notes.isEmpty()) h += row(tr("Notes"), s.notes);
    h += QStringLiteral("</table>");

    if (rs.results.isEmpty()) {
        h += QStringLiteral("<p>%1</p>").arg(tr("No result.").toHtmlEscaped());
    } else {
        h += QStringLiteral("<h4>%1</h4><table border='1' cellspacing='0' cellpadding='3'><tr>")
                 .arg(tr("Results").toHtmlEscaped());
        for (const QString& c : {tr("Result"), tr("Azimuth"), tr("σ"), tr("Compensated"), tr("Earth-rate ratio"),
                                 tr("Turns"), tr("Options")})
            h += QStringLiteral("<th>%1</th>").arg(c.toHtmlEscaped());
        h += QStringLiteral("</tr>");
        const auto cell = [](const QString& text) {
            return QStringLiteral("<td nowrap>%1</td>").arg(text.toHtmlEscaped());
        };
        for (int i = static_cast<int>(rs.results.size()) - 1; i >= 0; --i) {  // newest first
            const archive::ResultRecord& r = rs.results[i];
            const QJsonObject o = QJsonDocument::fromJson(r.optionsJson.toUtf8()).object();
            QStringList parts;
            if (o.value(QLatin1String("whole_turns")).toBool()) parts << tr("whole turns");
            if (o.value(QLatin1String("drift_term")).toBool()) parts << tr("drift");
            if (o.contains(QLatin1String("bias_term")) && !o.value(QLatin1String("bias_term")).toBool())
                parts << tr("no bias term");
            if (!o.value(QLatin1String("calibration")).toString().isEmpty())
                parts << o.value(QLatin1String("calibration")).toString();
            h += QStringLiteral("<tr>");
            // Id and label, the time below them in small print.
            h += QStringLiteral("<td nowrap>%1<br><small>%2</small></td>")
                     .arg(QStringLiteral("%1 %2").arg(r.id).arg(r.label).toHtmlEscaped(),
                          localTime(r.createdUtc).toHtmlEscaped());
            h += cell(op::azimuthText(r.azimuth_rad, unit_));
            h += cell(small(r.sigma_rad));
            if (r.uncompensatedAzimuth_rad)
                h += QStringLiteral("<td nowrap>%1<br><small>%2</small></td>")
                         .arg(tr("yes").toHtmlEscaped(), tr("uncompensated %1")
                                                             .arg(op::azimuthText(*r.uncompensatedAzimuth_rad, unit_))
                                                             .toHtmlEscaped());
            else h += cell(r.compensated ? tr("yes") : tr("no"));
            h += cell(QString::number(r.earthRateRatio, 'f', 4));
            h += cell(QString::number(r.turns, 'f', 2));
            h += QStringLiteral("<td>%1</td>").arg(parts.join(QStringLiteral(", ")).toHtmlEscaped());
            h += QStringLiteral("</tr>");
        }
        h += QStringLiteral("</table>");
    }
    if (!plotProblem.isEmpty())
        h += QStringLiteral("<p><i>%1</i></p>").arg(tr("No plots: %1").arg(plotProblem).toHtmlEscaped());
    details_->setHtml(h);
}

void ArchiveBrowser::clearPlots() {
    convergencePlot_->setPoints(convergenceSeries_, {});
    convergencePlot_->setBand(convergenceBand_, {}, {});
    residualPlot_->setPoints(residualSeries_, {});
}

void ArchiveBrowser::showPlots(const report::ReportSession& rs) {
    clearPlots();
    if (rs.convergence.size() >= 2) {
        // Deviations from the final value: the interesting scale is arcseconds, not 226°.
        const units::AngleUnit small = op::smallAngleUnit(unit_);
        const double final = rs.convergence.back()[1];
        QList<QPointF> line, lower, upper;
        for (const auto& c : rs.convergence) {
            const double d = op::inUnit(units::wrapPi(c[1] - final), small);
            const double s = op::inUnit(c[2], small);
            line << QPointF(c[0], d);
            lower << QPointF(c[0], d - s);
            upper << QPointF(c[0], d + s);
        }
        convergencePlot_->setXRange(0.0, rs.convergence.back()[0]);
        // The first estimates are far off: show the range where the last three quarters live.
        double lo = 0.0, hi = 0.0;
        for (qsizetype i = line.size() / 4; i < line.size(); ++i) {
            lo = std::min(lo, lower[i].y());
            hi = std::max(hi, upper[i].y());
        }
        const double pad = 0.1 * (hi - lo) + 1e-12;
        convergencePlot_->setYRange(lo - pad, hi + pad);
        convergencePlot_->setBand(convergenceBand_, lower, upper);
        convergencePlot_->setPoints(convergenceSeries_, line);
    }
    if (rs.residuals.size() >= 2) {
        QList<QPointF> pts;
        pts.reserve(static_cast<qsizetype>(rs.residuals.size()));
        for (const auto& r : rs.residuals) pts << QPointF(r[0], units::radPerSecToDegPerHour(r[1]));
        residualPlot_->setXRange(0.0, rs.residuals.back()[0]);
        residualPlot_->setPoints(residualSeries_, pts);
    }
}

report::Repeatability ArchiveBrowser::selectionRepeatability(QString* error) const {
    if (!archive_) {
        if (error) *error = tr("No archive is open.");
        return {};
    }
    QList<report::ReportSession> sessions;
    for (qint64 id : selectedSessionIds()) {
        report::ReportSession rs;
        if (QString e = op::loadReportSession(*archive_, id, false, rs); !e.isEmpty()) {
            if (error) *error = e;
            return {};
        }
        sessions << rs;
    }
    const report::Repeatability r = report::repeatability(sessions);
    if (error) *error = r.sessions < 2 ? tr("Select at least two sessions with a result.") : QString();
    return r;
}

void ArchiveBrowser::showRepeatability() {
    QString error;
    const report::Repeatability r = selectionRepeatability(&error);
    if (r.sessions < 2) {
        summary_->setText(error);
    } else {
        summary_->setText(
            tr("<b>Repeatability</b> of %n sessions: mean %1, standard deviation %2, spread %3", nullptr, r.sessions)
                .arg(op::azimuthText(r.mean_rad, unit_), op::smallAngleText(r.std_rad, unit_),
                     op::smallAngleText(r.spread_rad, unit_)));
    }
    summary_->show();
}

QString ArchiveBrowser::sessionLabel(qint64 id) const {
    const std::optional<archive::SessionSummary> s = model_->summary(model_->rowOf(id));
    if (!s) return tr("session %1").arg(id);
    const QString where = s->siteName.isEmpty() ? s->stationId : s->siteName;
    // Neither a site nor a station: no empty field before the date.
    if (where.isEmpty()) return tr("session %1 (%2)").arg(id).arg(localTime(s->createdUtc));
    return tr("session %1 (%2, %3)").arg(id).arg(where).arg(localTime(s->createdUtc));
}

void ArchiveBrowser::askReprocess() {
    const QList<qint64> ids = selectedSessionIds();
    if (ids.size() != 1 || !archive_ || readOnly_) return;
    // Preselect what the session was recorded with.
    op::ReprocessOptions initial;
    bool compensated = false;
    if (const auto s = model_->summary(model_->rowOf(ids.first()))) compensated = s->compensated;
    if (const auto s = archive_->session(ids.first())) initial.wholeTurns = s->plan.wholeTurns;
    ReprocessDialog dialog(sessionLabel(ids.first()), calibrationName_, initial, compensated, this);
    if (dialog.exec() != QDialog::Accepted) return;
    reprocessSelected(dialog.options(), dialog.compensate());
}

bool ArchiveBrowser::reprocessSelected(const op::ReprocessOptions& options, bool compensate) {
    const QList<qint64> ids = selectedSessionIds();
    if (ids.size() != 1 || !archive_ || readOnly_) return false;
    op::ReprocessOptions o = options;
    if (!o.fallbackArw_rad_sqrt_s) o.fallbackArw_rad_sqrt_s = fallbackArw_;
    if (compensate) {
        if (calibration_.empty()) {
            showError(tr("Reprocess"), tr("No calibration is loaded: load one to compensate the encoder."));
            return false;
        }
        o.compensation = calibration_;
        o.calibrationName = calibrationName_;
    } else {
        o.compensation = HarmonicSeries();
    }
    QGuiApplication::setOverrideCursor(Qt::WaitCursor);
    const QString e = op::reprocess(*archive_, ids.first(), o);
    QGuiApplication::restoreOverrideCursor();
    if (!e.isEmpty()) {
        showError(tr("Reprocess"), tr("The session was not reprocessed: %1").arg(e));
        return false;
    }
    shownId_ = -1;  // its results changed: load it again
    refresh();
    if (selectedSessionIds() == ids) detailTimer_->start();
    emit sessionsChanged();
    return true;
}

bool ArchiveBrowser::deleteSelected() {
    const QList<qint64> ids = selectedSessionIds();
    if (ids.isEmpty() || !archive_ || readOnly_) return false;
    const QString text =
        ids.size() == 1
            ? tr("Delete %1 with its results and raw samples? This cannot be undone.").arg(sessionLabel(ids.first()))
            : tr("Delete %n sessions with their results and raw samples? This cannot be undone.", nullptr,
                 static_cast<int>(ids.size()));
    if (!confirm_ || !confirm_(tr("Delete sessions"), text)) return false;
    QStringList errors;
    int deleted = 0;
    for (qint64 id : ids) {
        if (QString e = archive_->deleteSession(id); !e.isEmpty()) errors << e;
        else ++deleted;
    }
    table_->clearSelection();
    refresh();
    if (deleted > 0) emit sessionsChanged();
    if (!errors.isEmpty()) showError(tr("Delete sessions"), errors.join(QLatin1Char('\n')));
    return deleted > 0;
}

QString ArchiveBrowser::exportSelected(ExportKind kind, const QString& path) {
    if (!archive_) return {};
    return exportSessions(this, *archive_, selectedSessionIds(), kind, path);
}

void ArchiveBrowser::showError(const QString& title, const QString& text) { QMessageBox::warning(this, title, text); }

}  // namespace nf::ui
