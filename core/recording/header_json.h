// RecordingHeader <-> JSON text: the self-describing part of every recording.
// All values are SI and every key carries its unit ("latitude_rad", "duration_s", ...), so
// the text reads unambiguously without this code. Key list: docs/recording-format.md.
#pragma once

#include <string>

#include "core/recording/recording_header.h"

namespace nf {

/// Pretty-printed JSON of every field (truth only when present). Never fails; strings
/// that are not valid UTF-8 have the offending bytes replaced by U+FFFD.
std::string headerToJson(const RecordingHeader& header);

/// Parse headerToJson() output. Returns "" or a message naming the field by its JSON path,
/// e.g. "truth.table.periodic.harmonics[2].k: must be an integer from 1 to 64". Unknown
/// keys are ignored (newer writers may add fields); every documented key is required,
/// except "truth" which may be absent or null. `out` is only written on success.
std::string headerFromJson(const std::string& text, RecordingHeader& out);

}  // namespace nf
