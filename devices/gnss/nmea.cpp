#include "devices/gnss/nmea.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "core/csv_fields.h"
#include "core/strict_number.h"

namespace nf::gnss {

namespace {

// Fields between the sentence's address and its '*': "$GPGGA,a,b*HH" gives {"GPGGA", "a", "b"}.
std::vector<std::string_view> fieldsOf(std::string_view line) {
    line.remove_prefix(1);  // '$'
    return splitCsvFields(line.substr(0, line.find('*')));
}

bool allDigits(std::string_view s) {
    for (char c : s)
        if (c < '0' || c > '9') return false;
    return !s.empty();
}

int twoDigits(std::string_view s) { return (s[0] - '0') * 10 + (s[1] - '0'); }

std::optional<int> parseUtcTime(std::string_view s) {
    // hhmmss with an optional fraction of the second
    if (s.size() < 6 || !allDigits(s.substr(0, 6))) return std::nullopt;
    const int h = twoDigits(s.substr(0, 2)), m = twoDigits(s.substr(2, 2)), sec = twoDigits(s.substr(4, 2));
    if (h > 23 || m > 59 || sec > 60) return std::nullopt;
    int ms = 0;
    if (s.size() > 6) {
        if (s[6] != '.' || !allDigits(s.substr(7))) return std::nullopt;
        // Milliseconds from the first three decimals (receivers write two, some three).
        for (std::size_t i = 7, scale = 100; i < s.size() && scale > 0; ++i, scale /= 10)
            ms += (s[i] - '0') * static_cast<int>(scale);
    }
    return ((h * 60 + m) * 60 + sec) * 1000 + ms;
}

bool hex(char c, int& v) {
    if (c >= '0' && c <= '9') v = c - '0';
    else if (c >= 'A' && c <= 'F') v = c - 'A' + 10;
    else if (c >= 'a' && c <= 'f') v = c - 'a' + 10;
    else return false;
    return true;
}

// NMEA writes angles as degrees and minutes run together: ddmm.mmmmmm / dddmm.mmmmmm.
std::string degreesMinutes(double deg, int degreeDigits) {
    const double a = std::fabs(deg);
    int d = static_cast<int>(a);
    double minutes = (a - d) * 60.0;
    // 6 decimals of a minute (0.2 mm); round first so that 59.9999999 never prints as 60.
    minutes = std::round(minutes * 1e6) / 1e6;
    if (minutes >= 60.0) {
        minutes -= 60.0;
        ++d;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%0*d%09.6f", degreeDigits, d, minutes);
    return buf;
}

std::string utcText(double secondsOfDay) {
    const auto centis = static_cast<unsigned long>(std::lround(std::fmod(std::fabs(secondsOfDay), 86400.0) * 100.0));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%02lu%02lu%02lu.%02lu", centis / 360000 % 24, centis / 6000 % 60, centis / 100 % 60,
                  centis % 100);
    return buf;
}

}  // namespace

bool isFix(FixQuality q) { return static_cast<int>(q) >= 1 && static_cast<int>(q) <= 5; }

std::string_view fixQualityName(FixQuality q) {
    static constexpr std::array<std::string_view, 9> names{"no fix",    "GPS",       "DGPS",   "PPS",       "RTK fixed",
                                                           "RTK float", "estimated", "manual", "simulation"};
    const int i = static_cast<int>(q);
    return i >= 0 && i < static_cast<int>(names.size()) ? names[static_cast<std::size_t>(i)] : "unknown";
}

std::uint8_t checksumOf(std::string_view body) {
    std::uint8_t sum = 0;
    for (char c : body) sum ^= static_cast<std::uint8_t>(c);
    return sum;
}

std::string withChecksum(std::string_view body) {
    char tail[8];
    std::snprintf(tail, sizeof tail, "*%02X", checksumOf(body));
    std::string sentence(1, '$');
    sentence.append(body).append(tail);
    return sentence;
}

SentenceError checkSentence(std::string_view line) {
    if (line.size() < 7 || line.front() != '$') return SentenceError::NotASentence;
    for (char c : line)
        if (c < 0x20 || c > 0x7e) return SentenceError::NotPrintable;
    const std::size_t star = line.rfind('*');
    if (star == std::string_view::npos || star + 3 != line.size()) return SentenceError::NoChecksum;
    int hi = 0, lo = 0;
    if (!hex(line[star + 1], hi) || !hex(line[star + 2], lo)) return SentenceError::NoChecksum;
    if (checksumOf(line.substr(1, star - 1)) != hi * 16 + lo) return SentenceError::BadChecksum;
    return SentenceError::None;
}

std::string_view sentenceErrorText(SentenceError e) {
    switch (e) {
    case SentenceError::None: return "valid";
    case SentenceError::NotASentence: return "not an NMEA sentence";
    case SentenceError::NoChecksum: return "no checksum";
    case SentenceError::BadChecksum: return "bad checksum";
    case SentenceError::NotPrintable: return "non-printable bytes";
    }
    return "invalid";
}

std::string_view sentenceType(std::string_view line) {
    if (line.size() < 6 || line.front() != '$') return {};
    return line.substr(3, 3);
}

std::optional<GgaFields> parseGga(std::string_view line, std::string* error) {
    auto fail = [error](std::string message) -> std::optional<GgaFields> {
        if (error) *error = std::move(message);
        return std::nullopt;
    };
    if (sentenceType(line) != "GGA") return fail("not a GGA sentence");
    const std::vector<std::string_view> f = fieldsOf(line);
    if (f.size() < 10) return fail("GGA with " + std::to_string(f.size() - 1) + " fields, at least 9 expected");
    GgaFields g;
    if (!f[1].empty()) {
        g.utcMillisecond = parseUtcTime(f[1]);
        if (!g.utcMillisecond) return fail("GGA time '" + std::string(f[1]) + "' is not hhmmss.ss");
    }
    if (!f[6].empty()) {
        if (f[6].size() != 1 || f[6][0] < '0' || f[6][0] > '8')
            return fail("GGA fix quality '" + std::string(f[6]) + "' is not 0 to 8");
        g.quality = static_cast<FixQuality>(f[6][0] - '0');
    }
    if (!f[7].empty()) {
        if (!allDigits(f[7]) || f[7].size() > 2)
            return fail("GGA satellites '" + std::string(f[7]) + "' is not 0 to 99");
        g.satellites = static_cast<int>(parseFiniteNumber(f[7]).value_or(-1));
    }
    auto number = [&](std::size_t i, const char* what, std::optional<double>& out) {
        if (i >= f.size() || f[i].empty()) return true;
        out = parseFiniteNumber(f[i]);
        if (!out) {
            if (error) *error = std::string("GGA ") + what + " '" + std::string(f[i]) + "' is not a number";
            return false;
        }
        return true;
    };
    if (!number(8, "HDOP", g.hdop) || !number(11, "geoid separation", g.geoidSeparation_m) ||
        !number(13, "differential age", g.differentialAge_s))
        return std::nullopt;
    if (isFix(g.quality) && (f[2].empty() || f[3].empty() || f[4].empty() || f[5].empty()))
        return fail("GGA reports a fix without a position");
    return g;
}

SentenceFramer::SentenceFramer(SentenceHandler onSentence, ProblemHandler onProblem)
    : onSentence_(std::move(onSentence)), onProblem_(std::move(onProblem)) {}

void SentenceFramer::discardCurrent(Problem problem) {
    onProblem_(problem, line_.size());
    line_.clear();
}

void SentenceFramer::reset() {
    line_.clear();
    skipping_ = false;
    garbage_ = 0;
}

void SentenceFramer::feed(std::string_view bytes) {
    for (char c : bytes) {
        if (c == '$') {
            if (!line_.empty()) discardCurrent(Problem::Garbage);  // a sentence cut short
            if (garbage_ > 0) onProblem_(Problem::Garbage, std::exchange(garbage_, 0));
            skipping_ = false;
            line_.push_back(c);
        } else if (c == '\n') {
            if (!line_.empty() && line_.back() == '\r') line_.pop_back();
            if (!line_.empty()) onSentence_(line_);
            line_.clear();
            if (garbage_ > 0) onProblem_(Problem::Garbage, std::exchange(garbage_, 0));
            skipping_ = false;
        } else if (skipping_) {
            continue;
        } else if (line_.empty()) {
            if (c != '\r') ++garbage_;
        } else {
            line_.push_back(c);
            // One more than the limit: the '\r' of a sentence exactly at the limit.
            if (line_.size() > kMaxSentenceChars + 1) {
                discardCurrent(Problem::Overlong);
                skipping_ = true;
            }
        }
    }
}

std::string formatGga(const ReceiverReport& r) {
    const bool fix = isFix(r.quality);
    char body[160];
    if (fix) {
        char geoid[24] = "";
        if (r.geoidSeparation_m) std::snprintf(geoid, sizeof geoid, "%.1f", *r.geoidSeparation_m);
        std::snprintf(body, sizeof body, "GPGGA,%s,%s,%c,%s,%c,%d,%02d,%.1f,%.3f,M,%s,M,,",
                      utcText(r.secondsOfDay).c_str(), degreesMinutes(r.latitude_deg, 2).c_str(),
                      r.latitude_deg < 0 ? 'S' : 'N', degreesMinutes(r.longitude_deg, 3).c_str(),
                      r.longitude_deg < 0 ? 'W' : 'E', static_cast<int>(r.quality), r.satellites, r.hdop, r.mslHeight_m,
                      geoid);
    } else {
        std::snprintf(body, sizeof body, "GPGGA,%s,,,,,0,%02d,,,M,,M,,", utcText(r.secondsOfDay).c_str(), r.satellites);
    }
    return withChecksum(body);
}

std::string formatRmc(const ReceiverReport& r) {
    const bool fix = isFix(r.quality);
    char date[8];
    std::snprintf(date, sizeof date, "%02d%02d%02d", r.day, r.month, r.year % 100);
    char body[160];
    if (fix)
        std::snprintf(body, sizeof body, "GPRMC,%s,A,%s,%c,%s,%c,0.0,0.0,%s,,,A", utcText(r.secondsOfDay).c_str(),
                      degreesMinutes(r.latitude_deg, 2).c_str(), r.latitude_deg < 0 ? 'S' : 'N',
                      degreesMinutes(r.longitude_deg, 3).c_str(), r.longitude_deg < 0 ? 'W' : 'E', date);
    else std::snprintf(body, sizeof body, "GPRMC,%s,V,,,,,,,%s,,,N", utcText(r.secondsOfDay).c_str(), date);
    return withChecksum(body);
}

}  // namespace nf::gnss
