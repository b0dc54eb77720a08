#include "core/printable_excerpt.h"

namespace nf {
namespace {

bool isPrintableAscii(unsigned char c) { return c >= 0x20 && c <= 0x7E; }
bool isUtf8Continuation(unsigned char c) { return (c & 0xC0) == 0x80; }

void appendShown(std::string& out, unsigned char c, NonAscii nonAscii) {
    static constexpr char kHex[] = "0123456789ABCDEF";
    if (isPrintableAscii(c) || (c >= 0x80 && nonAscii == NonAscii::Keep)) {
        out += static_cast<char>(c);
        return;
    }
    out += "\\x";
    out += kHex[c >> 4];
    out += kHex[c & 0xFu];
}

}  // namespace

std::string printableExcerpt(std::string_view text, std::size_t limit, NonAscii nonAscii) {
    constexpr std::string_view kEllipsis = "...";
    std::string out;
    std::size_t cut = 0;  // the longest output so far that still leaves room for the ellipsis
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        const bool boundary = nonAscii == NonAscii::Escape || !isUtf8Continuation(c);
        if (boundary && out.size() + kEllipsis.size() <= limit) cut = out.size();
        appendShown(out, c, nonAscii);
        if (out.size() > limit) {
            out.resize(cut);
            if (cut + kEllipsis.size() <= limit) out += kEllipsis;
            return out;
        }
    }
    return out;
}

}  // namespace nf
