// Bringing the table to rest at the end of a session, whatever ended it: STOP, then wait until
// the controller itself reports rest. Shared by the session and calibration controllers, so
// that every end (finish, abort, a device fault) either confirms the table at rest or says
// loudly that it could not.
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>

#include "devices/turntable.h"

namespace nf::session {

class TableStopper : public QObject {
    Q_OBJECT
public:
    explicit TableStopper(devices::Turntable* turntable, QObject* parent = nullptr);

    /// How long to wait for rest before giving up (default 30 s).
    void setTimeout(int ms) { timeoutMs_ = ms; }
    /// Command STOP and watch the status; finished() follows exactly once (at once when the
    /// turntable is not connected).
    void begin();
    bool active() const { return active_; }

    /// The words of a loud warning that the table could not be confirmed at rest, for
    /// outcome reasons and messages: "the table could not be confirmed at rest (…)".
    static QString notAtRestText(const QString& problem);
    /// `reason` with that warning added (after "; " when there already is a reason).
    static QString withNotAtRest(const QString& reason, const QString& problem);

signals:
    /// atRest: the controller reported rest after the STOP; otherwise `problem` says why not.
    void finished(bool atRest, const QString& problem);

private:
    void onStatus(const devices::TurntableStatus& status);
    void onCompleted(const QString& command);
    void onError(const QString& message);
    void onLinkLost(const QString& reason);
    void end(bool atRest, const QString& problem);

    devices::Turntable* turntable_;
    QTimer poll_, timeout_;
    QList<QMetaObject::Connection> connections_;
    int timeoutMs_ = 30000;
    int stopsSent_ = 0;
    bool active_ = false;
    bool stopAcknowledged_ = false;
    QString lastProblem_;
};

}  // namespace nf::session
