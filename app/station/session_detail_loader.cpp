#include "app/station/session_detail_loader.h"

#include <QThreadPool>

#include <utility>

#include "app/archive/archive.h"
#include "app/station/reprocess.h"

namespace nf::op {

SessionDetail loadSessionDetail(const QString& archivePath, qint64 sessionId) {
    SessionDetail d;
    d.sessionId = sessionId;
    archive::Archive archive;  // made in this thread, so its connection belongs to this thread
    archive::OpenOptions options;
    options.createIfMissing = false;
    options.readOnly = true;  // showing never writes, and a file the user may only read still opens
    d.error = archive.open(archivePath, options);
    if (d.error.isEmpty()) d.error = loadReportSession(archive, sessionId, true, d.session, &d.plotProblem);
    return d;
}

SessionDetailLoader::SessionDetailLoader(QObject* parent) : QObject(parent), pool_(new QThreadPool(this)) {
    // One at a time: a burst of selections must not read the archive in parallel; a queued
    // request overtaken before it starts is skipped without touching the file.
    pool_->setMaxThreadCount(1);
}

SessionDetailLoader::~SessionDetailLoader() {
    cancel();
    // The worker posts its result to this object: it must be done before the object goes.
    pool_->waitForDone();
}

void SessionDetailLoader::load(const QString& archivePath, qint64 sessionId) {
    const quint64 request = ++requests_;
    latest_ = request;
    pending_ = true;
    pool_->start([this, request, archivePath, sessionId] {
        if (latest_ != request) return;
        SessionDetail d = loadSessionDetail(archivePath, sessionId);
        QMetaObject::invokeMethod(
            this, [this, request, d = std::move(d)] { deliver(request, d); }, Qt::QueuedConnection);
    });
}

void SessionDetailLoader::cancel() {
    latest_ = 0;
    pending_ = false;
}

void SessionDetailLoader::deliver(quint64 request, const SessionDetail& detail) {
    if (request != latest_) return;  // the user has asked for something else since
    pending_ = false;
    emit loaded(detail);
}

}  // namespace nf::op
