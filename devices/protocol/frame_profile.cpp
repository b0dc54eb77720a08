#include "devices/protocol/frame_profile.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>

#include "core/json_document.h"
#include "core/printable_excerpt.h"

namespace nf::protocol {
namespace {

using Json = nlohmann::json;

constexpr std::array<std::string_view, kFieldQuantities> kQuantityNames = {
    "sequence",      "time",  "gyro_count",  "gyro_increment", "encoder_count",
    "encoder_angle", "flags", "temperature", "tilt_x",         "tilt_y"};
constexpr std::array<std::string_view, 10> kTypeNames = {"u8",  "u16", "u32", "u64",     "i8",
                                                         "i16", "i32", "i64", "float32", "float64"};
constexpr std::array<std::string_view, 4> kFlagNames = {"index", "gyro_fault", "encoder_fault", "over_temperature"};

bool isCounter(FieldQuantity q) {
    return q == FieldQuantity::Sequence || q == FieldQuantity::Time || q == FieldQuantity::GyroCount ||
           q == FieldQuantity::GyroIncrement || q == FieldQuantity::EncoderCount || q == FieldQuantity::Flags;
}

// Thrown inside the parser only, caught at its top: the message is the whole result.
struct ProfileError {
    std::string message;
};

[[noreturn]] void fail(const std::string& where, const std::string& problem) {
    throw ProfileError{where.empty() ? problem : where + ": " + problem};
}

std::string shown(const Json& j) {
    return printableExcerpt(j.dump(-1, ' ', false, Json::error_handler_t::replace), 40);
}

void onlyKeys(const Json& obj, const std::string& where, std::initializer_list<std::string_view> keys) {
    for (auto it = obj.begin(); it != obj.end(); ++it)
        if (std::find(keys.begin(), keys.end(), it.key()) == keys.end())
            fail(where, "unknown key \"" + printableExcerpt(it.key(), 40) + "\"");
}

const Json* member(const Json& obj, const char* key) {
    const auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
}

const Json& required(const Json& obj, const std::string& where, const char* key) {
    const Json* j = member(obj, key);
    if (!j) fail(where, std::string("missing \"") + key + "\"");
    return *j;
}

std::string join(const std::string& where, const char* key) { return where.empty() ? key : where + "." + key; }

const Json& object(const Json& j, const std::string& where) {
    if (!j.is_object()) fail(where, "expected an object, found " + shown(j));
    return j;
}

std::string text(const Json& j, const std::string& where) {
    if (!j.is_string()) fail(where, "expected a string, found " + shown(j));
    return j.get<std::string>();
}

double number(const Json& j, const std::string& where) {
    if (!j.is_number() || !std::isfinite(j.get<double>())) fail(where, "expected a finite number, found " + shown(j));
    return j.get<double>();
}

std::int64_t integer(const Json& j, const std::string& where, std::int64_t lo, std::int64_t hi) {
    if (!j.is_number_integer() || (j.is_number_unsigned() && j.get<std::uint64_t>() > std::uint64_t{1} << 62))
        fail(where, "expected an integer, found " + shown(j));
    const auto v = j.get<std::int64_t>();
    if (v < lo || v > hi)
        fail(where, std::to_string(v) + " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
    return v;
}

bool boolean(const Json& j, const std::string& where) {
    if (!j.is_boolean()) fail(where, "expected true or false, found " + shown(j));
    return j.get<bool>();
}

// A CRC constant: a number, or a "0x..." string as the catalogues write them.
std::uint32_t crcConstant(const Json& j, const std::string& where) {
    if (j.is_string()) {
        const std::string s = j.get<std::string>();
        char* end = nullptr;
        const unsigned long long v = std::strtoull(s.c_str(), &end, 0);
        if (s.empty() || *end != '\0' || v > 0xFFFFFFFFull) fail(where, "not a 32-bit number: " + shown(j));
        return static_cast<std::uint32_t>(v);
    }
    return static_cast<std::uint32_t>(integer(j, where, 0, 0xFFFFFFFFll));
}

FieldType fieldType(const Json& j, const std::string& where) {
    const std::string name = text(j, where);
    for (std::size_t i = 0; i < kTypeNames.size(); ++i)
        if (name == kTypeNames[i]) return static_cast<FieldType>(i);
    fail(where, "unknown type \"" + printableExcerpt(name, 40) + "\" (u8 u16 u32 u64 i8 i16 i32 i64 float32 float64)");
}

ByteOrder byteOrder(const Json* j, const std::string& where) {
    if (!j) return ByteOrder::Little;
    const std::string s = text(*j, where);
    if (s == "little") return ByteOrder::Little;
    if (s == "big") return ByteOrder::Big;
    fail(where, "byte order must be \"little\" or \"big\", not " + shown(*j));
}

std::vector<std::uint8_t> hexBytes(const Json& j, const std::string& where) {
    const std::string s = text(j, where);
    std::vector<std::uint8_t> out;
    std::string digits;
    for (const char c : s) {
        if (c == ' ') continue;
        if (!std::isxdigit(static_cast<unsigned char>(c)))
            fail(where, "expected hex bytes like \"A5 5A\", found " + shown(j));
        digits += c;
    }
    if (digits.empty() || digits.size() % 2) fail(where, "expected hex bytes like \"A5 5A\", found " + shown(j));
    for (std::size_t i = 0; i < digits.size(); i += 2)
        out.push_back(static_cast<std::uint8_t>(std::strtoul(digits.substr(i, 2).c_str(), nullptr, 16)));
    return out;
}

std::string range(std::size_t from, std::size_t to) { return std::to_string(from) + ".." + std::to_string(to - 1); }

// A stretch of the frame someone claims: fields, sync, length field, checksum value.
struct Claim {
    std::string what;
    std::size_t from, to;
};

class Parser {
public:
    FrameProfile run(const Json& doc) {
        object(doc, "");
        onlyKeys(doc, "",
                 {"format", "version", "name", "description", "form", "framing", "line", "checksum", "fields", "board",
                  "flag_bits", "commands"});
        if (text(required(doc, "", "format"), "format") != kFrameProfileFormat)
            fail("format", "expected \"" + std::string(kFrameProfileFormat) + "\"");
        if (integer(required(doc, "", "version"), "version", 0, 1000) != kFrameProfileVersion)
            fail("version", "this program reads version 1 profiles only");
        p_.name = text(required(doc, "", "name"), "name");
        if (p_.name.empty()) fail("name", "must not be empty");
        if (const Json* d = member(doc, "description")) p_.description = text(*d, "description");
        const std::string form = member(doc, "form") ? text(doc["form"], "form") : "binary";
        if (form == "line") p_.form = FrameForm::Line;
        else if (form != "binary") fail("form", "must be \"binary\" or \"line\", not " + shown(doc["form"]));

        if (p_.form == FrameForm::Binary) {
            if (member(doc, "line")) fail("line", "only for \"form\": \"line\"");
            framing(object(required(doc, "", "framing"), "framing"));
            checksum(object(required(doc, "", "checksum"), "checksum"));
        } else {
            if (member(doc, "framing") || member(doc, "checksum"))
                fail(member(doc, "framing") ? "framing" : "checksum", "only for \"form\": \"binary\"");
            line(object(required(doc, "", "line"), "line"));
        }
        board(object(required(doc, "", "board"), "board"));
        fields(required(doc, "", "fields"));
        if (const Json* f = member(doc, "flag_bits")) flagBits(object(*f, "flag_bits"));
        if (const Json* c = member(doc, "commands")) commands(object(*c, "commands"));
        return std::move(p_);
    }

private:
    void framing(const Json& j) {
        onlyKeys(j, "framing", {"sync", "length", "length_field", "min_length", "max_length"});
        p_.sync = hexBytes(required(j, "framing", "sync"), "framing.sync");
        if (p_.sync.size() > 16) fail("framing.sync", "at most 16 bytes");
        claims_.push_back({"the sync bytes", 0, p_.sync.size()});
        const Json* len = member(j, "length");
        const Json* field = member(j, "length_field");
        if (len && field) fail("framing", "give \"length\" or \"length_field\", not both");
        if (!len && !field) fail("framing", "missing \"length\" (or \"length_field\")");
        if (len) {
            p_.length = static_cast<std::size_t>(integer(*len, "framing.length", 1, kMaxProfileFrameBytes));
            p_.minLength = p_.maxLength = p_.length;
            if (member(j, "min_length") || member(j, "max_length"))
                fail("framing", "min_length and max_length go with a length_field");
        } else {
            const std::string w = "framing.length_field";
            object(*field, w);
            onlyKeys(*field, w, {"offset", "type", "order", "adjust"});
            p_.hasLengthField = true;
            FrameLengthField& f = p_.lengthField;
            f.offset = static_cast<std::size_t>(integer(required(*field, w, "offset"), w + ".offset", 0, 1023));
            f.type = fieldType(required(*field, w, "type"), w + ".type");
            if (isFloatType(f.type) || isSignedType(f.type) || fieldTypeBytes(f.type) > 2)
                fail(w + ".type", "a length is u8 or u16");
            f.order = byteOrder(member(*field, "order"), w + ".order");
            if (const Json* a = member(*field, "adjust")) f.adjust = integer(*a, w + ".adjust", -1024, 1024);
            p_.minLength = static_cast<std::size_t>(
                integer(required(j, "framing", "min_length"), "framing.min_length", 1, kMaxProfileFrameBytes));
            p_.maxLength = static_cast<std::size_t>(
                integer(required(j, "framing", "max_length"), "framing.max_length", 1, kMaxProfileFrameBytes));
            if (p_.minLength > p_.maxLength) fail("framing", "min_length exceeds max_length");
            inFrame(w, f.offset, fieldTypeBytes(f.type));
            claim("the length field", f.offset, fieldTypeBytes(f.type), w);
        }
        if (p_.sync.size() > p_.minLength) fail("framing.sync", "longer than the frame");
    }

    void checksum(const Json& j) {
        onlyKeys(j, "checksum",
                 {"algorithm", "width", "poly", "init", "refin", "refout", "xorout", "from", "to", "at", "order"});
        const std::string algorithm = text(required(j, "checksum", "algorithm"), "checksum.algorithm");
        p_.checksumName = algorithm;
        if (algorithm == "none") {
            p_.checksum = FrameChecksum::none();
            return;
        }
        if (algorithm == "XOR-8" || algorithm == "xor-8") {
            p_.checksum = FrameChecksum::xor8();
        } else if (algorithm == "SUM-8" || algorithm == "sum-8") {
            p_.checksum = FrameChecksum::sum8();
        } else if (algorithm == "custom") {
            CrcParameters c;
            c.width = static_cast<unsigned>(integer(required(j, "checksum", "width"), "checksum.width", 0, 64));
            c.poly = crcConstant(required(j, "checksum", "poly"), "checksum.poly");
            c.init = crcConstant(required(j, "checksum", "init"), "checksum.init");
            c.refin = boolean(required(j, "checksum", "refin"), "checksum.refin");
            c.refout = boolean(required(j, "checksum", "refout"), "checksum.refout");
            c.xorout = crcConstant(required(j, "checksum", "xorout"), "checksum.xorout");
            if (std::string e = validateCrcParameters(c); !e.empty()) fail("checksum", e);
            p_.checksum = FrameChecksum::crc(c);
        } else if (const auto preset = crcPreset(algorithm)) {
            p_.checksum = FrameChecksum::crc(*preset);
        } else {
            fail("checksum.algorithm", "unknown algorithm " + shown(j["algorithm"]) +
                                           " (CRC-16/CCITT-FALSE, CRC-16/MODBUS, CRC-16/XMODEM, CRC-32, XOR-8, SUM-8, "
                                           "custom, none)");
        }
        if (algorithm != "custom")
            for (const char* k : {"width", "poly", "init", "refin", "refout", "xorout"})
                if (member(j, k)) fail(join("checksum", k), "only with \"algorithm\": \"custom\"");
        const auto pos = [&](const char* key) {
            return integer(required(j, "checksum", key), join("checksum", key), -1024, 1024);
        };
        p_.checksumFrom = pos("from");
        p_.checksumTo = pos("to");
        p_.checksumAt = member(j, "at") ? pos("at") : p_.checksumTo;
        p_.checksumOrder = byteOrder(member(j, "order"), "checksum.order");
        // A position is checked at both ends of the length range: it must lie in every frame.
        for (const std::size_t length : {p_.minLength, p_.maxLength}) {
            const auto at = [&](std::int64_t v) { return v < 0 ? static_cast<std::int64_t>(length) + v : v; };
            const std::int64_t from = at(p_.checksumFrom), to = at(p_.checksumTo), value = at(p_.checksumAt);
            const auto n = static_cast<std::int64_t>(length);
            if (from < 0 || to > n || from >= to)
                fail("checksum", "range from " + std::to_string(p_.checksumFrom) + " to " +
                                     std::to_string(p_.checksumTo) + " is outside the " + std::to_string(length) +
                                     "-byte frame");
            const auto bytes = static_cast<std::int64_t>(p_.checksum.valueBytes());
            if (value < 0 || value + bytes > n)
                fail("checksum.at", "the " + std::to_string(bytes) + "-byte value at " + std::to_string(p_.checksumAt) +
                                        " is outside the " + std::to_string(length) + "-byte frame");
            if (value < to && value + bytes > from) fail("checksum.at", "the value lies inside the range it checks");
        }
        if (!p_.hasLengthField || p_.checksumAt >= 0)
            claim("the checksum",
                  static_cast<std::size_t>(p_.checksumAt < 0 ? static_cast<std::int64_t>(p_.length) + p_.checksumAt
                                                             : p_.checksumAt),
                  p_.checksum.valueBytes(), "checksum.at");
    }

    void line(const Json& j) {
        onlyKeys(j, "line", {"prefix", "separator", "columns"});
        if (const Json* pre = member(j, "prefix")) p_.prefix = text(*pre, "line.prefix");
        if (const Json* sep = member(j, "separator")) {
            const std::string s = text(*sep, "line.separator");
            if (s.size() != 1 || s == "\n" || s == "\r")
                fail("line.separator", "must be one character, found " + shown(*sep));
            p_.separator = s[0];
        }
        p_.columns = static_cast<std::size_t>(integer(required(j, "line", "columns"), "line.columns", 1, 64));
        if (p_.prefix.size() > 32) fail("line.prefix", "at most 32 characters");
    }

    void board(const Json& j) {
        onlyKeys(j, "board", {"counts_per_turn", "scale_factor_arcsec_per_pulse", "sample_rate_hz"});
        p_.countsPerTurn = static_cast<std::uint32_t>(
            integer(required(j, "board", "counts_per_turn"), "board.counts_per_turn", 1, 0xFFFFFFFFll));
        p_.scaleFactorArcsecPerPulse =
            number(required(j, "board", "scale_factor_arcsec_per_pulse"), "board.scale_factor_arcsec_per_pulse");
        if (!(p_.scaleFactorArcsecPerPulse > 0)) fail("board.scale_factor_arcsec_per_pulse", "must be positive");
        p_.sampleRateHz = number(required(j, "board", "sample_rate_hz"), "board.sample_rate_hz");
        if (!(p_.sampleRateHz >= 1 && p_.sampleRateHz <= 20000)) fail("board.sample_rate_hz", "must be 1 to 20000 Hz");
    }

    void fields(const Json& j) {
        if (!j.is_array() || j.empty()) fail("fields", "expected a non-empty array of fields");
        std::array<bool, kFieldQuantities> seen{};
        for (std::size_t i = 0; i < j.size(); ++i) {
            std::string w = "fields[" + std::to_string(i) + "]";
            object(j[i], w);
            const std::string name = text(required(j[i], w, "name"), w + ".name");
            const auto q = std::find(kQuantityNames.begin(), kQuantityNames.end(), name);
            if (q == kQuantityNames.end())
                fail(w, "unknown field name \"" + printableExcerpt(name, 40) +
                            "\" (sequence, time, gyro_count, gyro_increment, encoder_count, encoder_angle, flags, "
                            "temperature, tilt_x, tilt_y)");
            w += " \"" + name + "\"";
            FrameField f;
            f.quantity = static_cast<FieldQuantity>(q - kQuantityNames.begin());
            if (seen[static_cast<std::size_t>(f.quantity)]) fail(w, "given twice");
            seen[static_cast<std::size_t>(f.quantity)] = true;
            field(j[i], w, f);
            p_.fields.push_back(f);
        }
        const auto has = [&](FieldQuantity q) { return seen[static_cast<std::size_t>(q)]; };
        if (!has(FieldQuantity::Sequence)) fail("fields", "missing mandatory field \"sequence\"");
        if (has(FieldQuantity::GyroCount) == has(FieldQuantity::GyroIncrement))
            fail("fields", has(FieldQuantity::GyroCount)
                               ? "give \"gyro_count\" or \"gyro_increment\", not both"
                               : "missing mandatory field \"gyro_count\" (or \"gyro_increment\")");
        if (has(FieldQuantity::EncoderCount) == has(FieldQuantity::EncoderAngle))
            fail("fields", has(FieldQuantity::EncoderCount)
                               ? "give \"encoder_count\" or \"encoder_angle\", not both"
                               : "missing mandatory field \"encoder_count\" (or \"encoder_angle\")");
        std::sort(p_.fields.begin(), p_.fields.end(),
                  [](const FrameField& a, const FrameField& b) { return a.offset < b.offset; });
    }

    void field(const Json& j, const std::string& w, FrameField& f) {
        const bool binary = p_.form == FrameForm::Binary;
        if (binary) onlyKeys(j, w, {"name", "offset", "type", "order", "scale", "add", "bits"});
        else onlyKeys(j, w, {"name", "column", "type", "scale", "add", "bits"});
        f.type = fieldType(required(j, w, "type"), w + ".type");
        const bool counter = isCounter(f.quantity);
        if (counter && isFloatType(f.type))
            fail(w + ".type", "a counter is an integer type, not " + std::string(fieldTypeName(f.type)));
        if (f.quantity == FieldQuantity::Flags && fieldTypeBytes(f.type) > 2) fail(w + ".type", "flags are u8 or u16");
        if (const Json* s = member(j, "scale")) f.scale = number(*s, w + ".scale");
        if (const Json* a = member(j, "add")) f.add = number(*a, w + ".add");
        if (f.scale == 0) fail(w + ".scale", "must not be zero");
        const bool timeScaled = f.quantity == FieldQuantity::Time;
        if (counter && !timeScaled && (member(j, "scale") || member(j, "add")))
            fail(w, "a counter takes no scale or add");
        if (timeScaled && (member(j, "add") || !(f.scale > 0)))
            fail(w, "time takes a positive scale (seconds per count) and no add");
        const unsigned typeBits = static_cast<unsigned>(8 * fieldTypeBytes(f.type));
        f.bits = typeBits;
        if (const Json* b = member(j, "bits")) {
            if (!counter || f.quantity == FieldQuantity::Flags) fail(w + ".bits", "only counters wrap at a width");
            f.bits = static_cast<unsigned>(integer(*b, w + ".bits", 2, typeBits));
        }
        if (f.quantity == FieldQuantity::Time && !member(j, "scale")) fail(w, "missing \"scale\" (seconds per count)");
        if (binary) {
            f.order = byteOrder(member(j, "order"), w + ".order");
            f.offset = static_cast<std::size_t>(integer(required(j, w, "offset"), w + ".offset", 0, 1023));
            inFrame(w, f.offset, fieldTypeBytes(f.type));
            claim("\"" + std::string(quantityName(f.quantity)) + "\"", f.offset, fieldTypeBytes(f.type), w);
        } else {
            f.offset = static_cast<std::size_t>(integer(required(j, w, "column"), w + ".column", 0, 63));
            if (f.offset >= p_.columns)
                fail(w + ".column", "column " + std::to_string(f.offset) + " is beyond the line's " +
                                        std::to_string(p_.columns) + " columns");
            for (const FrameField& other : p_.fields)
                if (other.offset == f.offset)
                    fail(w + ".column", "column " + std::to_string(f.offset) + " is also \"" +
                                            std::string(quantityName(other.quantity)) + "\"");
        }
    }

    void flagBits(const Json& j) {
        const FrameField* flags = nullptr;
        for (const FrameField& f : p_.fields)
            if (f.quantity == FieldQuantity::Flags) flags = &f;
        if (!flags) fail("flag_bits", "there is no \"flags\" field");
        onlyKeys(j, "flag_bits", {"index", "gyro_fault", "encoder_fault", "over_temperature"});
        p_.flagBits = {-1, -1, -1, -1};
        const auto width = static_cast<std::int64_t>(8 * fieldTypeBytes(flags->type));
        for (std::size_t i = 0; i < kFlagNames.size(); ++i)
            if (const Json* b = member(j, std::string(kFlagNames[i]).c_str()))
                p_.flagBits[i] = static_cast<int>(integer(*b, "flag_bits." + std::string(kFlagNames[i]), 0, width - 1));
    }

    void commands(const Json& j) {
        onlyKeys(j, "commands", {"start", "stop"});
        if (const Json* s = member(j, "start")) p_.startCommand = text(*s, "commands.start");
        if (const Json* s = member(j, "stop")) p_.stopCommand = text(*s, "commands.stop");
        for (const std::string* c : {&p_.startCommand, &p_.stopCommand})
            if (c->size() > kMaxProfileLineBytes || c->find('\n') != std::string::npos)
                fail("commands", "a command is one line of at most 256 bytes");
    }

    void inFrame(const std::string& w, std::size_t offset, std::size_t bytes) {
        if (offset + bytes > p_.minLength)
            fail(w + ".offset", "bytes " + range(offset, offset + bytes) + " are beyond the " +
                                    std::to_string(p_.minLength) + "-byte frame");
    }

    void claim(const std::string& what, std::size_t offset, std::size_t bytes, const std::string& w) {
        for (const Claim& c : claims_)
            if (offset < c.to && offset + bytes > c.from)
                fail(w, "bytes " + range(offset, offset + bytes) + " overlap " + c.what + " (bytes " +
                            range(c.from, c.to) + ")");
        claims_.push_back({what, offset, offset + bytes});
    }

    FrameProfile p_;
    std::vector<Claim> claims_;
};

constexpr std::string_view kBuiltinJson = R"({
  "format": "northfinder-frame-profile",
  "version": 1,
  "name": "built-in",
  "description": "The sample frame of docs/protocol.md section 1.1",
  "framing": {"sync": "A5 5A 01 01 1C 00", "length": 36},
  "checksum": {"algorithm": "CRC-16/CCITT-FALSE", "from": 2, "to": 34, "at": 34, "order": "little"},
  "fields": [
    {"name": "sequence", "offset": 6, "type": "u32"},
    {"name": "time", "offset": 10, "type": "u32", "scale": 1e-6},
    {"name": "gyro_count", "offset": 14, "type": "u32"},
    {"name": "encoder_count", "offset": 18, "type": "u32"},
    {"name": "flags", "offset": 22, "type": "u16"},
    {"name": "temperature", "offset": 24, "type": "i16", "scale": 0.01},
    {"name": "tilt_x", "offset": 26, "type": "i32", "scale": 1e-9},
    {"name": "tilt_y", "offset": 30, "type": "i32", "scale": 1e-9}
  ],
  "board": {"counts_per_turn": 16777216, "scale_factor_arcsec_per_pulse": 0.466, "sample_rate_hz": 1000}
}
)";

}  // namespace

std::string_view quantityName(FieldQuantity q) { return kQuantityNames[static_cast<std::size_t>(q)]; }
std::string_view fieldTypeName(FieldType t) { return kTypeNames[static_cast<std::size_t>(t)]; }

std::size_t fieldTypeBytes(FieldType t) {
    switch (t) {
    case FieldType::U8:
    case FieldType::I8: return 1;
    case FieldType::U16:
    case FieldType::I16: return 2;
    case FieldType::U32:
    case FieldType::I32:
    case FieldType::F32: return 4;
    case FieldType::U64:
    case FieldType::I64:
    case FieldType::F64: return 8;
    }
    return 0;
}

const FrameField* FrameProfile::field(FieldQuantity q) const {
    for (const FrameField& f : fields)
        if (f.quantity == q) return &f;
    return nullptr;
}

std::size_t FrameProfile::maxFrameBytes() const { return form == FrameForm::Binary ? maxLength : kMaxProfileLineBytes; }

std::string parseFrameProfile(const std::string& json, FrameProfile& out) {
    Json doc;
    if (std::string e = parseJsonDocument(json, doc); !e.empty()) return e;
    try {
        out = Parser().run(doc);
    } catch (const ProfileError& e) {
        return e.message;
    }
    return {};
}

std::string_view builtinFrameProfileJson() { return kBuiltinJson; }

const FrameProfile& builtinFrameProfile() {
    static const FrameProfile profile = [] {
        FrameProfile p;
        const std::string e = parseFrameProfile(std::string(kBuiltinJson), p);
        if (!e.empty()) std::abort();  // the text above is wrong: the tests say so first
        return p;
    }();
    return profile;
}

}  // namespace nf::protocol
