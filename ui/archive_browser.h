// The archive browser: the stored sessions in a sortable, filterable table (the database
// filters, sorts and pages: op::SessionTableModel); the selected
// session's fields, results and plots (recomputed from its raw samples); and what can be done
// with a selection: reprocess with other options, delete (after a confirmation), export
// (PDF, CSV, JSON, raw samples), and a repeatability summary of several sessions.
//
// The archive is not owned: the station opens it and keeps it for the program's life. A
// read-only archive (an office archive, a file the user may not write) is browsed with the
// writing actions disabled: setReadOnly().
#pragma once

#include <QList>
#include <QString>
#include <QWidget>

#include <functional>
#include <optional>

#include "app/archive/archive.h"
#include "app/station/reprocess.h"
#include "app/report/report.h"
#include "core/harmonic_series.h"
#include "core/units.h"
#include "ui/export_dialogs.h"

class QAction;
class QCheckBox;
class QComboBox;
class QDateEdit;
class QHBoxLayout;
class QLabel;
class QLineEdit;
class QTableView;
class QTextBrowser;
class QTimer;
class QToolButton;

namespace nf::op {
class SessionTableModel;
class SessionDetailLoader;
struct SessionDetail;
}  // namespace nf::op

namespace nf::ui {

class TimePlot;

class ArchiveBrowser : public QWidget {
    Q_OBJECT
public:
    explicit ArchiveBrowser(archive::Archive* archive, QWidget* parent = nullptr);
    ~ArchiveBrowser() override;

    void setAngleUnit(units::AngleUnit unit);
    /// Read only: reprocess and delete are disabled, and the browser says why.
    void setReadOnly(bool readOnly);
    bool isReadOnly() const { return readOnly_; }
    /// How long the filter waits after the last key typed before it asks the database.
    static constexpr int kFilterDelayMs = 250;
    /// The calibration offered for compensation when reprocessing (empty series: none).
    void setCalibration(const HarmonicSeries& series, const QString& name);

    /// Asks a yes/no question (title, text); the default shows a QMessageBox. Tests replace it.
    using Confirmation = std::function<bool(const QString& title, const QString& text)>;
    void setConfirmation(Confirmation confirm);

    /// Ids of the selected sessions, in table order.
    QList<qint64> selectedSessionIds() const;
    /// Select these sessions (those the filter shows).
    void selectSessions(const QList<qint64>& ids);
    /// The session whose details are shown (-1: none, or still loading).
    qint64 shownSessionId() const { return shownId_; }
    /// The session whose details are being loaded in the background (-1: none).
    qint64 loadingSessionId() const { return loadingId_; }
    /// "session 3 (Hill 7, <local time>)": how dialogs name a session.
    QString sessionLabel(qint64 id) const;

    /// The repeatability of the selected sessions' latest results; error: why none.
    report::Repeatability selectionRepeatability(QString* error = nullptr) const;

    /// The actions behind the buttons (all with tooltips), e.g. for the lead's menus.
    enum class Action {
        Refresh,
        Reprocess,
        Delete,
        ExportPdf,
        ExportCsv,
        ExportJson,
        ExportSamples,
        ExportRecording,
        Repeatability
    };
    QAction* action(Action which) const;

    /// The estimator's fallback ARW of reprocessing (the stored gyro characterisation's);
    /// nullopt: each session's own.
    void setReprocessFallbackArw(std::optional<double> arw_rad_sqrt_s) { fallbackArw_ = arw_rad_sqrt_s; }
    /// Reprocess the selected session with these options (compensation: the current
    /// calibration when `compensate`; the fallback ARW above unless `options` has one); errors
    /// go to a message box. True on success.
    bool reprocessSelected(const op::ReprocessOptions& options, bool compensate);
    /// Delete the selected sessions after the confirmation. True when something was deleted.
    bool deleteSelected();
    /// Export the selection; with a path no dialog is shown. Returns the file written or "".
    [[nodiscard]] QString exportSelected(ExportKind kind, const QString& path = {});
    /// Show the repeatability summary of the selection in the detail pane.
    void showRepeatability();

    QTableView* table() const { return table_; }
    QLineEdit* filterEdit() const { return filter_; }
    op::SessionTableModel* model() const { return model_; }
    QComboBox* stateFilter() const { return stateFilter_; }
    QComboBox* kindFilter() const { return kindFilter_; }
    /// The day range: each end applies while its box is ticked (local calendar days).
    QCheckBox* fromDayCheck() const { return fromCheck_; }
    QDateEdit* fromDayEdit() const { return fromDay_; }
    QCheckBox* toDayCheck() const { return toCheck_; }
    QDateEdit* toDayEdit() const { return toDay_; }
    /// "Sessions: 12" (those the filter shows), or why the list cannot be read.
    QLabel* countLabel() const { return countLabel_; }
    QLabel* readOnlyLabel() const { return readOnlyLabel_; }
    QTextBrowser* details() const { return details_; }
    QLabel* summaryLabel() const { return summary_; }
    TimePlot* convergencePlot() const { return convergencePlot_; }
    TimePlot* residualPlot() const { return residualPlot_; }

public slots:
    /// Read the archive again; the selection is kept where the sessions still exist.
    void refresh();

signals:
    /// Sessions or results were added or removed here (reprocess, delete).
    void sessionsChanged();
    /// A session's details (or why they cannot be read) have just been put in the pane.
    void detailsShown(qint64 sessionId);

protected:
    void changeEvent(QEvent* event) override;

private:
    void buildActions();
    void applyFilter();
    void updateCount();
    void fillFilterChoices();
    void buildLayout();
    void buildDayRange(QHBoxLayout* row);
    void retranslate();
    void selectionChanged();
    void updateActions();
    void showDetails();
    void detailsLoaded(const op::SessionDetail& detail);
    void showLoading();
    void showSessionText(const report::ReportSession& rs, const QString& plotProblem);
    void showPlots(const report::ReportSession& rs);
    void clearPlots();
    void askReprocess();
    void showError(const QString& title, const QString& text);

    archive::Archive* archive_;
    op::SessionTableModel* model_;
    QTableView* table_ = nullptr;
    QLineEdit* filter_ = nullptr;
    QComboBox* stateFilter_ = nullptr;
    QComboBox* kindFilter_ = nullptr;
    QCheckBox* fromCheck_ = nullptr;
    QCheckBox* toCheck_ = nullptr;
    QDateEdit* fromDay_ = nullptr;
    QDateEdit* toDay_ = nullptr;
    QLabel* countLabel_ = nullptr;
    QLabel* readOnlyLabel_ = nullptr;
    QTimer* filterTimer_;
    bool typed_ = false;  ///< the filter text just changed by a key (applied after kFilterDelayMs)
    bool readOnly_ = false;
    QList<qint64> keptSelection_;  ///< across a model reset (a new filter, order or refresh)
    QToolButton* exportButton_ = nullptr;
    QTextBrowser* details_ = nullptr;
    QLabel* summary_ = nullptr;
    TimePlot* convergencePlot_ = nullptr;
    TimePlot* residualPlot_ = nullptr;
    int convergenceSeries_ = -1, convergenceBand_ = -1, residualSeries_ = -1;
    QTimer* detailTimer_;
    op::SessionDetailLoader* loader_;
    QList<QAction*> actions_;
    Confirmation confirm_;
    units::AngleUnit unit_ = units::AngleUnit::Degrees;
    HarmonicSeries calibration_;
    QString calibrationName_;
    std::optional<double> fallbackArw_;
    qint64 shownId_ = -1;
    qint64 loadingId_ = -1;
    report::ReportSession shown_;  ///< the shown session as loaded (for a unit change)
    QString shownPlotProblem_;
};

}  // namespace nf::ui
