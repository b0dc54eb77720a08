// The one CSV tokenizer of the project's text files (curve files, CSV recordings): a line is
// split at every comma. The files have no quoting, so a comma is always a separator.
#pragma once

#include <string_view>
#include <vector>

namespace nf {

/// The fields of `line` (without its line terminator), untrimmed: "a,,b" gives {"a", "", "b"},
/// "" gives {""}. The views point into `line`.
std::vector<std::string_view> splitCsvFields(std::string_view line);

}  // namespace nf
