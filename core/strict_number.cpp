#include "core/strict_number.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace nf {

StrictNumber parseStrictNumber(std::string_view text) {
    StrictNumber r;
    // from_chars takes no '+'; a second sign after it must still be refused.
    if (!text.empty() && text.front() == '+') {
        text.remove_prefix(1);
        if (!text.empty() && (text.front() == '+' || text.front() == '-')) return r;
    }
    if (text.empty()) return r;
    double v = 0.0;
    const char* end = text.data() + text.size();
    const auto parsed = std::from_chars(text.data(), end, v, std::chars_format::general);
    if (parsed.ptr != end) return r;
    if (parsed.ec == std::errc::result_out_of_range) {
        r.error = NumberError::OutOfRange;
        return r;
    }
    if (parsed.ec != std::errc()) return r;
    if (!std::isfinite(v)) {
        r.error = NumberError::NotFinite;
        return r;
    }
    r.value = v;
    r.error = NumberError::None;
    return r;
}

std::optional<double> parseFiniteNumber(std::string_view text) {
    const StrictNumber r = parseStrictNumber(text);
    if (!r.ok()) return std::nullopt;
    return r.value;
}

}  // namespace nf
