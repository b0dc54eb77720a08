#include "ui/job_menu.h"

#include <algorithm>

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QInputDialog>
#include <QMainWindow>
#include <QMenu>
#include <QSettings>

#include "app/archive/job_records.h"
#include "app/presentation/angle_text.h"
#include "app/presentation/job_view.h"
#include "app/settings/app_settings.h"
#include "app/station/orientation_job.h"
#include "app/station/station.h"
#include "ui/export_dialogs.h"
#include "ui/job_beta_dialog.h"
#include "ui/job_dock.h"
#include "ui/job_line_dialog.h"
#include "ui/job_new_dialog.h"
#include "ui/job_station_fields.h"

namespace nf::ui {
namespace {

// The settings key of the job open when the program last ran (its archive id).
constexpr const char* kLastJobKey = "job/lastOpen";

}  // namespace

JobMenu::JobMenu(op::Station& station, op::AppSettings& settings, QMainWindow* window)
    : QObject(window), station_(&station), settings_(&settings), window_(window) {
    job_ = new runs::OrientationJob(*station.archive(), this);
    menu_ = new QMenu(window);
    menu_->setObjectName(QStringLiteral("jobMenu"));
    newAction_ = menu_->addAction(QString(), this, &JobMenu::newJob);
    newAction_->setObjectName(QStringLiteral("newJobAction"));
    newAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N));
    openAction_ = menu_->addAction(QString(), this, &JobMenu::openJob);
    openAction_->setObjectName(QStringLiteral("openJobAction"));
    openAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
    menu_->addSeparator();
    knownAction_ = menu_->addAction(QString(), this, &JobMenu::addKnownEdge);
    knownAction_->setObjectName(QStringLiteral("addKnownEdgeAction"));
    knownAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_K));
    lineAction_ = menu_->addAction(QString(), this, &JobMenu::addLineToOrient);
    lineAction_->setObjectName(QStringLiteral("addLineAction"));
    lineAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_L));
    menu_->addSeparator();
    exportMenu_ = menu_->addMenu(QString());
    for (report::OrientationFormat k : {report::OrientationFormat::Pdf, report::OrientationFormat::Csv,
                                        report::OrientationFormat::Json, report::OrientationFormat::GamaXml})
        exportActions_ << exportMenu_->addAction(QString(), this, [this, k] { exportReport(k); });
    exportActions_[0]->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));
    menu_->addSeparator();
    closeAction_ = menu_->addAction(QString(), this, &JobMenu::closeJob);
    closeAction_->setObjectName(QStringLiteral("closeJobAction"));
    closeAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_W));

    dock_ = new JobDock(window);
    window->addDockWidget(Qt::RightDockWidgetArea, dock_);
    dock_->hide();
    connect(dock_, &JobDock::decisionRequested, this, [this](int id, bool rejected, const QString& reason) {
        if (QString e = job_->decideRun(id, rejected, reason); !e.isEmpty()) emit errorShown(tr("Orientation job"), e);
    });
    connect(job_, &runs::OrientationJob::changed, this, &JobMenu::refresh);
    retranslate();
}

void JobMenu::retranslate() {
    menu_->setTitle(tr("&Job"));
    newAction_->setText(tr("&New job…"));
    newAction_->setToolTip(tr("Start an orientation job: known edge, lines to orient, 3-2-3 procedure (Ctrl+Shift+N)"));
    openAction_->setText(tr("&Open job…"));
    openAction_->setToolTip(tr("Open an orientation job from the archive (Ctrl+Shift+O)"));
    knownAction_->setText(tr("Add &known edge…"));
    knownAction_->setToolTip(tr("A line of given grid azimuth α₀, for the instrument constant (Ctrl+Shift+K)"));
    lineAction_->setText(tr("Add &line to orient…"));
    lineAction_->setToolTip(tr("A line whose grid azimuth the job finds (Ctrl+Shift+L)"));
    exportMenu_->setTitle(tr("&Export orientation report"));
    const QStringList names = {tr("PDF report…"), tr("CSV…"), tr("JSON…"), tr("GNU Gama XML…")};
    for (int i = 0; i < exportActions_.size(); ++i) exportActions_[i]->setText(names[i]);
    exportActions_[0]->setToolTip(tr("The orientation report as PDF, in the program's language (Ctrl+Shift+E)"));
    closeAction_->setText(tr("&Close job"));
    closeAction_->setToolTip(tr("Close the job (it stays in the archive); Find North then works alone (Ctrl+Shift+W)"));
    refresh();
}

void JobMenu::setRunning(bool running) {
    running_ = running;
    refresh();
}

void JobMenu::refresh() {
    const bool open = job_->isOpen();
    newAction_->setEnabled(!running_);
    openAction_->setEnabled(!running_);
    knownAction_->setEnabled(open);
    lineAction_->setEnabled(open);
    exportMenu_->setEnabled(open);
    closeAction_->setEnabled(open && !running_);
    if (!open) {
        dock_->hide();
        return;
    }
    survey::JobReduction reduction;
    if (QString e = job_->reduction(reduction); !e.isEmpty()) reduction.notes.push_back(e.toStdString());
    dock_->showJob(op::jobView(job_->job(), reduction));
    if (!dock_->isVisible()) {
        dock_->show();
        // About a third of the window: the plots beside it stay readable at 1280 pixels.
        window_->resizeDocks({dock_}, {std::max(440, window_->width() * 35 / 100)}, Qt::Horizontal);
    }
}

void JobMenu::rememberJob() {
    if (job_->isOpen()) settings_->store().setValue(QLatin1String(kLastJobKey), job_->id());
    else settings_->store().remove(QLatin1String(kLastJobKey));
}

void JobMenu::reopenLast() {
    const qint64 id = settings_->store().value(QLatin1String(kLastJobKey), 0).toLongLong();
    if (id <= 0 || job_->isOpen()) return;
    if (QString e = job_->open(id); !e.isEmpty()) {
        settings_->store().remove(QLatin1String(kLastJobKey));
        emit errorShown(tr("Orientation job"), tr("The last job cannot be opened again: %1").arg(e));
    }
}

void JobMenu::newJob() {
    auto* d = new JobNewDialog(
        station_->simulated() ? tr("simulator") : QString(),
        [this](const NewJobEntry& e) {
            runs::JobSettings s;
            s.name = QString::fromStdString(e.name);
            s.instrument = QString::fromStdString(e.instrument);
            s.procedure = e.procedure;
            s.tolerancePreset = e.preset;
            s.customLimits = e.customLimits;
            s.units = e.unit;
            QString error = job_->create(s);
            if (error.isEmpty()) rememberJob();
            return error;
        },
        window_);
    d->setAttribute(Qt::WA_DeleteOnClose);
    d->open();
}

void JobMenu::openJob() {
    QList<archive::JobSummary> jobs;
    if (QString e = archive::JobRecords(*station_->archive()).list(jobs); !e.isEmpty()) {
        emit errorShown(tr("Open job"), e);
        return;
    }
    if (jobs.isEmpty()) {
        emit errorShown(tr("Open job"), tr("The archive holds no orientation job yet: make one with Job ▸ New job…"));
        return;
    }
    QStringList items;
    for (const archive::JobSummary& j : jobs)
        items << (j.problem.isEmpty() ? tr("%1 (%2 lines, %3 runs; %4)")
                                            .arg(j.name)
                                            .arg(j.lines)
                                            .arg(j.runs)
                                            .arg(j.modifiedUtc.toLocalTime().toString(Qt::ISODate))
                                      : tr("%1 (cannot be read: %2)").arg(j.name, j.problem));
    auto* d = new QInputDialog(window_);
    d->setObjectName(QStringLiteral("openJobDialog"));
    d->setAttribute(Qt::WA_DeleteOnClose);
    d->setWindowTitle(tr("Open job"));
    d->setLabelText(tr("Orientation jobs in the archive, most recent first:"));
    d->setComboBoxItems(items);
    d->setComboBoxEditable(false);
    connect(d, &QInputDialog::textValueSelected, this, [this, jobs, items](const QString& chosen) {
        const qsizetype i = items.indexOf(chosen);
        if (i < 0) return;
        if (QString e = job_->open(jobs[i].id); !e.isEmpty()) emit errorShown(tr("Open job"), e);
        else rememberJob();
    });
    d->open();
}

QString JobMenu::addLine(const LineEntry& entry) {
    // Try it all on a copy first, with the job's own functions, so that a refused line leaves
    // no station behind; then apply it through the job, which saves each step.
    survey::Job trial = job_->job();
    QList<runs::StationEntry> fresh;
    for (const runs::StationEntry* p : {&entry.station, &entry.target}) {
        if (survey::findStation(trial, p->name.toStdString())) {
            if (p->geodetic || p->easting_m || p->grid)
                return tr("Station %1 is in the job already: leave its position empty to use it.").arg(p->name);
            continue;
        }
        survey::Station s;
        if (QString e = runs::makeStation(*p, s); !e.isEmpty()) return e;  // it names the station
        if (std::string e = survey::addStation(trial, s); !e.empty()) return QString::fromStdString(e);
        fresh << *p;
    }
    if (std::string e = survey::addLine(trial, entry.line); !e.empty()) return QString::fromStdString(e);
    for (const runs::StationEntry& p : fresh)
        if (QString e = job_->addStation(p); !e.isEmpty()) return e;
    return job_->addLine(entry.line);
}

void JobMenu::addKnownEdge() { openLineDialog(true); }

void JobMenu::addLineToOrient() { openLineDialog(false); }

void JobMenu::openLineDialog(bool knownEdge) {
    auto* d = new JobLineDialog(
        knownEdge, [this](const LineEntry& e) { return addLine(e); }, window_);
    d->setAttribute(Qt::WA_DeleteOnClose);
    // The instrument stands on the station: a receiver there gives its position.
    d->stationFields()->offerGnss(*settings_, gnssFactory_);
    d->open();
}

void JobMenu::closeJob() {
    job_->close();
    rememberJob();
}

void JobMenu::onSessionFinished(const session::SessionOutcome& outcome, qint64 archiveId) {
    if (!job_->isOpen()) return;  // outside a job Find North works alone
    // A run the quality checks refused is filed too (kept, never counted); an aborted or
    // failed session is no run.
    const bool refused = outcome.state == session::SessionState::Failed && outcome.rejected.has_value();
    if (outcome.state != session::SessionState::Done && !refused) return;
    runs::RunEntry run;
    run.result = outcome.result;
    if (!run.result.valid && run.result.problem.empty()) run.result.problem = outcome.reason.toStdString();
    run.duration_s = outcome.acquired_s;
    if (station_->archive())
        if (const std::optional<archive::SessionRecord> r = station_->archive()->session(archiveId)) {
            run.sessionUuid = r->uuid;
            run.startedUtc = r->createdUtc;
        }
    const survey::ProjectUnit unit = job_->job().units;
    const QString measured =
        run.result.valid
            ? tr("%1 ± %2").arg(QString::fromStdString(survey::formatProjectAngle(run.result.azimuth_rad, unit)),
                                op::smallAngleText(run.result.sigma_rad, survey::angleUnitOf(unit)))
            : tr("refused by the quality checks: %1").arg(outcome.reason);
    beta_ = new JobBetaDialog(
        op::nextStepText(job_->nextStep()), measured,
        [this, run](const BetaEntry& b) mutable {
            run.beta_rad = b.beta_rad;
            run.betaSigma_rad = b.sigma_rad;
            return job_->fileRun(run);
        },
        window_);
    beta_->setAttribute(Qt::WA_DeleteOnClose);
    connect(beta_, &QDialog::rejected, this, [this] {
        emit errorShown(tr("Orientation job"),
                        tr("The run was not filed in the job (no β). The session is kept in the archive."));
    });
    beta_->open();
}

JobBetaDialog* JobMenu::betaDialog() const { return beta_.data(); }

QString JobMenu::writeReport(report::OrientationFormat kind, const QString& path) const {
    if (!job_->isOpen()) return tr("No job is open.");
    survey::JobReduction reduction;
    if (QString e = job_->reduction(reduction); !e.isEmpty()) return e;
    const survey::Job& job = job_->job();
    // Gama takes gon or sexagesimal degrees: the one nearer the job's unit.
    const bool sexagesimal = job.units == survey::ProjectUnit::Dms || job.units == survey::ProjectUnit::Degrees;
    return report::writeOrientationDeliverable(kind, path, job, reduction,
                                               sexagesimal ? survey::GamaAngles::Dms : survey::GamaAngles::Gon);
}

void JobMenu::exportReport(report::OrientationFormat kind) {
    if (!job_->isOpen()) return;
    static const char* suffixes[] = {"pdf", "csv", "json", "xml"};
    const QString suffix = QLatin1String(suffixes[static_cast<int>(kind)]);
    const QString name = QStringLiteral("orientation-%1.%2").arg(QString::fromStdString(job_->job().name), suffix);
    const QString path =
        QFileDialog::getSaveFileName(window_, tr("Export orientation report"), QDir(lastExportFolder()).filePath(name));
    if (path.isEmpty()) return;
    rememberExportFolder(path);
    if (QString e = writeReport(kind, path); !e.isEmpty()) emit errorShown(tr("Export"), e);
}

}  // namespace nf::ui
