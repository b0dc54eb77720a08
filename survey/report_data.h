// The orientation report's data (the gyro orientation results table) as JSON and CSV: the
// job's stations and instrument, every run (time, duration, T, σ, QA, β, decision and flags),
// the known edge (α₀, γ₀, Δ before and after, their difference and the mean applied), each
// oriented edge (T, β, A_t, γ, α_t with σ, back azimuth), the tolerance checks and the units.
// Numbers are decimal degrees (_deg) and arcseconds (_arcsec); the *_text fields and columns
// are the same azimuths in the project's unit.
#pragma once

#include <string>

#include "survey/job.h"
#include "survey/reduction.h"

namespace nf::survey {

/// The report as a JSON document ("format": "northfinder-orientation-report", "version": 1).
std::string reportJson(const Job& job, const JobReduction& reduction);

/// The report as CSV: a header, then one row per line of the job (record "line") and one per
/// run (record "run"); the columns are named in docs/surveying.md. Empty cells for what
/// does not apply or is not available.
std::string reportCsv(const Job& job, const JobReduction& reduction);

}  // namespace nf::survey
