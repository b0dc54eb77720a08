// Unit parsing and formatting. Number conversion goes through std::from_chars/std::to_chars
// only: a Qt application calls setlocale(LC_ALL, "") at start-up, so anything built on
// printf/strtod would start writing "30,5" or refuse "30.5" under a German desktop.
#include "core/units.h"

#include "core/printable_excerpt.h"

#include <array>
#include <charconv>
#include <cmath>
#include <system_error>

namespace nf::units {

double wrapTwoPi(double rad) {
    // fmod is exact, so huge inputs keep their true residue. Adding 2*pi to a tiny negative
    // residue rounds to exactly 2*pi, which is outside the half-open range: that is 0.
    double r = std::fmod(rad, kTwoPi);
    if (r < 0.0) r += kTwoPi;
    if (r >= kTwoPi) r = 0.0;
    return r;
}

double wrapPi(double rad) {
    // For r in (pi, 2*pi) the subtraction is exact (Sterbenz), so the result stays above -pi.
    double r = wrapTwoPi(rad);
    if (r > kPi) r -= kTwoPi;
    return r;
}

namespace {

constexpr std::string_view kDegreeSign = "\xC2\xB0";       // U+00B0
constexpr std::string_view kOrdinalSign = "\xC2\xBA";      // U+00BA, often typed for the degree
constexpr std::string_view kPrime = "\xE2\x80\xB2";        // U+2032, minutes
constexpr std::string_view kDoublePrime = "\xE2\x80\xB3";  // U+2033, seconds

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }
char toLower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

std::string_view trim(std::string_view s) {
    while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
    while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
    return s;
}

std::string lowerAscii(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = toLower(c);
    return out;
}

bool startsWithNoCase(std::string_view s, std::string_view prefix) {
    if (s.size() < prefix.size()) return false;
    for (std::size_t i = 0; i < prefix.size(); ++i)
        if (toLower(s[i]) != toLower(prefix[i])) return false;
    return true;
}

bool startsNonFinite(std::string_view s) { return startsWithNoCase(s, "nan") || startsWithNoCase(s, "inf"); }

// Messages are one line: control characters in user text must not break them, and a pasted
// novel must not flood a status bar.
std::string quote(std::string_view text) {
    // Quotes and backslashes are escaped first, so that the quoted text cannot end the quote.
    std::string escaped;
    for (char c : text) {
        if (c == '"' || c == '\\') escaped += '\\';
        escaped += c;
    }
    return "\"" + printableExcerpt(escaped, 64, NonAscii::Keep) + "\"";
}

ParseResult refuse(std::string_view text, std::string_view why) {
    ParseResult r;
    r.error = "angle " + quote(text) + ": " + std::string(why);
    return r;
}

ParseResult accept(double rad) {
    ParseResult r;
    r.value = rad;
    return r;
}

std::string shortDecimal(double v) {
    std::array<char, 64> buf{};
    auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
    return ec == std::errc{} ? std::string(buf.data(), end) : std::string("?");
}

// Reads a degrees / DMS angle. Grammar (spaces allowed between all parts):
//   [hemisphere] [sign] number [deg-mark] [number [min-mark] [number [sec-mark]]] [hemisphere]
// Markers: deg ° º d deg :   min ' ′ m :   sec " ″ '' s
// Hemisphere letters are upper case so that the seconds marker 's' can never be mistaken for
// South. Exponents are not accepted: "120E5" would otherwise be ambiguous with East.
enum class AngleAxis { Any, Latitude, Longitude };

class DegreeParser {
public:
    explicit DegreeParser(std::string_view text, AngleAxis axis = AngleAxis::Any)
        : text_(text), s_(trim(text)), axis_(axis) {}

    ParseResult run();

private:
    struct Component {
        double value = 0.0;
        bool whole = false;  // no fraction digits: needed when a smaller unit follows
    };

    bool atEnd() const { return pos_ >= s_.size(); }
    char peek() const { return atEnd() ? '\0' : s_[pos_]; }
    std::string_view rest() const { return s_.substr(pos_); }
    void skipSpaces() {
        while (!atEnd() && isSpace(s_[pos_])) ++pos_;
    }
    bool take(std::string_view token);
    bool takeHemisphere(char& hemi);
    bool startsNumber() const {
        return isDigit(peek()) || (peek() == '.' && pos_ + 1 < s_.size() && isDigit(s_[pos_ + 1]));
    }

    std::string readLead();
    std::string readComponents();
    std::string readTrail();
    std::string readNumber(Component& c);
    bool takeMark(int index);
    bool takeDegreeMark();
    bool takeMinuteMark();
    bool takeSecondMark();
    std::string whyTrailing() const;
    ParseResult fail(std::string_view why) const { return refuse(text_, why); }

    std::string_view text_;
    std::string_view s_;
    AngleAxis axis_;
    std::size_t pos_ = 0;
    char leadHemi_ = 0, trailHemi_ = 0, sign_ = 0;
    std::array<Component, 3> parts_{};
};

bool DegreeParser::take(std::string_view token) {
    if (rest().substr(0, token.size()) != token) return false;
    pos_ += token.size();
    return true;
}

bool DegreeParser::takeHemisphere(char& hemi) {
    char c = peek();
    if (c != 'N' && c != 'S' && c != 'E' && c != 'W') return false;
    hemi = c;
    ++pos_;
    return true;
}

std::string DegreeParser::readNumber(Component& c) {
    std::size_t start = pos_;
    const char* first = s_.data() + pos_;
    auto [ptr, ec] = std::from_chars(first, s_.data() + s_.size(), c.value, std::chars_format::fixed);
    if (ec == std::errc::result_out_of_range) return "number out of range";
    if (ec != std::errc{}) return "expected a number";
    pos_ += static_cast<std::size_t>(ptr - first);
    c.whole = s_.substr(start, pos_ - start).find('.') == std::string_view::npos;
    if (!std::isfinite(c.value)) return "number out of range";
    return {};
}

bool DegreeParser::takeDegreeMark() {
    std::size_t save = pos_;
    skipSpaces();
    if (take(kDegreeSign) || take(kOrdinalSign) || take(":")) return true;
    for (std::string_view word : {"degrees", "degree", "deg"})
        if (startsWithNoCase(rest(), word)) {
            pos_ += word.size();
            return true;
        }
    if (peek() == 'd' || peek() == 'D') {
        ++pos_;
        return true;
    }
    pos_ = save;
    return false;
}

bool DegreeParser::takeMinuteMark() {
    std::size_t save = pos_;
    skipSpaces();
    // "''" is a seconds marker written with two apostrophes; it cannot end the minutes.
    if (rest().substr(0, 2) == "''") {
        pos_ = save;
        return false;
    }
    if (take("'") || take(kPrime) || take(":") || take("m") || take("M")) return true;
    pos_ = save;
    return false;
}

bool DegreeParser::takeSecondMark() {
    std::size_t save = pos_;
    skipSpaces();
    if (take("\"") || take(kDoublePrime) || take("''") || take("s")) return true;
    pos_ = save;
    return false;
}

std::string DegreeParser::whyTrailing() const {
    std::string_view r = rest();
    if (r.front() == ',') return "unexpected ',' (use '.' as the decimal point)";
    if (r.front() == '+' || r.front() == '-') return "a sign is only allowed in front of the degrees";
    bool singleLetter =
        trim(r.substr(1)).empty() && ((r.front() >= 'a' && r.front() <= 'z') || (r.front() >= 'A' && r.front() <= 'Z'));
    if (singleLetter) {
        if (r.front() == 'N' || r.front() == 'S' || r.front() == 'E' || r.front() == 'W')
            return "two hemisphere letters";
        char up = static_cast<char>(r.front() & ~0x20);
        if (up == 'N' || up == 'S' || up == 'E' || up == 'W')
            return std::string("hemisphere letters are upper case: write '") + up + "'";
        return std::string("unknown hemisphere '") + r.front() + "' (use N, S, E or W)";
    }
    return "unexpected text " + quote(r);
}

std::string DegreeParser::readLead() {
    // Checked before the hemisphere letter, or "NaN" would read as North followed by junk.
    bool signedNonFinite = s_.size() > 1 && (s_[0] == '+' || s_[0] == '-') && startsNonFinite(s_.substr(1));
    if (startsNonFinite(s_) || signedNonFinite) return "not a finite number";
    if (takeHemisphere(leadHemi_)) skipSpaces();
    if (peek() == '+' || peek() == '-') sign_ = s_[pos_++];
    if (startsNumber()) return {};
    if (startsNonFinite(rest())) return "not a finite number";
    if (atEnd()) return "missing the number";
    return "expected a number at " + quote(rest());
}

bool DegreeParser::takeMark(int index) {
    return index == 0 ? takeDegreeMark() : index == 1 ? takeMinuteMark() : takeSecondMark();
}

std::string DegreeParser::readComponents() {
    static constexpr std::array<const char*, 3> kNames = {"degrees", "minutes", "seconds"};
    bool colonPending = false;  // "30:" must be followed by minutes
    for (int i = 0; i < 3; ++i) {
        if (std::string why = readNumber(parts_[i]); !why.empty()) return why;
        if (i > 0 && parts_[i].value >= 60.0)
            return std::string(kNames[i]) + " must be below 60 (got " + shortDecimal(parts_[i].value) + ")";
        bool marked = takeMark(i);
        colonPending = marked && s_[pos_ - 1] == ':';
        if (i == 2) break;

        std::size_t beforeNext = pos_;
        skipSpaces();
        if ((peek() == '+' || peek() == '-') && pos_ + 1 < s_.size() && (isDigit(s_[pos_ + 1]) || s_[pos_ + 1] == '.'))
            return std::string("a sign is not allowed on the ") + kNames[i + 1] + " (put it in front of the degrees)";
        // Without a marker or a space, "30.5.2" is one malformed number, not 30.5° and .2'.
        bool separated = marked || pos_ > beforeNext;
        if (!separated || !startsNumber()) {
            pos_ = beforeNext;
            break;
        }
        if (!parts_[i].whole)
            return std::string(kNames[i]) + " must be a whole number when " + kNames[i + 1] + " follow";
    }
    return colonPending ? "':' must be followed by a number" : "";
}

std::string DegreeParser::readTrail() {
    skipSpaces();
    if (takeHemisphere(trailHemi_)) skipSpaces();
    if (!atEnd()) return whyTrailing();
    if (leadHemi_ && trailHemi_) return "two hemisphere letters";
    if ((leadHemi_ || trailHemi_) && sign_) return "give either a sign or a hemisphere letter, not both";
    return {};
}

ParseResult DegreeParser::run() {
    if (s_.empty()) return fail("the text is empty");
    for (auto step : {&DegreeParser::readLead, &DegreeParser::readComponents, &DegreeParser::readTrail})
        if (std::string why = (this->*step)(); !why.empty()) return fail(why);

    char hemi = leadHemi_ ? leadHemi_ : trailHemi_;
    const bool eastWest = hemi == 'E' || hemi == 'W';
    if (axis_ == AngleAxis::Latitude && eastWest)
        return fail(std::string("'") + hemi +
                    "' is not a latitude hemisphere (use N or S; E and W are for longitudes)");
    if (axis_ == AngleAxis::Longitude && (hemi == 'N' || hemi == 'S'))
        return fail(std::string("'") + hemi +
                    "' is not a longitude hemisphere (use E or W; N and S are for latitudes)");
    double deg = parts_[0].value + parts_[1].value / 60.0 + parts_[2].value / 3600.0;
    if (sign_ == '-' || hemi == 'S' || hemi == 'W') deg = -deg;
    double rad = degToRad(deg);
    if (!std::isfinite(rad)) return fail("number out of range");
    return accept(rad);
}

double toRad(double v, AngleUnit unit) {
    switch (unit) {
    case AngleUnit::Degrees:
    case AngleUnit::Dms: return degToRad(v);
    case AngleUnit::Mil: return milToRad(v);
    case AngleUnit::Mil6000: return mil6000ToRad(v);
    case AngleUnit::Gon: return gonToRad(v);
    case AngleUnit::Arcsec: return arcsecToRad(v);
    case AngleUnit::Radians: return v;
    }
    return v;
}

double fromRad(double rad, AngleUnit unit) {
    switch (unit) {
    case AngleUnit::Degrees:
    case AngleUnit::Dms: return radToDeg(rad);
    case AngleUnit::Mil: return radToMil(rad);
    case AngleUnit::Mil6000: return radToMil6000(rad);
    case AngleUnit::Gon: return radToGon(rad);
    case AngleUnit::Arcsec: return radToArcsec(rad);
    case AngleUnit::Radians: return rad;
    }
    return rad;
}

// A plain decimal number with an optional unit suffix, which must name the expected unit:
// a field labelled "mil" that receives "12 deg" is more likely a mistake than a request.
ParseResult parseDecimal(std::string_view text, AngleUnit unit) {
    std::string_view s = trim(text);
    if (s.empty()) return refuse(text, "the text is empty");
    std::size_t pos = 0;
    bool negative = false;
    if (s[0] == '+' || s[0] == '-') {
        negative = s[0] == '-';
        ++pos;
    }
    std::string_view body = s.substr(pos);
    if (startsNonFinite(body)) return refuse(text, "not a finite number");
    if (body.empty() || !(isDigit(body[0]) || body[0] == '.')) return refuse(text, "expected a number");

    double v = 0.0;
    auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), v, std::chars_format::general);
    if (ec == std::errc::result_out_of_range) return refuse(text, "number out of range");
    if (ec != std::errc{}) return refuse(text, "expected a number");

    std::string_view suffix = trim(body.substr(static_cast<std::size_t>(ptr - body.data())));
    if (!suffix.empty()) {
        if (suffix.front() == ',') return refuse(text, "unexpected ',' (use '.' as the decimal point)");
        std::optional<AngleUnit> named = parseAngleUnit(suffix);
        if (!named) return refuse(text, "unexpected text " + quote(suffix));
        if (*named != unit)
            return refuse(text, "expected a value in " + std::string(angleUnitName(unit)) + ", not " +
                                    std::string(angleUnitName(*named)));
    }
    double rad = toRad(negative ? -v : v, unit);
    if (!std::isfinite(rad)) return refuse(text, "number out of range");
    return accept(rad);
}

// ---- formatting ---------------------------------------------------------------------------

constexpr int kMaxDecimals = 17;  // beyond this a double has nothing left to say

int clampDecimals(int decimals) { return decimals < 0 ? 0 : decimals > kMaxDecimals ? kMaxDecimals : decimals; }

std::string fixed(double v, int decimals) {
    std::array<char, 400> buf{};  // 309 integer digits + point + decimals
    auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed, decimals);
    return ec == std::errc{} ? std::string(buf.data(), end) : std::string("?");
}

bool allZeroDigits(std::string_view s) { return s.find_first_of("123456789") == std::string_view::npos; }

// A value that rounds to zero prints without a sign: "-0.00" would claim a direction.
std::string signedFixed(double v, int decimals) {
    std::string magnitude = fixed(std::fabs(v), decimals);
    return (v < 0.0 && !allZeroDigits(magnitude)) ? "-" + magnitude : magnitude;
}

std::string nonFinite(double v) { return std::isnan(v) ? "nan" : v < 0.0 ? "-inf" : "inf"; }

struct DmsText {
    std::string text;
    bool zero = false;  // rounds to 0°00'00"
};

std::string twoDigits(double v) {
    std::string s = fixed(v, 0);
    return s.size() < 2 ? "0" + s : s;
}

// The seconds are rounded first (by to_chars, correctly), and a rounding up to 60 is carried
// into the minutes and degrees, so 29.99999999° never prints as 29°59'60.00".
DmsText dmsMagnitude(double absDeg, int decimals) {
    double degrees = std::floor(absDeg);
    double minutesTotal = (absDeg - degrees) * 60.0;  // the fractional part is exact
    double minutes = std::floor(minutesTotal);
    double seconds = (minutesTotal - minutes) * 60.0;

    std::string secText = fixed(seconds, decimals);
    double rounded = 0.0;
    std::from_chars(secText.data(), secText.data() + secText.size(), rounded);
    if (rounded >= 60.0) {
        secText = fixed(0.0, decimals);
        minutes += 1.0;
    }
    if (minutes >= 60.0) {
        minutes -= 60.0;
        degrees += 1.0;
    }
    std::size_t intDigits = secText.find('.') == std::string::npos ? secText.size() : secText.find('.');
    if (intDigits < 2) secText = "0" + secText;

    DmsText out;
    out.zero = degrees == 0.0 && minutes == 0.0 && allZeroDigits(secText);
    out.text = fixed(degrees, 0) + std::string(kDegreeSign) + twoDigits(minutes) + "'" + secText + "\"";
    return out;
}

std::string_view suffixFor(AngleUnit unit) {
    switch (unit) {
    case AngleUnit::Degrees:
    case AngleUnit::Dms: return kDegreeSign;
    case AngleUnit::Mil: return " mil";
    case AngleUnit::Mil6000: return " mil6000";
    case AngleUnit::Gon: return " gon";
    case AngleUnit::Arcsec: return "\"";
    case AngleUnit::Radians: return " rad";
    }
    return {};
}

}  // namespace

std::optional<AngleUnit> parseAngleUnit(std::string_view text) {
    struct Alias {
        std::string_view name;
        AngleUnit unit;
    };
    static constexpr std::array<Alias, 28> kAliases = {{
        {"deg", AngleUnit::Degrees},       {"degs", AngleUnit::Degrees},
        {"degree", AngleUnit::Degrees},    {"degrees", AngleUnit::Degrees},
        {kDegreeSign, AngleUnit::Degrees}, {"dms", AngleUnit::Dms},
        {"mil", AngleUnit::Mil},           {"mils", AngleUnit::Mil},
        {"gon", AngleUnit::Gon},           {"gons", AngleUnit::Gon},
        {"grad", AngleUnit::Gon},          {"grads", AngleUnit::Gon},
        {"gradian", AngleUnit::Gon},       {"gradians", AngleUnit::Gon},
        {"arcsec", AngleUnit::Arcsec},     {"arcsecs", AngleUnit::Arcsec},
        {"arcsecond", AngleUnit::Arcsec},  {"arcseconds", AngleUnit::Arcsec},
        {"as", AngleUnit::Arcsec},         {"\"", AngleUnit::Arcsec},
        {kDoublePrime, AngleUnit::Arcsec}, {"rad", AngleUnit::Radians},
        {"rads", AngleUnit::Radians},      {"radian", AngleUnit::Radians},
        {"radians", AngleUnit::Radians},   {"mil6000", AngleUnit::Mil6000},
        {"mils6000", AngleUnit::Mil6000},  {"mil (6000)", AngleUnit::Mil6000},
    }};
    std::string key = lowerAscii(trim(text));
    for (const Alias& a : kAliases)
        if (a.name == key) return a.unit;
    return std::nullopt;
}

std::string_view angleUnitName(AngleUnit unit) {
    switch (unit) {
    case AngleUnit::Degrees: return "deg";
    case AngleUnit::Dms: return "dms";
    case AngleUnit::Mil: return "mil";
    case AngleUnit::Mil6000: return "mil6000";
    case AngleUnit::Gon: return "gon";
    case AngleUnit::Arcsec: return "arcsec";
    case AngleUnit::Radians: return "rad";
    }
    return "?";
}

ParseResult parseAngle(std::string_view text) { return DegreeParser(text).run(); }
ParseResult parseLatitude(std::string_view text) { return DegreeParser(text, AngleAxis::Latitude).run(); }
ParseResult parseLongitude(std::string_view text) { return DegreeParser(text, AngleAxis::Longitude).run(); }

ParseResult parseAngle(std::string_view text, AngleUnit unit) {
    if (unit == AngleUnit::Degrees || unit == AngleUnit::Dms) return parseAngle(text);
    return parseDecimal(text, unit);
}

std::string formatAngle(double rad, AngleUnit unit, int decimals) {
    decimals = clampDecimals(decimals);
    double v = fromRad(rad, unit);
    if (!std::isfinite(v)) return nonFinite(v) + std::string(suffixFor(unit));
    if (unit != AngleUnit::Dms) return signedFixed(v, decimals) + std::string(suffixFor(unit));
    DmsText dms = dmsMagnitude(std::fabs(v), decimals);
    return (v < 0.0 && !dms.zero) ? "-" + dms.text : dms.text;
}

namespace {
std::string withHemisphere(double rad, int secondDecimals, char positive, char negative) {
    double deg = radToDeg(rad);
    if (!std::isfinite(deg)) return nonFinite(deg);
    DmsText dms = dmsMagnitude(std::fabs(deg), clampDecimals(secondDecimals));
    return dms.text + ((deg < 0.0 && !dms.zero) ? negative : positive);
}
}  // namespace

std::string formatLatitude(double rad, int secondDecimals) { return withHemisphere(rad, secondDecimals, 'N', 'S'); }

std::string formatLongitude(double rad, int secondDecimals) { return withHemisphere(rad, secondDecimals, 'E', 'W'); }

}  // namespace nf::units
