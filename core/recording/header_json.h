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
[[nodiscard]] std::string headerFromJson(const std::string& text, RecordingHeader& out);

/// The header's "instrument" object alone, compact JSON (the archive keeps it in a column):
/// the one serialisation of an Instrument.
std::string instrumentToJson(const Instrument& instrument);
/// Parse instrumentToJson() output. A key missing from `text` leaves that field of `out` as it
/// was (text written by an older program lacks it); a key of the wrong type, or text that is
/// no JSON object, is refused with a message naming it, e.g. "instrument.tilt_rad: not a
/// finite number". `out` is only written on success.
[[nodiscard]] std::string instrumentFromJson(const std::string& text, Instrument& out);

}  // namespace nf
