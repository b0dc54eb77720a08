// The Job menu of the main window and what it drives: New, Open (from the archive), Add known
// edge, Add line to orient, Close, and the export of the orientation report (PDF, CSV, JSON,
// GNU Gama XML); the job dock beside Find North while a job is open; a finished Find North
// filed on the line the procedure names next, after asking β. The job itself, its validation
// and its storage are runs::OrientationJob's (app/station): this class only asks and shows.
#pragma once

#include <QList>
#include <QObject>
#include <QPointer>

#include "app/report/orientation_report.h"
#include "app/session/session_controller.h"
#include "devices/gnss/gnss_receiver.h"

class QAction;
class QMainWindow;
class QMenu;

namespace nf::op {
class AppSettings;
class Station;
}  // namespace nf::op
namespace nf::runs {
class OrientationJob;
}

namespace nf::ui {

class JobDock;
class JobBetaDialog;
struct LineEntry;

class JobMenu : public QObject {
    Q_OBJECT
public:
    /// The menu and the dock for `window`, over the current job of the station's archive.
    JobMenu(op::Station& station, op::AppSettings& settings, QMainWindow* window);

    QMenu* menu() const { return menu_; }
    JobDock* dock() const { return dock_; }
    runs::OrientationJob& job() const { return *job_; }
    void retranslate();
    /// The actions that need no running session are disabled while one runs.
    void setRunning(bool running);
    /// Open the job the settings remember (at start); a job that no longer opens is forgotten.
    void reopenLast();

    /// A session ended: inside a job, a Done (or quality-refused) session asks β and is filed.
    void onSessionFinished(const session::SessionOutcome& outcome, qint64 archiveId);
    /// The β dialog of the session just finished (nullptr when none is open), for tests.
    JobBetaDialog* betaDialog() const;

    /// Where the line dialogs' "Position from GNSS…" reads a receiver (tests give a fake).
    void setGnssReceiverFactory(devices::GnssReceiverFactory factory) { gnssFactory_ = std::move(factory); }

    /// Write the orientation report of the open job to `path` without asking: "" or the error.
    [[nodiscard]] QString writeReport(report::OrientationFormat kind, const QString& path) const;

public slots:
    void newJob();
    void openJob();
    void addKnownEdge();
    void addLineToOrient();
    void closeJob();
    void exportReport(report::OrientationFormat kind);

signals:
    /// An error for the window to show (title, text).
    void errorShown(const QString& title, const QString& text);

private:
    void refresh();
    void rememberJob();
    /// Add the line's new points as stations (an existing station is named without a
    /// position), then the line: all of it or, when anything is refused, nothing.
    QString addLine(const LineEntry& entry);
    void openLineDialog(bool knownEdge);

    op::Station* station_;
    op::AppSettings* settings_;
    runs::OrientationJob* job_;
    QMainWindow* window_;
    QMenu* menu_;
    QMenu* exportMenu_;
    JobDock* dock_;
    QPointer<JobBetaDialog> beta_;
    bool running_ = false;
    QAction *newAction_, *openAction_, *knownAction_, *lineAction_, *closeAction_;
    QList<QAction*> exportActions_;
    devices::GnssReceiverFactory gnssFactory_ = devices::makeNmeaGnssReceiver;
};

}  // namespace nf::ui
