// The archive browser's details of one session (fields, results, the plots recomputed from
// its raw samples), loaded off the GUI thread: reading a 30-minute session's samples and
// running the estimator over them froze the window for most of a second.
//
// Each load opens its own read-only connection to the archive file in the worker thread (a
// Qt SQL connection may only be used in the thread that made it). Loads run one at a time;
// only the newest request's result is delivered, so a user who has meanwhile selected
// another session never sees the older one.
#pragma once

#include <QObject>
#include <QString>

#include <atomic>

#include "app/report/report.h"

class QThreadPool;

namespace nf::op {

struct SessionDetail {
    qint64 sessionId = -1;
    QString error;  ///< "" or why the session could not be read (archive locked or gone, no such session)
    report::ReportSession session;
    QString plotProblem;  ///< "" or why the session has no plots (it is still shown)
};

class SessionDetailLoader : public QObject {
    Q_OBJECT
public:
    explicit SessionDetailLoader(QObject* parent = nullptr);
    ~SessionDetailLoader() override;  ///< waits for a load under way (its result is dropped)

    /// Start loading the session from the archive file at `archivePath`; whatever was
    /// requested before is dropped. loaded() follows on this object's thread.
    void load(const QString& archivePath, qint64 sessionId);
    /// Drop the pending request (nothing will be delivered for it).
    void cancel();
    /// A request is pending: its result has not been delivered yet.
    bool isLoading() const { return pending_; }

signals:
    void loaded(const nf::op::SessionDetail& detail);

private:
    void deliver(quint64 request, const SessionDetail& detail);

    QThreadPool* pool_;
    std::atomic<quint64> latest_{0};  ///< the newest request; 0: none wanted
    quint64 requests_ = 0;
    bool pending_ = false;
};

/// The synchronous load a worker runs: a fresh read-only connection to `archivePath`, the
/// session with its results and the plots of its latest result.
SessionDetail loadSessionDetail(const QString& archivePath, qint64 sessionId);

}  // namespace nf::op
