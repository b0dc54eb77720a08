// The one way untrusted text (a file's bytes, a serial line, a user's entry) goes into a
// message: one line, printable, and short, whatever the text holds.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace nf {

/// What becomes of bytes from 0x80 up.
enum class NonAscii {
    Escape,  ///< \xHH like control characters (wire protocols, file contents of unknown encoding)
    Keep,    ///< kept as they are (UTF-8 user text such as "30°"); a cut never splits a character
};

/// `text` with printable ASCII kept and control characters (and DEL) as \xHH, at most `limit`
/// bytes long: a longer excerpt is cut and ends in "..." within the limit.
std::string printableExcerpt(std::string_view text, std::size_t limit, NonAscii nonAscii = NonAscii::Escape);

}  // namespace nf
