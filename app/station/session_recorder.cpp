#include "app/station/session_recorder.h"

#include <QStringList>

#include "app/station/logging.h"
#include "app/station/session_record.h"

namespace nf::runs {

void SessionRecorder::reset() {
    id_ = 0;
    open_ = false;
    tilt_ = archive::TiltMean();
}

QString SessionRecorder::begin(const archive::SessionRecord& record) {
    id_ = 0;
    open_ = false;
    if (!archive_ || !archive_->isOpen()) return {};
    const qint64 id = archive_->createSession(record);
    if (id <= 0) {
        qCWarning(lcStation) << "recording: the archive refused the session:" << archive_->lastError();
        return archive_->lastError();
    }
    id_ = id;
    open_ = true;
    qCDebug(lcStation) << "recording: session" << id_ << "in" << archive_->path() << "from" << record.source;
    return {};
}

QString SessionRecorder::append(std::span<const Sample> samples) {
    tilt_.add(samples);
    if (!recording()) return {};
    QString e = archive_->appendSamples(id_, samples);
    if (!e.isEmpty()) qCWarning(lcStation) << "recording: session" << id_ << "samples refused:" << e;
    return e;
}

QString SessionRecorder::finish(archive::SessionState state, const QString& reason,
                                const std::optional<archive::ResultRecord>& result) {
    if (!recording()) return {};
    QStringList errors;
    // finishSession() below writes whatever is still pending again and reports it, so a flush
    // failure here would be the same problem reported twice.
    (void)archive_->flush();
    if (result && archive_->addResult(id_, *result) <= 0) errors << archive_->lastError();
    if (QString e = archive_->finishSession(id_, state, reason); !e.isEmpty()) errors << e;
    qCDebug(lcStation) << "recording: session" << id_ << "ends" << archive::stateName(state) << reason;
    if (!errors.isEmpty()) qCWarning(lcStation) << "recording: session" << id_ << "did not end cleanly:" << errors;
    open_ = false;
    return errors.join(QStringLiteral("; "));
}

QString SessionRecorder::finish(const session::SessionOutcome& o, archive::SessionState state) {
    std::optional<archive::ResultRecord> result;
    if (o.result.valid) result = liveResultOf(o, meanTilt());
    return finish(state, o.reason, result);
}

}  // namespace nf::runs
