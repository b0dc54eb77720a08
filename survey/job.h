// The orientation job: its stations, lines and runs, the procedure, the tolerances and the
// units. Plain data in SI (radians, metres, seconds); `validate` says what a job must hold,
// and the editing functions change a job only when the result is valid.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/estimator.h"
#include "survey/azimuth_chain.h"
#include "survey/procedure.h"
#include "survey/project_units.h"
#include "survey/tolerances.h"

namespace nf::survey {

struct GeodeticPosition {
    double latitude_rad = 0.0;   ///< north positive
    double longitude_rad = 0.0;  ///< east positive
    double height_m = 0.0;       ///< ellipsoidal height
};

struct GridPosition {
    double easting_m = 0.0;
    double northing_m = 0.0;
    std::string crs;  ///< e.g. "EPSG:4547", or a PROJ string
};

struct Station {
    std::string name;
    std::optional<GeodeticPosition> geodetic;
    std::optional<GridPosition> grid;
    /// γ at the station (the geodesy library computes it from the position; here it is a
    /// number). Needed before a line from this station can be reduced.
    std::optional<double> convergence_rad;
    double laplace_rad = 0.0;  ///< L, geodetic − astronomic azimuth (user-entered)
};

struct Line {
    std::string name;     ///< unique in the job, e.g. "K1-K2"
    std::string station;  ///< where the instrument stands
    std::string target;   ///< what β points at
    bool knownEdge = false;
    std::optional<double> gridAzimuth_rad;  ///< α₀ of a known edge
    double gridAzimuthSigma_rad = 0.0;      ///< its σ (0: taken as exact)
    double arcToChord_rad = 0.0;            ///< δ of the line (user-entered, usually 0)
};

/// What the north finder gave for a run: the part of a FindResult the job keeps.
struct Measurement {
    double azimuth_rad = 0.0;  ///< T
    double sigma_rad = 0.0;    ///< σ_T
    bool valid = false;        ///< the quality gate's verdict
    std::string problem;       ///< why not valid
    double earthRateRatio = 0.0;
    bool reversal = false;  ///< both directions used
};

Measurement measurementOf(const FindResult& result);

struct Run {
    int id = 0;  ///< assigned by addRun, unique in the job
    std::string line;
    RunGroup group = RunGroup::Before;
    std::string sessionUuid;  ///< the archived session the run came from ("" when none)
    std::string startedUtc;   ///< ISO 8601, as the caller recorded it
    double duration_s = 0.0;
    Measurement measured;
    double beta_rad = 0.0;  ///< β in [0, 2π)
    double betaSigma_rad = 0.0;
    bool rejected = false;
    std::string reason;  ///< why rejected (required) or a note on acceptance
};

/// Counted in the reduction: accepted and with a valid measurement.
bool isUsable(const Run& run);

struct Job {
    std::string name;
    std::string instrument;
    std::vector<Station> stations;
    std::vector<Line> lines;
    std::vector<Run> runs;
    Procedure procedure;
    TolerancePreset tolerancePreset = TolerancePreset::Class15;
    ToleranceLimits customLimits;  ///< used when the preset is Custom
    ProjectUnit units = ProjectUnit::Dms;
};

/// "" or the first thing wrong, naming its place ("lines[1] (P1-P2): a known edge needs its
/// grid azimuth", "runs[3]: β must be in [0°, 360°)", "runs[0]: unknown line \"X\"").
[[nodiscard]] std::string validate(const Job& job);

/// The limits in force (the preset's, or the custom ones).
ToleranceLimits limitsOf(const Job& job);

const Station* findStation(const Job& job, const std::string& name);
const Line* findLine(const Job& job, const std::string& name);
const Run* findRun(const Job& job, int id);

/// The corrections of a line (γ and L of its station, δ of the line); nullopt when γ is not given.
std::optional<LineCorrections> correctionsOf(const Job& job, const Line& line);

// Editing: "" and the job changed, or what is wrong and the job unchanged.
[[nodiscard]] std::string addStation(Job& job, Station station);
[[nodiscard]] std::string addLine(Job& job, Line line);
/// The run gets the next id (returned in `id` when given).
[[nodiscard]] std::string addRun(Job& job, Run run, int* id = nullptr);
/// Reject (a reason is required) or accept again (the reason is kept as a note).
[[nodiscard]] std::string decideRun(Job& job, int id, bool rejected, std::string reason);

}  // namespace nf::survey
