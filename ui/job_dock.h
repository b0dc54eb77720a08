// The orientation job beside Find North: its stations and lines, the procedure's next step,
// the table of runs (a run's context menu rejects it, with a reason, or accepts it again), the
// instrument constant, the tolerance lights and the grid azimuth of the current line in large
// type. It shows an op::JobView (app/presentation/job_view) and asks for decisions through a
// signal: the job itself and its validation live in the application, not here.
#pragma once

#include <QDockWidget>

#include "app/presentation/job_view.h"

class QLabel;
class QTableWidget;
class QVBoxLayout;
class QGroupBox;
class QInputDialog;

namespace nf::ui {

class JobDock : public QDockWidget {
    Q_OBJECT
public:
    explicit JobDock(QWidget* parent = nullptr);

    void showJob(const op::JobView& view);
    const op::JobView& view() const { return view_; }

    /// The menu of the run in `row` (tests call it; the table's context menu shows it).
    QMenu* runMenu(int row);
    /// Ask the reason for rejecting run `id` (a window-modal input dialog, object name
    /// "rejectReasonDialog"); its OK emits decisionRequested(id, true, reason).
    void askRejectReason(int id);

    QTableWidget* runsTable() const { return runs_; }
    QString nextStepText() const;
    QString finalText() const;  ///< the large azimuth, its σ and the back azimuth

signals:
    void decisionRequested(int runId, bool rejected, const QString& reason);

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    void render();

    op::JobView view_;
    QLabel* title_;
    QLabel* settings_;
    QLabel* next_;
    QGroupBox* linesBox_;
    QLabel* stations_;
    QTableWidget* lines_;
    QGroupBox* runsBox_;
    QTableWidget* runs_;
    QGroupBox* constantBox_;
    QLabel *beforeName_, *afterName_, *driftName_, *appliedName_;
    QLabel *before_, *after_, *drift_, *applied_;
    QGroupBox* checksBox_;
    QVBoxLayout* checksLayout_;
    QGroupBox* finalBox_;
    QLabel* finalLine_;
    QLabel* finalAzimuth_;
    QLabel* finalSigma_;
    QLabel* finalBack_;
    QLabel* notes_;
};

}  // namespace nf::ui
