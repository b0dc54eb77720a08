// The orientation job the program works on: the survey::Job and its row in the archive. Every
// change is validated and saved to the archive at once (one committed transaction), so a job
// survives a crash like a session does; the CLI's `job` commands and the GUI's job view both
// edit a job through this class.
//
// Error convention: every editing function returns "" and the job changed (saved, changed()
// emitted), or one sentence naming the entry that is wrong, with the job, the archive and
// everything else unchanged.
#pragma once

#include <QDateTime>
#include <QObject>
#include <QString>

#include <optional>

#include "app/station/station_position.h"
#include "core/estimator.h"
#include "survey/job.h"
#include "survey/procedure.h"
#include "survey/reduction.h"

namespace nf::archive {
class Archive;
}

namespace nf::runs {

/// What a new job is made with.
struct JobSettings {
    QString name;  ///< required, at most 64 bytes
    QString instrument;
    survey::Procedure procedure;  ///< "3-2-3" by default
    survey::TolerancePreset tolerancePreset = survey::TolerancePreset::Class15;
    survey::ToleranceLimits customLimits;  ///< used with TolerancePreset::Custom
    survey::ProjectUnit units = survey::ProjectUnit::Dms;
};

/// One north-finding session to file as a run.
struct RunEntry {
    FindResult result;    ///< T, σ_T and the quality gate's verdict (an invalid result is kept, not counted)
    QString sessionUuid;  ///< the archived session ("" when it was not archived)
    QDateTime startedUtc;
    double duration_s = 0.0;
    double beta_rad = 0.0;       ///< β, reference direction → target, clockwise, in [0, 2π)
    double betaSigma_rad = 0.0;  ///< its σ
    /// The line to file on; empty: the line the procedure's next step names.
    QString line;
};

class OrientationJob : public QObject {
    Q_OBJECT
public:
    /// `archive` must be open (read-write) and outlive this object. If it is reopened on
    /// another file, edits are refused until a job is opened again.
    explicit OrientationJob(archive::Archive& archive, QObject* parent = nullptr);

    /// A new job, saved as a new row; it becomes the current job.
    [[nodiscard]] QString create(const JobSettings& settings);
    /// The job of archive row `id` becomes the current job.
    [[nodiscard]] QString open(qint64 id);
    /// No current job any more (everything is saved already).
    void close();

    bool isOpen() const { return id_ > 0; }
    qint64 id() const { return id_; }  ///< the archive row (0 when none is open)
    QString uuid() const { return uuid_; }
    const survey::Job& job() const { return job_; }

    /// A station; with a grid its γ (and the other form of its position) comes from geodesy.
    [[nodiscard]] QString addStation(const StationEntry& entry);
    /// A known edge (knownEdge with gridAzimuth_rad and its σ) or an edge to orient.
    [[nodiscard]] QString addLine(const survey::Line& line);
    /// File a run on `entry.line`, or on the line the next step names. A known-edge run goes
    /// into the next step's group on that line, else "after" once a middle run is usable and
    /// "before" until then; a run on an edge to orient is "middle". `runId` gets the new id.
    [[nodiscard]] QString fileRun(const RunEntry& entry, int* runId = nullptr);
    /// What fileRun(entry) would refuse, without filing anything: a caller checks β and the
    /// line before it spends a session on them (entry.result does not matter here).
    [[nodiscard]] QString checkRun(const RunEntry& entry) const;
    /// Reject (a reason is required) or accept again (the reason is kept as a note).
    [[nodiscard]] QString decideRun(int runId, bool rejected, const QString& reason);

    /// What the procedure asks next (survey::describe gives it as text).
    survey::NextStep nextStep() const;
    /// "" and the reduction (Δ, orientations, checks), or why there is none.
    [[nodiscard]] QString reduction(survey::JobReduction& out) const;

signals:
    /// The current job changed (an edit, open, create or close).
    void changed();

private:
    /// The job with the run of `entry` added (its id in `runId`), or why not.
    [[nodiscard]] QString withRun(const RunEntry& entry, survey::Job& edited, int& runId) const;
    /// `edited` replaces the job once it is saved.
    [[nodiscard]] QString commit(survey::Job edited);

    archive::Archive& archive_;
    survey::Job job_;
    qint64 id_ = 0;
    QString uuid_;
    QString archivePath_;  ///< the file the job's row is in
};

}  // namespace nf::runs
