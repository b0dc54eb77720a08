// The operator's main window: session set-up, one large Find North / Abort button, progress,
// the result with its QA lights, live plots, and the archive browser in a dock. It binds the
// widgets to the station (app/station) and keeps no physics of its own.
#pragma once

#include <QMainWindow>
#include <QPointer>

#include <memory>
#include <optional>

#include "app/station/station.h"
#include "core/calibration_file.h"
#include "core/units.h"
#include "ui/connection_dialog.h"
#include "ui/settings_dialog.h"

class QActionGroup;
class QGroupBox;
class QScrollArea;
class QLabel;
class QProgressBar;
class QPushButton;
class QDockWidget;
class QMessageBox;

namespace nf::op {
class AppSettings;
struct LoadedCalibration;
}  // namespace nf::op

namespace nf::ui {

class ArchiveBrowser;
class JobMenu;
class OfficeMenu;
class LivePlotsPanel;
class ResultPanel;
class SessionPanel;

struct MainWindowOptions {
    /// Archive file; empty: the one in the settings (default: the app data folder).
    QString archivePath;
    /// Connect to the saved instrument at start when it is the simulator (the default), so a
    /// new user can press Find North at once.
    bool autoConnectSimulator = true;
    /// Overrides the simulator's speed (tests and screenshots run accelerated).
    std::optional<double> simulatorTimeScale;
};

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    /// The window binds to a station and settings that its caller (main(), a test) built and
    /// that outlive it.
    MainWindow(op::Station& station, op::AppSettings& settings, const MainWindowOptions& options = {},
               QWidget* parent = nullptr);
    ~MainWindow() override;

    op::Station& station() { return *station_; }
    SessionPanel* sessionPanel() const { return sessionPanel_; }
    ResultPanel* resultPanel() const { return resultPanel_; }
    LivePlotsPanel* plots() const { return plots_; }
    ArchiveBrowser* archiveBrowser() const { return browser_; }
    OfficeMenu* officeMenu() const { return officeMenu_; }
    /// The Job menu, its dock and dialogs (orientation surveys).
    JobMenu* jobMenu() const { return jobMenu_; }
    QPushButton* findButton() const { return findButton_; }
    QProgressBar* progressBar() const { return progress_; }
    QString stateText() const;
    QString statusCounters() const;
    /// The last error shown in a dialog ("" if none), for tests.
    QString lastError() const { return lastError_; }

    void setAngleUnit(units::AngleUnit unit);
    units::AngleUnit angleUnit() const { return unit_; }
    /// Scroll the left column so that Find North, the state and the whole result box show
    /// (a small screen: done when a session starts and ends).
    void showResultBox();
    /// Connect with this choice (the connection dialog's OK does this).
    void connectInstrument(const ConnectionChoice& choice);
    Site simulationSite() const;
    /// Take a calibration the calibration dialog accepted (or one loaded at start).
    void applyCalibration(const op::LoadedCalibration& calibration);

public slots:
    void findNorth();
    void abortSession();
    void openConnectionDialog();
    void openCalibrationDialog();
    void openSettingsDialog();
    /// Tools: the in-situ turntable calibration wizard, the gyro characterisation and the
    /// error-budget view.
    void openCalibrationWizard();
    void openCharacteriseDialog();
    void openErrorBudget();
    void exportLastSession(int kind);
    void toggleArchive();

signals:
    void errorShown(const QString& message);

protected:
    void closeEvent(QCloseEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    void buildActions();
    /// The settings' instrument profile, with the stored gyro characterisation's ARW, to the
    /// station (live finds), the planner and the archive's reprocessing.
    void applyInstrumentProfile();
    void buildLayout();
    void retranslate();
    void loadSettings();
    void applySettingsChanges(const SettingsDialog::Changes& changes);
    void saveSettings();
    void noteUnsaved(const QString& error);
    void showError(const QString& title, const QString& text);
    void updateButtons();
    void onLinkState(op::LinkState state, const QString& detail);
    void onSessionState(session::SessionState state, const QString& detail);
    void onProgress(double acquired, double remaining);
    void onFinished(const session::SessionOutcome& outcome, qint64 archiveId);
    void onStatistics(const devices::LinkStatistics& s);
    QString stateLabel(session::SessionState state) const;

    MainWindowOptions options_;
    op::AppSettings* settings_;
    op::Station* station_;
    ConnectionChoice connection_;
    units::AngleUnit unit_ = units::AngleUnit::Degrees;
    bool pendingStart_ = false;
    double sessionDuration_ = 0.0;
    QString lastError_;
    qint64 lastSessionId_ = 0;
    // The loaded calibration and its identity for the archive.
    archive::CalibrationIdentity calibrationIdentity_;

    SessionPanel* sessionPanel_ = nullptr;
    ResultPanel* resultPanel_ = nullptr;
    LivePlotsPanel* plots_ = nullptr;
    ArchiveBrowser* browser_ = nullptr;
    JobMenu* jobMenu_ = nullptr;
    OfficeMenu* officeMenu_ = nullptr;  ///< File > Office archive
    QDockWidget* archiveDock_ = nullptr;
    QPushButton* findButton_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* state_ = nullptr;
    QLabel* linkLabel_ = nullptr;
    QLabel* counters_ = nullptr;
    session::SessionState sessionState_ = session::SessionState::Idle;
    QString stateDetail_;
    QScrollArea* leftScroll_ = nullptr;
    QGroupBox* resultBox_ = nullptr;  // of the last session state (shown again after a language switch)
    op::LinkState linkState_ = op::LinkState::Disconnected;
    // Actions.
    QMenu *fileMenu_ = nullptr, *sessionMenu_ = nullptr, *viewMenu_ = nullptr, *unitMenu_ = nullptr,
          *helpMenu_ = nullptr, *exportMenu_ = nullptr;
    QAction *connectAction_ = nullptr, *disconnectAction_ = nullptr, *calibrationAction_ = nullptr,
            *settingsAction_ = nullptr, *quitAction_ = nullptr, *findAction_ = nullptr, *abortAction_ = nullptr,
            *archiveAction_ = nullptr, *aboutAction_ = nullptr, *pauseAction_ = nullptr, *manualAction_ = nullptr,
            *shortcutsAction_ = nullptr;
    QMenu* toolsMenu_ = nullptr;
    QAction *calibrateAction_ = nullptr, *budgetAction_ = nullptr, *characteriseAction_ = nullptr;
    QList<QAction*> exportActions_;
    QActionGroup* unitGroup_ = nullptr;
};

}  // namespace nf::ui
