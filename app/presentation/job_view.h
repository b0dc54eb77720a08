// What the job dock shows of an orientation job, as text in the job's unit: the stations and
// lines, the procedure's next step, one row per run (T, β, A_t, α_t, σ, group, decision and
// flags), the instrument constant before/after with their difference and the mean applied,
// the tolerance checks as lights and the grid azimuth of the current line. Computed from the
// job and its reduction (survey/), without widgets, so that it is tested on its own.
#pragma once

#include <QList>
#include <QString>
#include <QStringList>

#include "core/units.h"
#include "survey/job.h"
#include "survey/reduction.h"

namespace nf::op {

struct JobLineRow {
    QString name;
    QString role;  ///< "known edge α₀ = …" or "to orient"
    QString station;
    QString target;
};

struct JobRunRow {
    int id = 0;
    QString line;
    QString group;       ///< translated group name
    QString measured;    ///< T
    QString beta;        ///< β
    QString targetTrue;  ///< A_t
    QString grid;        ///< α_t
    QString sigma;       ///< σ of the run's α_t (or σ_T when α_t is not available)
    QString status;      ///< "used", "rejected: reason", "invalid: problem", "not counted"
    QString flags;       ///< the failing checks this run takes part in ("" when none)
    bool rejected = false;
    bool invalid = false;  ///< the quality gate refused the measurement
    bool flagged = false;  ///< a check it takes part in fails
};

struct JobCheckLight {
    QString title;    ///< translated check name
    QString subject;  ///< the line (and group) checked
    QString figure;
    QString limit;
    bool pass = true;
};

struct JobConstantText {
    QString before;  ///< "Δ before" value ± σ, or "—"
    QString after;
    QString drift;    ///< after − before ± σ
    QString applied;  ///< the mean applied ± σ
};

struct JobFinalAzimuth {
    bool available = false;
    QString line;     ///< the current line to orient ("" when the job has none)
    QString azimuth;  ///< α_t, or "—"
    QString sigma;    ///< "± σ"
    QString back;     ///< the back azimuth
};

struct JobView {
    QString title;     ///< the job's name and instrument
    QString settings;  ///< procedure, tolerance preset, unit
    QString nextStep;  ///< "known edge K1-K2 (before): run 2 of 3", "complete", ...
    bool complete = false;
    QStringList stations;
    QList<JobLineRow> lines;
    QList<JobRunRow> runs;
    JobConstantText constant;
    QList<JobCheckLight> checks;
    JobFinalAzimuth final;
    QStringList notes;
};

/// The procedure's next step in the UI language.
QString nextStepText(const survey::NextStep& step);
/// A run group in the UI language.
QString runGroupText(survey::RunGroup group);
/// A check's name in the UI language.
QString checkTitle(survey::CheckKind kind);
/// The line the final azimuth shows: the edge to orient the next step names, else the last
/// edge to orient that has an orientation, else the first edge to orient ("" without one).
std::string currentOrientedLine(const survey::Job& job, const survey::JobReduction& reduction);

JobView jobView(const survey::Job& job, const survey::JobReduction& reduction);

}  // namespace nf::op
