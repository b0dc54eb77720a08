// One north-finding run as another command uses it (`job run`): find's options, and the
// outcome of a run (simulated, from a recording, or live) with its archived session.
#pragma once

#include <QCommandLineParser>
#include <QDateTime>
#include <QString>

#include "core/estimator.h"

namespace nf::cli {

/// What the calling command changes in a find.
struct FindRequest {
    /// Added to the simulated azimuth: a simulated instrument whose measured T is off the
    /// truth by −Δ has azimuthOffset_rad = −Δ.
    double azimuthOffset_rad = 0.0;
    bool quiet = false;    ///< print nothing on stdout (the caller prints)
    bool archive = false;  ///< store the session even without --archive (in the default archive)
};

struct FindOutcome {
    FindResult result;
    QString sessionUuid;  ///< the archived session ("" when none)
    QDateTime startedUtc;
    double duration_s = 0.0;
};

/// Every option of `find`.
void addFindOptions(QCommandLineParser& p);
/// `find` on parsed options; returns its exit code and, when given, fills `outcome`.
int runFindParsed(const QCommandLineParser& p, const FindRequest& request, FindOutcome* outcome);
/// The live form (cmd_find_live.cpp).
int runLiveFind(const QCommandLineParser& p, const FindRequest& request, FindOutcome* outcome);

}  // namespace nf::cli
