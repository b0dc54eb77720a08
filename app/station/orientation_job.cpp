#include "app/station/orientation_job.h"

#include <cmath>
#include <utility>

#include "app/archive/archive.h"
#include "app/archive/job_records.h"
#include "app/station/logging.h"
#include "core/constants.h"

namespace nf::runs {
namespace {

QString fromStd(const std::string& s) { return QString::fromStdString(s); }

bool usableMiddleRun(const survey::Job& job) {
    for (const survey::Run& r : job.runs)
        if (r.group == survey::RunGroup::Middle && survey::isUsable(r)) return true;
    return false;
}

// The group a run on `line` goes into (see fileRun).
survey::RunGroup groupFor(const survey::Job& job, const survey::Line& line, const survey::NextStep& next) {
    if (!line.knownEdge) return survey::RunGroup::Middle;
    if (!next.complete && !next.lineMissing && next.line == line.name) return next.group;
    return usableMiddleRun(job) ? survey::RunGroup::After : survey::RunGroup::Before;
}

}  // namespace

OrientationJob::OrientationJob(archive::Archive& archive, QObject* parent) : QObject(parent), archive_(archive) {}

QString OrientationJob::commit(survey::Job edited) {
    if (!isOpen()) return tr("no job is open");
    // The row id means nothing in another file.
    if (archive_.path() != archivePath_)
        return tr("the archive changed since job %1 was opened: open the job again").arg(id_);
    qint64 id = id_;
    if (QString e = archive::JobRecords(archive_).save(edited, id); !e.isEmpty()) return e;
    job_ = std::move(edited);
    emit changed();
    return {};
}

QString OrientationJob::create(const JobSettings& settings) {
    if (settings.name.trimmed().isEmpty()) return tr("the job needs a name");
    survey::Job job;
    job.name = settings.name.toStdString();
    job.instrument = settings.instrument.toStdString();
    job.procedure = settings.procedure;
    job.tolerancePreset = settings.tolerancePreset;
    job.customLimits = settings.customLimits;
    job.units = settings.units;
    if (job.name.size() > 64) return tr("the job's name is longer than 64 bytes");
    if (std::string e = survey::validate(job); !e.empty()) return fromStd(e);
    qint64 id = 0;
    QString uuid;
    if (QString e = archive::JobRecords(archive_).save(job, id, &uuid); !e.isEmpty()) return e;
    qCDebug(lcStation).noquote() << "created job" << id << settings.name;
    job_ = std::move(job);
    id_ = id;
    uuid_ = uuid;
    archivePath_ = archive_.path();
    emit changed();
    return {};
}

QString OrientationJob::open(qint64 id) {
    archive::JobRecord record;
    if (QString e = archive::JobRecords(archive_).load(id, record); !e.isEmpty()) return e;
    job_ = std::move(record.job);
    id_ = record.id;
    uuid_ = record.uuid;
    archivePath_ = archive_.path();
    emit changed();
    return {};
}

void OrientationJob::close() {
    if (!isOpen()) return;
    job_ = {};
    id_ = 0;
    uuid_.clear();
    archivePath_.clear();
    emit changed();
}

QString OrientationJob::addStation(const StationEntry& entry) {
    if (!isOpen()) return tr("no job is open");
    survey::Station station;
    if (QString e = makeStation(entry, station); !e.isEmpty()) return e;
    survey::Job edited = job_;
    if (std::string e = survey::addStation(edited, std::move(station)); !e.empty()) return fromStd(e);
    return commit(std::move(edited));
}

QString OrientationJob::addLine(const survey::Line& line) {
    if (!isOpen()) return tr("no job is open");
    survey::Job edited = job_;
    if (std::string e = survey::addLine(edited, line); !e.empty()) return fromStd(e);
    return commit(std::move(edited));
}

QString OrientationJob::withRun(const RunEntry& entry, survey::Job& edited, int& runId) const {
    if (!isOpen()) return tr("no job is open");
    // The entries a user types, named as they know them (the job's own check would name runs[n]).
    if (!std::isfinite(entry.beta_rad) || entry.beta_rad < 0.0 || entry.beta_rad >= kTwoPi)
        return tr("β must be an angle in [0°, 360°)");
    if (!std::isfinite(entry.betaSigma_rad) || entry.betaSigma_rad < 0.0 || entry.betaSigma_rad >= kPi / 180.0)
        return tr("β's σ must be a finite angle from 0 to below 1°");
    if (!std::isfinite(entry.duration_s) || entry.duration_s < 0.0)
        return tr("the run's duration must be a finite number of seconds");
    const survey::NextStep next = survey::nextStep(job_);
    std::string lineName = entry.line.toStdString();
    if (lineName.empty()) {
        if (next.lineMissing) return tr("the job has no line to measure: %1").arg(fromStd(survey::describe(next)));
        if (next.complete) return tr("the procedure is complete: name the line to file the run on");
        lineName = next.line;
    }
    const survey::Line* line = survey::findLine(job_, lineName);
    if (!line) return tr("the job has no line \"%1\"").arg(entry.line.left(64));

    survey::Run run;
    run.line = lineName;
    run.group = groupFor(job_, *line, next);
    run.sessionUuid = entry.sessionUuid.toStdString();
    run.startedUtc =
        entry.startedUtc.isValid() ? entry.startedUtc.toUTC().toString(Qt::ISODateWithMs).toStdString() : std::string();
    run.duration_s = entry.duration_s;
    run.measured = survey::measurementOf(entry.result);
    run.beta_rad = entry.beta_rad;
    run.betaSigma_rad = entry.betaSigma_rad;
    edited = job_;
    return fromStd(survey::addRun(edited, std::move(run), &runId));
}

QString OrientationJob::checkRun(const RunEntry& entry) const {
    survey::Job edited;
    int id = 0;
    return withRun(entry, edited, id);
}

QString OrientationJob::fileRun(const RunEntry& entry, int* runId) {
    survey::Job edited;
    int id = 0;
    if (QString e = withRun(entry, edited, id); !e.isEmpty()) return e;
    if (QString e = commit(std::move(edited)); !e.isEmpty()) return e;
    qCDebug(lcStation).noquote() << "job" << id_ << ": run" << id << "filed on"
                                 << QString::fromStdString(job_.runs.back().line);
    if (runId) *runId = id;
    return {};
}

QString OrientationJob::decideRun(int runId, bool rejected, const QString& reason) {
    if (!isOpen()) return tr("no job is open");
    if (rejected && reason.trimmed().isEmpty()) return tr("rejecting run %1 needs a reason").arg(runId);
    survey::Job edited = job_;
    if (std::string e = survey::decideRun(edited, runId, rejected, reason.toStdString()); !e.empty()) return fromStd(e);
    return commit(std::move(edited));
}

survey::NextStep OrientationJob::nextStep() const { return survey::nextStep(job_); }

QString OrientationJob::reduction(survey::JobReduction& out) const {
    if (!isOpen()) return tr("no job is open");
    return fromStd(survey::reduce(job_, out));
}

}  // namespace nf::runs
