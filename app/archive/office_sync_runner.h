// A push to the office archive on a thread of its own, for the GUI: the connection and the
// copy take seconds to minutes and must not stop the window. The runner opens its own Archive
// objects on the worker thread (an Archive belongs to one thread; several may have one file
// open), so the station's archive is left as it is.
#pragma once

#include <QObject>
#include <QString>
#include <QThread>

#include <memory>

#include "app/archive/archive_sync.h"

namespace nf::archive {

class OfficeSyncRunner : public QObject {
    Q_OBJECT
public:
    explicit OfficeSyncRunner(QObject* parent = nullptr);
    ~OfficeSyncRunner() override;  ///< waits for a running push

    /// Push the archive file `localPath` (opened read-only) to `officeUri`. Refused (false)
    /// while a push runs.
    bool startPush(const QString& localPath, const QString& officeUri);
    bool isRunning() const;

signals:
    /// One line per session, as the CLI prints them (queued to this object's thread).
    void progress(const QString& line);
    /// error "" when every session was copied; the counts in any case.
    void finished(const QString& error, const nf::archive::SyncCounts& counts);

private:
    std::unique_ptr<QThread> thread_;
};

}  // namespace nf::archive
