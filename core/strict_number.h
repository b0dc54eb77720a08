// The one strict number parser of the project: a C-locale decimal that is the whole text.
// std::from_chars only: a Qt application calls setlocale(LC_ALL, "") at start-up, and strtod
// would then refuse "1.5" (or read "1,5") under a German desktop.
#pragma once

#include <optional>
#include <string_view>

namespace nf {

enum class NumberError {
    None,
    NotANumber,  ///< not one decimal number, or text after it
    OutOfRange,  ///< a decimal beyond double's range ("1e999")
    NotFinite,   ///< "inf", "nan" and their spellings
};

struct StrictNumber {
    double value = 0.0;  ///< meaningful when error == None
    NumberError error = NumberError::NotANumber;
    bool ok() const { return error == NumberError::None; }
};

/// `text` as one decimal: an optional sign ('+' or '-', only one), digits with an optional
/// fraction and exponent, nothing before or after (no blanks: trim first where they are allowed).
StrictNumber parseStrictNumber(std::string_view text);

/// parseStrictNumber() for callers that only need to know whether it is a finite number.
std::optional<double> parseFiniteNumber(std::string_view text);

}  // namespace nf
