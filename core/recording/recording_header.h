// The header every recording carries: who measured, where, with what, and (for simulated
// recordings) the truth.
#pragma once

#include <optional>
#include <string>

#include "core/params.h"
#include "core/simulation_config.h"

namespace nf {

struct RecordingHeader {
    std::string created_utc;      ///< ISO 8601, e.g. 2026-12-13T10:00:00Z
    std::string source;           ///< "simulator", "device", "csv-import", ...
    std::string device_identity;  ///< board / turntable identity strings, if any
    Site site;
    Instrument instrument;
    std::optional<SimulationConfig> truth;  ///< present for simulated recordings
    std::string notes;
};

}  // namespace nf
