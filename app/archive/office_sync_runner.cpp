#include "app/archive/office_sync_runner.h"

#include <QMetaObject>

namespace nf::archive {

OfficeSyncRunner::OfficeSyncRunner(QObject* parent) : QObject(parent) { qRegisterMetaType<nf::archive::SyncCounts>(); }

OfficeSyncRunner::~OfficeSyncRunner() {
    if (thread_) thread_->wait();
}

bool OfficeSyncRunner::isRunning() const { return thread_ && thread_->isRunning(); }

bool OfficeSyncRunner::startPush(const QString& localPath, const QString& officeUri) {
    if (isRunning()) return false;
    if (thread_) thread_->wait();
    thread_.reset(QThread::create([this, localPath, officeUri] {
        SyncCounts counts;
        QString error;
        {
            // As the CLI: the office first, so that a refused connection reads nothing locally.
            Archive office, local;
            OpenOptions readOnly;
            readOnly.readOnly = true;
            error = office.open(officeUri);
            if (error.isEmpty()) error = local.open(localPath, readOnly);
            if (error.isEmpty())
                error =
                    ArchiveSync(local, office).run({}, counts, [this](const QString& line) { emit progress(line); });
        }
        emit finished(error, counts);
    }));
    thread_->start();
    return true;
}

}  // namespace nf::archive
