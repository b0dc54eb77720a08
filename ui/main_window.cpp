#include "ui/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFile>
#include <QFileInfo>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <cmath>
#include <QSplitter>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>

#include "app/settings/app_settings.h"
#include "app/station/calibration_loader.h"
#include "app/presentation/quality.h"
#include "app/settings/translation_loader.h"
#include "ui/archive_browser.h"
#include "app/presentation/budget_inputs.h"
#include "app/presentation/planning.h"
#include "ui/characterise_dialog.h"
#include "ui/calibration_dialog.h"
#include "ui/calibration_wizard.h"
#include "ui/error_budget_view.h"
#include "ui/export_dialogs.h"
#include "ui/live_plots_panel.h"
#include "ui/result_panel.h"
#include "ui/session_panel.h"
#include "ui/help_actions.h"
#include "ui/job_menu.h"
#include "ui/office_menu.h"
#include "ui/settings_dialog.h"
#include "ui/unit_labels.h"

namespace nf::ui {
namespace {

QString findButtonStyle(bool running) {
    return running ? QStringLiteral(
                         "QPushButton { background: #c62828; color: white; font-size: 20px; font-weight: bold;"
                         " padding: 14px; border-radius: 6px; }")
                   : QStringLiteral(
                         "QPushButton { background: #1565c0; color: white; font-size: 20px; font-weight: bold;"
                         " padding: 14px; border-radius: 6px; }"
                         " QPushButton:disabled { background: #90a4ae; }");
}

}  // namespace

MainWindow::MainWindow(op::Station& station, op::AppSettings& settings, const MainWindowOptions& options,
                       QWidget* parent)
    : QMainWindow(parent), options_(options), settings_(&settings), station_(&station) {
    setObjectName(QStringLiteral("mainWindow"));
    // The archive first: the archive browser reads it as soon as it exists.
    const QString archivePath = options_.archivePath.isEmpty() ? settings_->archivePath() : options_.archivePath;
    const QString archiveProblem = station_->openArchive(archivePath);
    buildLayout();
    buildActions();

    connect(station_, &op::Station::linkStateChanged, this, &MainWindow::onLinkState);
    connect(station_, &op::Station::sessionStateChanged, this, &MainWindow::onSessionState);
    connect(station_, &op::Station::progress, this, &MainWindow::onProgress);
    connect(station_, &op::Station::liveEstimate, resultPanel_, &ResultPanel::showLive);
    connect(station_, &op::Station::sessionFinished, this, &MainWindow::onFinished);
    connect(station_, &op::Station::statisticsChanged, this, &MainWindow::onStatistics);
    connect(station_, &op::Station::deviceError, this,
            [this](const QString& m) { showError(tr("Instrument error"), m); });
    connect(station_, &op::Station::archiveError, this,
            [this](const QString& m) { showError(tr("Archive error"), m); });

    loadSettings();
    restoreGeometry(settings_->store().value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(settings_->store().value(QStringLiteral("window/state")).toByteArray());
    if (!archiveProblem.isEmpty())
        showError(tr("Archive"),
                  tr("The archive cannot be opened, so sessions will not be stored:\n%1").arg(archiveProblem));
    retranslate();
    updateButtons();
    jobMenu_->reopenLast();
    if (connection_.simulator && options_.autoConnectSimulator) connectInstrument(connection_);
}

MainWindow::~MainWindow() {
    plots_->stop();
    plots_->setSource(nullptr);
}

void MainWindow::buildLayout() {
    auto* left = new QWidget(this);
    auto* leftBox = new QVBoxLayout(left);
    auto* setup = new QGroupBox(left);
    setup->setObjectName(QStringLiteral("setupBox"));
    auto* setupBox = new QVBoxLayout(setup);
    sessionPanel_ = new SessionPanel(setup);
    setupBox->addWidget(sessionPanel_);
    leftBox->addWidget(setup);

    findButton_ = new QPushButton(left);
    findButton_->setObjectName(QStringLiteral("findNorth"));
    findButton_->setMinimumHeight(56);
    connect(findButton_, &QPushButton::clicked, this, [this] {
        if (station_->isRunning() || pendingStart_) abortSession();
        else findNorth();
    });
    leftBox->addWidget(findButton_);
    progress_ = new QProgressBar(left);
    progress_->setObjectName(QStringLiteral("progress"));
    progress_->setRange(0, 1000);
    progress_->setValue(0);
    progress_->setTextVisible(true);
    leftBox->addWidget(progress_);
    state_ = new QLabel(left);
    state_->setObjectName(QStringLiteral("sessionState"));
    state_->setWordWrap(true);
    leftBox->addWidget(state_);

    auto* resultBox = new QGroupBox(left);
    resultBox->setObjectName(QStringLiteral("resultBox"));
    auto* rb = new QVBoxLayout(resultBox);
    resultPanel_ = new ResultPanel(resultBox);
    rb->addWidget(resultPanel_);
    leftBox->addWidget(resultBox, 1);

    auto* scroll = new QScrollArea(this);
    leftScroll_ = scroll;
    resultBox_ = resultBox;
    scroll->setWidget(left);
    scroll->setWidgetResizable(true);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setMinimumWidth(440);

    plots_ = new LivePlotsPanel(this);
    plots_->setSource(&station_->live());

    auto* split = new QSplitter(Qt::Horizontal, this);
    split->addWidget(scroll);
    split->addWidget(plots_);
    split->setStretchFactor(0, 0);
    split->setStretchFactor(1, 1);
    split->setSizes({460, 900});
    setCentralWidget(split);

    archiveDock_ = new QDockWidget(this);
    archiveDock_->setObjectName(QStringLiteral("archiveDock"));
    browser_ = new ArchiveBrowser(station_->archive(), archiveDock_);
    archiveDock_->setWidget(browser_);
    addDockWidget(Qt::BottomDockWidgetArea, archiveDock_);
    archiveDock_->hide();

    linkLabel_ = new QLabel(this);
    linkLabel_->setObjectName(QStringLiteral("linkState"));
    counters_ = new QLabel(this);
    counters_->setObjectName(QStringLiteral("linkCounters"));
    statusBar()->addPermanentWidget(linkLabel_);
    statusBar()->addPermanentWidget(counters_);
    resize(1320, 860);
}

void MainWindow::buildActions() {
    fileMenu_ = menuBar()->addMenu(QString());
    connectAction_ = fileMenu_->addAction(QString(), this, &MainWindow::openConnectionDialog);
    connectAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_K));
    disconnectAction_ = fileMenu_->addAction(QString(), this, [this] { station_->disconnectDevices(); });
    fileMenu_->addSeparator();
    calibrationAction_ = fileMenu_->addAction(QString(), this, &MainWindow::openCalibrationDialog);
    calibrationAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
    exportMenu_ = fileMenu_->addMenu(QString());
    for (int k = 0; k < 4; ++k) {
        QAction* a = exportMenu_->addAction(QString(), this, [this, k] { exportLastSession(k); });
        exportActions_ << a;
    }
    exportActions_[0]->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    officeMenu_ = new OfficeMenu(*settings_, this);
    fileMenu_->addMenu(officeMenu_->menu());
    fileMenu_->addSeparator();
    settingsAction_ = fileMenu_->addAction(QString(), this, &MainWindow::openSettingsDialog);
    settingsAction_->setShortcut(QKeySequence::Preferences);
    if (settingsAction_->shortcut().isEmpty()) settingsAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Comma));
    fileMenu_->addSeparator();
    quitAction_ = fileMenu_->addAction(QString(), this, &QWidget::close);
    quitAction_->setShortcut(QKeySequence::Quit);

    sessionMenu_ = menuBar()->addMenu(QString());
    findAction_ = sessionMenu_->addAction(QString(), this, &MainWindow::findNorth);
    findAction_->setShortcut(QKeySequence(Qt::Key_F5));
    abortAction_ = sessionMenu_->addAction(QString(), this, &MainWindow::abortSession);
    abortAction_->setShortcut(QKeySequence(Qt::Key_Escape));

    viewMenu_ = menuBar()->addMenu(QString());
    unitMenu_ = viewMenu_->addMenu(QString());
    unitGroup_ = new QActionGroup(this);
    int n = 1;
    for (units::AngleUnit u : azimuthUnits()) {
        QAction* a = unitMenu_->addAction(QString());
        a->setCheckable(true);
        a->setData(static_cast<int>(u));
        a->setShortcut(QKeySequence(Qt::CTRL | static_cast<Qt::Key>(Qt::Key_0 + n++)));
        unitGroup_->addAction(a);
        connect(a, &QAction::triggered, this, [this, u] { setAngleUnit(u); });
    }
    archiveAction_ = viewMenu_->addAction(QString(), this, &MainWindow::toggleArchive);
    archiveAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_A));
    pauseAction_ = viewMenu_->addAction(QString());
    pauseAction_->setCheckable(true);
    pauseAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Space));
    connect(pauseAction_, &QAction::toggled, plots_, &LivePlotsPanel::setPaused);
    connect(plots_, &LivePlotsPanel::pausedChanged, pauseAction_, [this](bool p) {
        const QSignalBlocker b(pauseAction_);
        pauseAction_->setChecked(p);
    });

    // Orientation surveys: the Job menu and its dock.
    jobMenu_ = new JobMenu(*station_, *settings_, this);
    menuBar()->addMenu(jobMenu_->menu());
    connect(jobMenu_, &JobMenu::errorShown, this, &MainWindow::showError);

    toolsMenu_ = menuBar()->addMenu(QString());
    calibrateAction_ = toolsMenu_->addAction(QString(), this, &MainWindow::openCalibrationWizard);
    characteriseAction_ = toolsMenu_->addAction(QString(), this, &MainWindow::openCharacteriseDialog);
    characteriseAction_->setObjectName(QStringLiteral("characteriseAction"));
    budgetAction_ = toolsMenu_->addAction(QString(), this, &MainWindow::openErrorBudget);

    helpMenu_ = menuBar()->addMenu(QString());
    manualAction_ = helpMenu_->addAction(QString(), this, [this] { openManual(this); });
    manualAction_->setShortcut(QKeySequence::HelpContents);
    if (manualAction_->shortcut().isEmpty()) manualAction_->setShortcut(QKeySequence(Qt::Key_F1));
    shortcutsAction_ = helpMenu_->addAction(QString(), this, [this] { showShortcuts(this); });
    helpMenu_->addSeparator();
    aboutAction_ = helpMenu_->addAction(QString(), this, [this] {
        QMessageBox::about(this, tr("About North Finder"),
                           tr("<b>North Finder</b> %1<br>Operator software of a rate-biased ring-laser-gyro north "
                              "finder on a continuously rotating turntable.")
                               .arg(QCoreApplication::applicationVersion()));
    });

    auto* tools = addToolBar(QString());
    tools->setObjectName(QStringLiteral("mainToolBar"));
    tools->setMovable(false);
    tools->addAction(connectAction_);
    tools->addAction(calibrationAction_);
    tools->addAction(exportActions_[0]);
    tools->addAction(archiveAction_);
    tools->addAction(settingsAction_);
}

void MainWindow::retranslate() {
    setWindowTitle(tr("North Finder"));
    if (auto* box = findChild<QGroupBox*>(QStringLiteral("setupBox"))) box->setTitle(tr("Session"));
    if (auto* box = findChild<QGroupBox*>(QStringLiteral("resultBox"))) box->setTitle(tr("Result"));
    archiveDock_->setWindowTitle(tr("Archive"));
    fileMenu_->setTitle(tr("&File"));
    connectAction_->setText(tr("&Connect…"));
    connectAction_->setToolTip(tr("Choose the instrument's serial ports, or the simulator (Ctrl+K)"));
    disconnectAction_->setText(tr("&Disconnect"));
    calibrationAction_->setText(tr("Load &calibration…"));
    calibrationAction_->setToolTip(tr("Load the turntable's angle-error calibration (JSON or a CSV curve) (Ctrl+L)"));
    exportMenu_->setTitle(tr("&Export session"));
    const QStringList exportNames = {tr("PDF report…"), tr("CSV summary…"), tr("JSON…"), tr("Raw samples (CSV)…")};
    for (int i = 0; i < exportActions_.size(); ++i) exportActions_[i]->setText(exportNames[i]);
    exportActions_[0]->setToolTip(tr("Export the selected (or last) session as a PDF report (Ctrl+E)"));
    settingsAction_->setText(tr("&Settings…"));
    settingsAction_->setToolTip(tr("Units, language, site, instrument profile, archive location"));
    quitAction_->setText(tr("&Quit"));
    sessionMenu_->setTitle(tr("&Session"));
    findAction_->setText(tr("&Find North"));
    findAction_->setToolTip(tr("Start a north-finding session (F5)"));
    abortAction_->setText(tr("&Abort"));
    abortAction_->setToolTip(tr("Stop the table and end the session; its data are kept (Esc)"));
    viewMenu_->setTitle(tr("&View"));
    unitMenu_->setTitle(tr("Azimuth &unit"));
    for (QAction* a : unitGroup_->actions())
        a->setText(angleUnitLabel(static_cast<units::AngleUnit>(a->data().toInt())));
    archiveAction_->setText(tr("&Archive"));
    archiveAction_->setToolTip(tr("Show or hide the archive of sessions (Ctrl+Shift+A)"));
    pauseAction_->setText(tr("&Pause plots"));
    toolsMenu_->setTitle(tr("&Tools"));
    calibrateAction_->setText(tr("Calibrate &turntable…"));
    calibrateAction_->setToolTip(tr("Measure the turntable's periodic angle error with the gyro (CW and CCW turns)"));
    characteriseAction_->setText(tr("Characterise &gyro…"));
    characteriseAction_->setToolTip(
        tr("Allan deviation of the gyro from long recordings; store its noise figures in the instrument profile"));
    budgetAction_->setText(tr("&Error budget…"));
    budgetAction_->setToolTip(tr("Predicted contribution of each error source for the current set-up"));
    helpMenu_->setTitle(tr("&Help"));
    manualAction_->setText(tr("&Manual"));
    shortcutsAction_->setText(tr("Keyboard &shortcuts"));
    aboutAction_->setText(tr("&About"));
    jobMenu_->retranslate();
    officeMenu_->retranslate();
    updateButtons();
    onLinkState(linkState_, {});
    if (linkState_ == op::LinkState::Connected) onStatistics(station_->statistics());
    // Texts made from the last session in the language of that time: made again.
    if (const std::optional<session::SessionOutcome>& o = station_->lastOutcome(); o && !station_->isRunning()) {
        const session::SessionPlan& plan = station_->currentPlan();
        resultPanel_->showOutcome(
            *o, op::qualityChecks(*o, station_->meanTilt(), plan.site.latitude_rad, plan.quality, plan.calibration));
        progress_->setFormat(stateLabel(o->state));
        onSessionState(sessionState_, stateDetail_);
    }
}

void MainWindow::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QMainWindow::changeEvent(event);
}

QString MainWindow::stateLabel(session::SessionState s) const {
    switch (s) {
    case session::SessionState::Idle: return tr("Ready");
    case session::SessionState::Preparing: return tr("Preparing");
    case session::SessionState::SpinningUp: return tr("Spinning up");
    case session::SessionState::Settling: return tr("Settling");
    case session::SessionState::Acquiring: return tr("Acquiring");
    case session::SessionState::Reversing: return tr("Reversing");
    case session::SessionState::SpinningDown: return tr("Spinning down");
    case session::SessionState::Computing: return tr("Computing");
    case session::SessionState::Done: return tr("Done");
    case session::SessionState::Failed: return tr("Failed");
    case session::SessionState::Aborted: return tr("Aborted");
    }
    return {};
}

QString MainWindow::stateText() const { return state_->text(); }
QString MainWindow::statusCounters() const { return counters_->text(); }

void MainWindow::updateButtons() {
    const bool running = station_->isRunning() || pendingStart_;
    findButton_->setText(running ? tr("Abort") : tr("Find North"));
    findButton_->setToolTip(running ? tr("Stop the table and end the session; its data are kept (Esc)")
                                    : tr("Start a north-finding session with these settings (F5)"));
    findButton_->setStyleSheet(findButtonStyle(running));
    findAction_->setEnabled(!running);
    abortAction_->setEnabled(running);
    connectAction_->setEnabled(!running);
    disconnectAction_->setEnabled(!running && linkState_ != op::LinkState::Disconnected);
    calibrationAction_->setEnabled(!running);
    settingsAction_->setEnabled(!running);
    sessionPanel_->setRunning(running);
    jobMenu_->setRunning(running);
}

void MainWindow::showError(const QString& title, const QString& text) {
    lastError_ = text;
    statusBar()->showMessage(text, 10000);
    // Window-modal and non-blocking: the session's signals keep flowing while it is shown.
    auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, this);
    box->setObjectName(QStringLiteral("errorBox"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
    emit errorShown(text);
}

void MainWindow::connectInstrument(const ConnectionChoice& choice) {
    connection_ = choice;
    ConnectionChoice effective = choice;
    if (options_.simulatorTimeScale) effective.simulation.timeScale = *options_.simulatorTimeScale;
    const devices::DeviceSettings s = deviceSettingsFor(effective, simulationSite(), station_->instrumentProfile());
    if (choice.simulator) {
        // The paper's turntable comes with its calibration, so that the preset is consistent:
        // its sessions are compensated unless the operator unticks it.
        const op::LoadedCalibration paper = op::paperTurntableCalibration();
        if (choice.simulation.paperEncoderError && calibrationIdentity_.sha256 != paper.sha256) {
            applyCalibration(paper);
            sessionPanel_->setCompensation(true);
        } else if (!choice.simulation.paperEncoderError && calibrationIdentity_.sha256 == paper.sha256) {
            // An ideal encoder compensated with the paper's error would gain that error.
            sessionPanel_->setCompensation(false);
        }
    }
    if (QString e = station_->connectDevices(s); !e.isEmpty()) {
        pendingStart_ = false;
        updateButtons();
        showError(tr("Connect"), e);
    }
}

// The site a simulated instrument runs at: the session panel's, else the default site's.
Site MainWindow::simulationSite() const {
    Site site;
    site.name = sessionPanel_->siteName().toStdString();
    const double lat = sessionPanel_->latitude();
    site.latitude_rad = std::isfinite(lat) ? lat : settings_->defaultSite().latitude_rad;
    return site;
}

void MainWindow::openConnectionDialog() {
    auto* dialog = new ConnectionDialog(this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setSimulationContext(simulationSite(), station_->instrumentProfile());
    dialog->setChoice(connection_);
    connect(dialog, &QDialog::accepted, this, [this, dialog] {
        connectInstrument(dialog->choice());
        saveSettings();
    });
    dialog->open();
}

void MainWindow::findNorth() {
    if (station_->isRunning() || pendingStart_) return;
    session::SessionPlan plan;
    if (QString e = sessionPanel_->buildPlan(plan); !e.isEmpty()) {
        showError(tr("Find North"), e);
        return;
    }
    if (station_->linkState() != op::LinkState::Connected) {
        // Connect first; the session starts once both devices answer.
        // The text first: a port that cannot be opened fails inside connectInstrument(), and
        // its "Not connected" must not be overwritten by a "Connecting…" that never ends.
        pendingStart_ = true;
        state_->setText(tr("Connecting…"));
        updateButtons();
        if (station_->linkState() == op::LinkState::Disconnected) connectInstrument(connection_);
        return;
    }
    plan.quality = settings_->qualityLimits();
    op::SessionLabels labels;
    if (plan.compensation) labels.calibration = calibrationIdentity_;
    resultPanel_->clear();
    sessionDuration_ = plan.duration_s;
    progress_->setValue(0);
    progress_->setFormat(tr("%p %"));
    if (QString e = station_->startSession(plan, labels); !e.isEmpty()) {
        showError(tr("Find North"), e);
        updateButtons();
        return;
    }
    plots_->start();
    // On a small screen (1280x720) the set-up is locked now and the result matters: bring the
    // Find button, the state and the whole result box into view.
    showResultBox();
    saveSettings();
    updateButtons();
}

void MainWindow::showResultBox() {
    leftScroll_->ensureWidgetVisible(resultBox_, 0, 0);
    leftScroll_->ensureWidgetVisible(findButton_, 0, 4);
}

void MainWindow::abortSession() {
    if (pendingStart_ && !station_->isRunning()) {
        pendingStart_ = false;
        state_->setText(tr("Start cancelled"));
        updateButtons();
        return;
    }
    station_->abortSession();
}

void MainWindow::onLinkState(op::LinkState state, const QString& detail) {
    linkState_ = state;
    QString text;
    const char* color = "#9e9e9e";
    switch (state) {
    case op::LinkState::Disconnected: text = tr("Disconnected"); break;
    case op::LinkState::Connecting:
        text = tr("Connecting…");
        color = "#f9a825";
        break;
    case op::LinkState::Connected:
        text = station_->simulated() ? tr("Simulator connected") : tr("Instrument connected");
        color = "#2e7d32";
        break;
    }
    linkLabel_->setText(QStringLiteral("<span style='color:%1'>●</span> %2").arg(QLatin1String(color), text));
    linkLabel_->setToolTip(detail.isEmpty() ? text : detail);
    resultPanel_->setConnected(state == op::LinkState::Connected);
    if (state == op::LinkState::Connected && pendingStart_) {
        pendingStart_ = false;
        findNorth();
    } else if (state == op::LinkState::Disconnected && pendingStart_ && !station_->isRunning()) {
        pendingStart_ = false;
        state_->setText(tr("Not connected: %1").arg(detail));
    }
    updateButtons();
}

void MainWindow::onStatistics(const devices::LinkStatistics& s) {
    counters_->setText(tr("frames %1 · CRC errors %2 · gaps %3 · lost %4")
                           .arg(s.frames)
                           .arg(s.crcErrors)
                           .arg(s.sequenceGaps)
                           .arg(s.lostFrames));
}

void MainWindow::onSessionState(session::SessionState s, const QString& detail) {
    sessionState_ = s;
    stateDetail_ = detail;
    state_->setText(detail.isEmpty() ? stateLabel(s) : tr("%1: %2").arg(stateLabel(s), detail));
    if (s != session::SessionState::Acquiring && !session::isFinal(s) && s != session::SessionState::Idle)
        progress_->setFormat(stateLabel(s) + QStringLiteral(" %p %"));
    updateButtons();
}

void MainWindow::onProgress(double acquired, double remaining) {
    const double total = acquired + remaining;
    progress_->setValue(total > 0 ? static_cast<int>(1000.0 * acquired / total) : 0);
    const int left = static_cast<int>(std::ceil(remaining));
    progress_->setFormat(
        tr("%1 — %2:%3 left").arg(stateLabel(sessionState_)).arg(left / 60).arg(left % 60, 2, 10, QLatin1Char('0')));
}

void MainWindow::onFinished(const session::SessionOutcome& o, qint64 archiveId) {
    lastSessionId_ = archiveId;
    plots_->refreshNow();
    plots_->stop();
    const session::SessionPlan& plan = station_->currentPlan();
    resultPanel_->showOutcome(
        o, op::qualityChecks(o, station_->meanTilt(), plan.site.latitude_rad, plan.quality, plan.calibration));
    QTimer::singleShot(0, this, &MainWindow::showResultBox);  // once the panel has its new size
    progress_->setValue(o.state == session::SessionState::Done ? 1000 : progress_->value());
    progress_->setFormat(stateLabel(o.state));
    if (o.state == session::SessionState::Failed && o.reason != lastError_)
        showError(tr("Session failed"), tr("The session failed: %1\nIts data are kept in the archive.").arg(o.reason));
    browser_->refresh();
    updateButtons();
    jobMenu_->onSessionFinished(o, archiveId);  // inside a job: ask β and file the run
}

void MainWindow::setAngleUnit(units::AngleUnit unit) {
    unit_ = unit;
    for (QAction* a : unitGroup_->actions()) a->setChecked(a->data().toInt() == static_cast<int>(unit));
    resultPanel_->setAngleUnit(unit);
    plots_->setAngleUnit(unit);
    browser_->setAngleUnit(unit);
    noteUnsaved(settings_->setAngleUnit(unit));
}

void MainWindow::toggleArchive() {
    archiveDock_->setVisible(!archiveDock_->isVisible());
    if (archiveDock_->isVisible()) browser_->refresh();
}

void MainWindow::openCalibrationDialog() {
    const double lat = sessionPanel_->latitude();
    auto* dialog = new CalibrationDialog(std::isfinite(lat) ? lat : settings_->defaultSite().latitude_rad,
                                         station_->instrumentProfile().tilt_rad, sessionPanel_->tableRate(), this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this, [this, dialog] {
        if (const op::LoadedCalibration* c = dialog->accepted()) applyCalibration(*c);
    });
    dialog->open();
}

void MainWindow::applyCalibration(const op::LoadedCalibration& c) {
    // The archive keeps which calibration each session used (the file's hash, and its JSON
    // so that a reprocess can reuse it).
    calibrationIdentity_ = c.identity();
    sessionPanel_->setCalibration(c.cal.series, c.name);
    sessionPanel_->setCompensation(true);
    browser_->setCalibration(c.cal.series, c.name);
    settings_->setLastCalibrationPath(c.path);
    statusBar()->showMessage(tr("Calibration loaded: %1").arg(c.name), 5000);
}

void MainWindow::openCalibrationWizard() {
    if (station_->linkState() != op::LinkState::Connected) {
        showError(tr("Calibrate turntable"), tr("Connect the instrument (or the simulator) first."));
        return;
    }
    if (station_->isRunning() || pendingStart_) {
        showError(tr("Calibrate turntable"), tr("A session is running."));
        return;
    }
    const double lat = sessionPanel_->latitude();
    CalibrationWizardContext context;
    context.site.name = sessionPanel_->siteName().toStdString();
    context.site.latitude_rad = std::isfinite(lat) ? lat : settings_->defaultSite().latitude_rad;
    context.sessionDuration_s = sessionPanel_->duration();
    if (const std::optional<Calibration> c = op::calibrationOf(calibrationIdentity_)) {
        context.loaded = c->series;
        context.loadedName = calibrationIdentity_.name;
    }
    auto* wizard = new CalibrationWizard(*station_, context, this);
    wizard->setAttribute(Qt::WA_DeleteOnClose);
    wizard->setTableRate(sessionPanel_->tableRate());
    connect(wizard, &CalibrationWizard::loadCalibrationRequested, this, [this](const QString& path) {
        op::LoadedCalibration c;
        if (QString e = op::loadCalibration(path, op::kDefaultCsvOrder, c); !e.isEmpty()) {
            showError(tr("Calibration"), e);
            return;
        }
        applyCalibration(c);
    });
    connect(wizard, &QDialog::finished, this, [this] { updateButtons(); });
    wizard->open();
    updateButtons();
}

void MainWindow::openCharacteriseDialog() {
    auto* dialog = new CharacteriseDialog(*settings_, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &CharacteriseDialog::stored, this, &MainWindow::applyInstrumentProfile);
    dialog->open();
}

void MainWindow::openErrorBudget() {
    const double lat = sessionPanel_->latitude();
    Site site;
    site.latitude_rad = std::isfinite(lat) ? lat : settings_->defaultSite().latitude_rad;
    Instrument profile = station_->instrumentProfile();
    profile.table_rate_rad_s = sessionPanel_->tableRate();
    const std::optional<Calibration> cal = op::calibrationOf(calibrationIdentity_);
    const Calibration* loaded = cal && sessionPanel_->compensation() ? &*cal : nullptr;
    const SimulationConfig* sim = station_->simulated() ? &station_->deviceSettings().simulation : nullptr;
    const std::optional<op::StoredCharacterisation> characterised = settings_->characterisation();
    const ErrorBudgetInputs in =
        op::budgetInputsFor(site, profile, loaded, sim, sessionPanel_->duration(), sessionPanel_->reversal(),
                            characterised ? &characterised->fit : nullptr);
    QStringList notes;
    notes << (loaded ? tr("Compensated with %1.").arg(calibrationIdentity_.name)
                     : tr("Uncompensated: the encoder's periodic error is %1.")
                           .arg(sim ? tr("the simulator's") : tr("unknown without a calibration and not counted")));
    if (sim) notes << tr("Gyro and turntable error figures: the simulator's.");
    else if (characterised)
        notes << tr("Gyro figures: the characterisation of %1; turntable figures beyond the calibration count as zero.")
                     .arg(QLocale().toString(characterised->date.toLocalTime(), QLocale::ShortFormat));
    else notes << tr("Gyro and turntable error figures beyond the profile's ARW are not known and count as zero.");
    auto* view = new ErrorBudgetView(in, notes.join(QLatin1Char(' ')), this);
    view->setAttribute(Qt::WA_DeleteOnClose);
    view->open();
}

void MainWindow::openSettingsDialog() {
    auto* dialog = new SettingsDialog(*settings_, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this, [this, dialog] { applySettingsChanges(dialog->changes()); });
    dialog->open();
}

void MainWindow::applySettingsChanges(const SettingsDialog::Changes& changes) {
    if (changes.language) {
        QString error;
        if (!op::applyLanguage(settings_->language(), &error)) showError(tr("Language"), error);
    }
    if (changes.angleUnit) setAngleUnit(settings_->angleUnit());
    if (changes.site) {
        const op::SiteSettings site = settings_->defaultSite();
        sessionPanel_->setSite(site.name, site.latitude_rad);
    }
    if (changes.instrument) {
        applyInstrumentProfile();
        sessionPanel_->setTableRate(station_->instrumentProfile().table_rate_rad_s);
    }
    if (changes.archivePath && options_.archivePath.isEmpty()) {
        jobMenu_->closeJob();  // the job lives in the archive being left
        if (QString e = station_->openArchive(settings_->archivePath()); !e.isEmpty())
            showError(tr("Archive"), tr("The archive cannot be opened:\n%1").arg(e));
        browser_->refresh();
    }
}

void MainWindow::exportLastSession(int kind) {
    QList<qint64> ids = browser_->selectedSessionIds();
    if (ids.isEmpty() && lastSessionId_ > 0) ids << lastSessionId_;
    if (ids.isEmpty()) {
        showError(tr("Export"), tr("There is no session to export yet: run one, or select sessions in the archive."));
        return;
    }
    static const ExportKind kinds[] = {ExportKind::Pdf, ExportKind::SessionsCsv, ExportKind::Json,
                                       ExportKind::SamplesCsv};
    if (kind < 0 || kind > 3) return;
    exportSessions(this, *station_->archive(), ids, kinds[kind]);
}

void MainWindow::applyInstrumentProfile() {
    const std::optional<op::StoredCharacterisation> c = settings_->characterisation();
    station_->setInstrumentProfile(op::characterisedProfile(settings_->instrument(), c ? &c->fit : nullptr));
    sessionPanel_->setInstrument(station_->instrumentProfile());
    browser_->setReprocessFallbackArw(c ? std::optional<double>(station_->instrumentProfile().arw_rad_sqrt_s)
                                        : std::nullopt);
}

void MainWindow::loadSettings() {
    applyInstrumentProfile();
    const op::SiteSettings site = settings_->defaultSite();
    sessionPanel_->setSite(site.name, site.latitude_rad);
    const op::SessionDefaults defaults = settings_->sessionDefaults();
    sessionPanel_->setDuration(defaults.duration_s);
    sessionPanel_->setReversal(defaults.reversal);
    sessionPanel_->setTableRate(station_->instrumentProfile().table_rate_rad_s);
    const op::DeviceChoice d = settings_->devices();
    connection_.simulator = d.backend == devices::DeviceSettings::Backend::Simulated;
    connection_.turntablePort = d.turntablePort;
    connection_.turntableBaud = d.turntableBaud;
    connection_.gyroPort = d.gyroPort;
    connection_.gyroBaud = d.gyroBaud;
    connection_.gyroProfile = d.gyroProfile;
    connection_.turntableProfile = d.turntableProfile;
    connection_.simulation.azimuth_rad = d.simAzimuth_rad;
    connection_.simulation.arw_rad_sqrt_s = d.simArw_rad_sqrt_s;
    connection_.simulation.paperEncoderError = d.simEncoderError;
    connection_.simulation.timeScale = d.simTimeScale;
    setAngleUnit(settings_->angleUnit());
    // The calibration of the last session, if it still loads (otherwise it is just not loaded).
    if (calibrationIdentity_.sha256.isEmpty() && !settings_->lastCalibrationPath().isEmpty()) {
        op::LoadedCalibration c;
        if (op::loadCalibration(settings_->lastCalibrationPath(), op::kDefaultCsvOrder, c).isEmpty()) {
            applyCalibration(c);
            sessionPanel_->setCompensation(defaults.compensation);
        }
    }
}

void MainWindow::saveSettings() {
    op::DeviceChoice d = settings_->devices();
    d.backend =
        connection_.simulator ? devices::DeviceSettings::Backend::Simulated : devices::DeviceSettings::Backend::Serial;
    d.turntablePort = connection_.turntablePort;
    d.turntableBaud = connection_.turntableBaud;
    d.gyroPort = connection_.gyroPort;
    d.gyroBaud = connection_.gyroBaud;
    d.gyroProfile = connection_.gyroProfile;
    d.turntableProfile = connection_.turntableProfile;
    d.simAzimuth_rad = connection_.simulation.azimuth_rad;
    d.simArw_rad_sqrt_s = connection_.simulation.arw_rad_sqrt_s;
    d.simEncoderError = connection_.simulation.paperEncoderError;
    d.simTimeScale = connection_.simulation.timeScale;
    noteUnsaved(settings_->setDevices(d));
    op::SessionDefaults defaults;
    defaults.duration_s = sessionPanel_->duration();
    defaults.reversal = sessionPanel_->reversal();
    defaults.compensation = sessionPanel_->compensation();
    noteUnsaved(settings_->setSessionDefaults(defaults));
    // The site typed for a session becomes the default for the next one.
    op::SiteSettings site = settings_->defaultSite();
    const double lat = sessionPanel_->latitude();
    if (std::isfinite(lat)) {
        site.name = sessionPanel_->siteName();
        site.latitude_rad = lat;
        noteUnsaved(settings_->setDefaultSite(site));
    }
    settings_->sync();
}

// A setter refuses a value it cannot store (it names it); the rest of the settings are kept.
void MainWindow::noteUnsaved(const QString& error) {
    if (error.isEmpty()) return;
    qWarning("settings not saved: %s", qPrintable(error));
    statusBar()->showMessage(tr("Settings not saved: %1").arg(error), 10000);
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (station_->isRunning()) {
        const auto answer = QMessageBox::question(
            this, tr("Quit"), tr("A session is running. Abort it and quit? Its data are kept in the archive."));
        if (answer != QMessageBox::Yes) {
            event->ignore();
            return;
        }
        station_->abortSession();
    }
    saveSettings();
    settings_->store().setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings_->store().setValue(QStringLiteral("window/state"), saveState());
    event->accept();
}

}  // namespace nf::ui
