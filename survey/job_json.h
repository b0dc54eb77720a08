// The job file: a job as JSON and back ("format": "northfinder-job", "version": 1). Angles
// are decimal degrees (keys ending _deg), small angles arcseconds (_arcsec); the layout is in
// docs/surveying.md.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "survey/job.h"

namespace nf::survey {

std::string jobToJson(const Job& job);

/// One station as the job file writes it (the report lists the stations the same way).
nlohmann::ordered_json stationToJson(const Station& station);

/// "" and `job` replaced, or one line naming the field that is wrong ("lines[0].grid_azimuth_deg:
/// not a finite number") and `job` unchanged. The job read is also validated.
[[nodiscard]] std::string jobFromJson(const std::string& text, Job& job);

}  // namespace nf::survey
