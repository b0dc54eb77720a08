// Parsing the JSON text the program is given (calibration files, recording headers): one
// parser for every reader, so that each refuses the same things with the same words.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace nf {

/// Parse `text` into `doc`. "" or what is wrong, on one line: not valid JSON (nlohmann's
/// message without its tag and with raw bytes masked), a duplicate key (`duplicate key "sin"
/// in harmonics[0]`: JSON leaves duplicates undefined and nlohmann keeps the last, so a
/// hand-edited file would silently lose a value), a number too large for a double (named by
/// its path), or nesting deeper than 64 levels. `doc` is unchanged on error.
[[nodiscard]] std::string parseJsonDocument(const std::string& text, nlohmann::json& doc);
[[nodiscard]] std::string parseJsonDocument(const std::string& text, nlohmann::ordered_json& doc);

}  // namespace nf
