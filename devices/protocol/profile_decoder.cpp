#include "devices/protocol/profile_decoder.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <numbers>

#include "core/little_endian.h"

namespace nf::protocol {
namespace {

constexpr std::size_t index(FieldQuantity q) { return static_cast<std::size_t>(q); }

constexpr std::uint64_t loadLe(const std::uint8_t* p, std::size_t bytes) {
    std::uint64_t v = 0;
    for (std::size_t i = bytes; i-- > 0;) v = v << 8 | p[i];
    return v;
}

// Byte swaps of the little-endian loads (one instruction each) for the usual widths.
constexpr std::uint64_t loadBe(const std::uint8_t* p, std::size_t bytes) {
    switch (bytes) {
    case 1: return p[0];
    case 2: return __builtin_bswap16(loadLe16(p));
    case 4: return __builtin_bswap32(loadLe32(p));
    case 8: return __builtin_bswap64(loadLe64(p));
    default: {
        std::uint64_t v = 0;
        for (std::size_t i = 0; i < bytes; ++i) v = v << 8 | p[i];
        return v;
    }
    }
}

}  // namespace

// In a little-endian window the field's last byte is the most significant: shifting up drops
// the bytes after the field, shifting down those before it. A byte-swapped window holds the
// frame's bytes in reading order, so the same two shifts leave a big-endian field.
void ProfileFrameDecoder::loadFields(const std::uint8_t* frame, Raw& raw) const {
    for (std::size_t i = 0; i < littleSteps_; ++i) {
        const PlanStep& s = littlePlan_[i];
        raw[s.quantity] = loadLe64(frame + s.window) << s.up >> s.down;
    }
    for (std::size_t i = 0; i < bigSteps_; ++i) {
        const PlanStep& s = bigPlan_[i];
        raw[s.quantity] = __builtin_bswap64(loadLe64(frame + s.window)) << s.up >> s.down;
    }
}

namespace {

std::int64_t signExtend(std::uint64_t v, unsigned bits) {
    if (bits >= 64) return static_cast<std::int64_t>(v);
    const std::uint64_t sign = std::uint64_t{1} << (bits - 1);
    v &= (sign << 1) - 1;
    return static_cast<std::int64_t>((v ^ sign) - sign);
}

// Whole-number factors (microseconds per count of 1, 10, 1000 ...) stay in integer arithmetic,
// so a microsecond clock comes out exactly.
std::uint64_t integerFactor(double f) {
    return f >= 1 && f < 4294967296.0 && std::floor(f) == f ? static_cast<std::uint64_t>(f) : 0;
}

}  // namespace

void ProfileFrameDecoder::Counter::setWidth(unsigned bits) {
    mask = bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
    sign = std::uint64_t{1} << (std::min(bits, 64u) - 1);
}

// The step since the last frame, sign-extended from the board's width: a full-width counter
// (sign at bit 63) simply follows its raw value.
std::uint64_t ProfileFrameDecoder::Counter::step(std::uint64_t raw) {
    if (!have) {
        value = raw;
        have = true;
    } else {
        const std::uint64_t d = (raw - lastRaw) & mask;
        value += (d ^ sign) - sign;
    }
    lastRaw = raw;
    return value;
}

ProfileFrameDecoder::ProfileFrameDecoder(FrameProfile profile) : profile_(std::move(profile)) {
    const bool line = profile_.form == FrameForm::Line;
    for (const FrameField& f : profile_.fields) {
        Compiled& c = fields_[index(f.quantity)];
        c.present = true;
        c.offset = static_cast<std::uint16_t>(f.offset);
        c.bytes = static_cast<std::uint8_t>(line ? 8 : fieldTypeBytes(f.type));
        if (!line) {
            // Frames shorter than 8 bytes are read from an 8-byte copy (acceptFrame).
            const std::size_t readable = std::max<std::size_t>(profile_.minLength, 8);
            const std::size_t window = std::min<std::size_t>(f.offset, readable - 8);
            const std::size_t before = f.offset - window, after = 8 - before - c.bytes;
            const bool big = f.order == ByteOrder::Big;
            PlanStep& step = big ? bigPlan_[bigSteps_++] : littlePlan_[littleSteps_++];
            step.quantity = static_cast<std::uint8_t>(f.quantity);
            step.up = static_cast<std::uint8_t>(8 * (big ? before : after));
            step.down = static_cast<std::uint8_t>(64 - 8 * c.bytes);
            step.window = static_cast<std::uint16_t>(window);
        }
        c.kind = isFloatType(f.type)    ? (line || f.type == FieldType::F64 ? Kind::Float64 : Kind::Float32)
                 : isSignedType(f.type) ? Kind::Signed
                                        : Kind::Unsigned;
        c.bits = f.bits;
        c.scale = f.scale;
        c.add = f.add;
    }
    if (profile_.form == FrameForm::Binary) {
        headerBytes_ = profile_.sync.size();
        if (profile_.hasLengthField)
            headerBytes_ =
                std::max(headerBytes_, profile_.lengthField.offset + fieldTypeBytes(profile_.lengthField.type));
        minFrameBytes_ = profile_.minLength;
    } else {
        minFrameBytes_ = profile_.prefix.size() + profile_.columns;  // separators and the newline
    }
    sequence_.setWidth(fields_[index(FieldQuantity::Sequence)].bits);
    time_.setWidth(fields_[index(FieldQuantity::Time)].bits);
    gyro_.setWidth(fields_[index(FieldQuantity::GyroCount)].bits);
    encoder_.setWidth(fields_[index(FieldQuantity::EncoderCount)].bits);
    for (std::size_t k = 0; k < std::min<std::size_t>(profile_.sync.size(), 8); ++k) {
        syncWord_ |= std::uint64_t{profile_.sync[k]} << (8 * k);
        syncMask_ |= std::uint64_t{0xFF} << (8 * k);
    }
    mapFlags_ = profile_.flagBits != std::array<int, 4>{0, 1, 2, 3};
    const Compiled& time = fields_[index(FieldQuantity::Time)];
    timeToMicroseconds_ = time.present ? time.scale * 1e6 : 1e6 / profile_.sampleRateHz;
    timeIntegerFactor_ = integerFactor(timeToMicroseconds_);
    // 1e-6 * 1e6 is 1 in binary floating point too, but a factor near a whole number is not
    // one: only an exact product counts.
}

void ProfileFrameDecoder::reset() {
    buffered_ = 0;
    overlong_ = false;
    stats_ = {};
    for (Counter* c : {&sequence_, &time_, &gyro_, &encoder_}) c->restart();
    track_ = {};
    hunt_.locked = true;
    lastAt_ = nullptr;
    lastFrameBytes_ = 0;
}

void ProfileFrameDecoder::feed(const std::uint8_t* data, std::size_t n, std::vector<Sample>& out) {
    stats_.bytes += n;
    if (profile_.form == FrameForm::Line) {
        // Lines are short and rare (a text board is slow): they are assembled in the buffer.
        decodeLines(data, n, out);
        return;
    }
    feedThroughTail(
        buffer_, buffered_, data, n, [this] { return bytesToDecideFront(); },
        [&](const std::uint8_t* p, std::size_t k) {
            const std::size_t used = decodeBinary(p, k, out);
            keepLastFrame();
            return used;
        });
}

// The buffer starts with an undecided candidate: part of the sync, or a sync (and plausible
// length) with less than its whole frame behind it.
std::size_t ProfileFrameDecoder::bytesToDecideFront() const {
    if (buffered_ < headerBytes_) return headerBytes_ - buffered_;
    return frameLength(buffer_.data()) - buffered_;
}

// Whether f starts with the sync, or with as much of it as `avail` holds: one masked 8-byte
// compare where the bytes are there (no call to memcmp per frame).
bool ProfileFrameDecoder::syncAt(const std::uint8_t* f, std::size_t avail) const {
    const std::vector<std::uint8_t>& sync = profile_.sync;
    if (avail >= 8) {
        if ((loadLe64(f) & syncMask_) != syncWord_) return false;
        for (std::size_t k = 8; k < std::min(avail, sync.size()); ++k)
            if (f[k] != sync[k]) return false;
        return true;
    }
    for (std::size_t k = 0; k < std::min(avail, sync.size()); ++k)
        if (f[k] != sync[k]) return false;
    return true;
}

std::size_t ProfileFrameDecoder::frameLength(const std::uint8_t* f) const {
    if (!profile_.hasLengthField) return profile_.length;
    const FrameLengthField& l = profile_.lengthField;
    const std::size_t bytes = fieldTypeBytes(l.type);
    const std::uint64_t v = l.order == ByteOrder::Big ? loadBe(f + l.offset, bytes)
                            : bytes == 1              ? f[l.offset]
                                                      : loadLe16(f + l.offset);
    const std::int64_t length = static_cast<std::int64_t>(v) + l.adjust;
    if (length < static_cast<std::int64_t>(profile_.minLength) ||
        length > static_cast<std::int64_t>(profile_.maxLength))
        return 0;
    return static_cast<std::size_t>(length);
}

bool ProfileFrameDecoder::checksumMatches(const std::uint8_t* f, std::size_t length) const {
    const FrameChecksum& c = profile_.checksum;
    if (c.kind() == ChecksumKind::None) return true;
    const auto at = [length](std::int64_t v) {
        return static_cast<std::size_t>(v < 0 ? static_cast<std::int64_t>(length) + v : v);
    };
    const std::size_t from = at(profile_.checksumFrom), to = at(profile_.checksumTo), pos = at(profile_.checksumAt);
    const std::size_t bytes = c.valueBytes();
    const std::uint64_t stored = profile_.checksumOrder == ByteOrder::Big ? loadBe(f + pos, bytes)
                                 : bytes == 2                             ? loadLe16(f + pos)
                                 : bytes == 4                             ? loadLe32(f + pos)
                                 : bytes == 1                             ? f[pos]
                                                                          : loadLe(f + pos, bytes);
    return c.compute(f + from, to - from) == stored;
}

std::size_t ProfileFrameDecoder::decodeBinary(const std::uint8_t* p, std::size_t n, std::vector<Sample>& out) {
    const std::uint8_t sync0 = profile_.sync[0];
    std::size_t i = 0;
    while (i < n) {
        const std::uint8_t* f = p + i;
        const std::size_t avail = n - i;
        if (!syncAt(f, avail)) {
            i += hunt_.skipGarbage(stats_, f, avail, sync0);
            continue;
        }
        if (avail < headerBytes_) break;
        const std::size_t length = frameLength(f);
        if (length == 0) {
            i += hunt_.reject(stats_, stats_.badLength);
            continue;
        }
        if (avail < length) break;
        if (!checksumMatches(f, length)) {
            i += hunt_.reject(stats_, stats_.crcErrors);
            continue;
        }
        acceptFrame(f, length, out);
        i += length;
    }
    return i;
}

// Lines end at '\n' (a '\r' before it is dropped); a line longer than the buffer is refused
// as a whole, up to its newline.
void ProfileFrameDecoder::decodeLines(const std::uint8_t* p, std::size_t n, std::vector<Sample>& out) {
    std::size_t i = 0;
    while (i < n) {
        const auto* nl = static_cast<const std::uint8_t*>(std::memchr(p + i, '\n', n - i));
        const std::size_t end = nl ? static_cast<std::size_t>(nl - p) : n;
        const std::size_t piece = end - i;
        if (overlong_ || buffered_ + piece > kMaxProfileLineBytes) {
            if (!overlong_) {
                ++stats_.badLength;
                hunt_.loseLock(stats_);
                stats_.discardedBytes += buffered_;
                buffered_ = 0;
                overlong_ = true;
            }
            stats_.discardedBytes += piece + (nl ? 1 : 0);
            if (nl) overlong_ = false;
            i = end + (nl ? 1 : 0);
            continue;
        }
        std::memcpy(buffer_.data() + buffered_, p + i, piece);
        buffered_ += piece;
        i = end;
        if (!nl) break;
        ++i;
        const std::size_t lineBytes = buffered_ + 1;
        std::size_t textBytes = buffered_;
        if (textBytes > 0 && buffer_[textBytes - 1] == '\r') --textBytes;
        Raw raw{};
        if (textBytes == 0) {  // blank lines separate nothing: not a fault
            stats_.discardedBytes += lineBytes;
        } else if (parseLine(reinterpret_cast<const char*>(buffer_.data()), textBytes, raw)) {
            std::memcpy(lastFrame_.data(), buffer_.data(), textBytes);
            lastFrameBytes_ = textBytes;
            accept(raw, lineBytes, out);
        } else {
            ++stats_.malformed;
            hunt_.loseLock(stats_);
            stats_.discardedBytes += lineBytes;
        }
        buffered_ = 0;
    }
}

bool ProfileFrameDecoder::parseLine(const char* line, std::size_t n, Raw& raw) const {
    const std::string& prefix = profile_.prefix;
    if (n < prefix.size() || std::memcmp(line, prefix.data(), prefix.size()) != 0) return false;
    std::array<std::pair<const char*, const char*>, 64> columns;
    std::size_t count = 0;
    const char* at = line + prefix.size();
    const char* end = line + n;
    while (true) {
        const char* sep =
            static_cast<const char*>(std::memchr(at, profile_.separator, static_cast<std::size_t>(end - at)));
        const char* stop = sep ? sep : end;
        if (count == profile_.columns) return false;
        columns[count++] = {at, stop};
        if (!sep) break;
        at = sep + 1;
    }
    if (count != profile_.columns) return false;
    for (std::size_t q = 0; q < kFieldQuantities; ++q) {
        const Compiled& c = fields_[q];
        if (!c.present) continue;
        auto [b, e] = columns[c.offset];
        while (b < e && *b == ' ') ++b;
        while (e > b && e[-1] == ' ') --e;
        if (b == e) return false;
        if (c.kind == Kind::Float64) {
            double v = 0;
            const auto r = std::from_chars(b, e, v);
            if (r.ec != std::errc() || r.ptr != e || !std::isfinite(v)) return false;
            raw[q] = std::bit_cast<std::uint64_t>(v);
        } else if (c.kind == Kind::Signed) {
            std::int64_t v = 0;
            const auto r = std::from_chars(b, e, v);
            if (r.ec != std::errc() || r.ptr != e) return false;
            raw[q] = static_cast<std::uint64_t>(v);
        } else {
            std::uint64_t v = 0;
            const auto r = std::from_chars(b, e, v);
            if (r.ec != std::errc() || r.ptr != e) return false;
            raw[q] = v;
        }
    }
    return true;
}

double ProfileFrameDecoder::valueOf(std::uint64_t raw, const Compiled& c) const {
    double v = 0;
    switch (c.kind) {
    case Kind::Unsigned: v = static_cast<double>(raw); break;
    case Kind::Signed: v = static_cast<double>(signExtend(raw, 8u * c.bytes)); break;
    case Kind::Float32: v = std::bit_cast<float>(static_cast<std::uint32_t>(raw)); break;
    case Kind::Float64: v = std::bit_cast<double>(raw); break;
    }
    v *= c.scale;  // the built-in frame's wire conversions are exactly this product
    if (c.add != 0) v += c.add;
    return v;
}

std::int64_t ProfileFrameDecoder::integerOf(std::uint64_t raw, const Compiled& c) const {
    return c.kind == Kind::Signed ? signExtend(raw, 8u * c.bytes) : static_cast<std::int64_t>(raw);
}

void ProfileFrameDecoder::acceptFrame(const std::uint8_t* f, std::size_t length, std::vector<Sample>& out) {
    std::array<std::uint8_t, 8> shortFrame{};
    const std::uint8_t* readable = f;
    if (length < shortFrame.size()) {
        std::memcpy(shortFrame.data(), f, length);
        readable = shortFrame.data();
    }
    Raw raw{};
    loadFields(readable, raw);
    lastAt_ = f;
    lastLength_ = length;
    accept(raw, length, out);
}

void ProfileFrameDecoder::accept(const Raw& raw, std::size_t bytes, std::vector<Sample>& out) {
    const auto& F = fields_;
    // Built in place: a Sample assembled on the stack and copied was stored field by field and
    // reloaded 16 bytes at a time, a store-forwarding stall that cost a quarter of the decode.
    Sample& s = out.emplace_back();
    const std::uint64_t sequence = sequence_.step(raw[index(FieldQuantity::Sequence)]);
    s.sequence = static_cast<std::uint32_t>(sequence);

    const Compiled& time = F[index(FieldQuantity::Time)];
    const std::uint64_t ticks = time.present ? time_.step(raw[index(FieldQuantity::Time)]) : sequence;
    s.time_us = timeIntegerFactor_ ? static_cast<std::uint32_t>(ticks * timeIntegerFactor_)
                                   : static_cast<std::uint32_t>(static_cast<std::int64_t>(std::llround(
                                         static_cast<double>(static_cast<std::int64_t>(ticks)) * timeToMicroseconds_)));

    if (const Compiled& g = F[index(FieldQuantity::GyroCount)]; g.present) {
        s.gyro_count = static_cast<std::uint32_t>(gyro_.step(raw[index(FieldQuantity::GyroCount)]));
    } else {
        const Compiled& inc = F[index(FieldQuantity::GyroIncrement)];
        gyro_.value += static_cast<std::uint64_t>(integerOf(raw[index(FieldQuantity::GyroIncrement)], inc));
        s.gyro_count = static_cast<std::uint32_t>(gyro_.value);
    }

    if (const Compiled& e = F[index(FieldQuantity::EncoderCount)]; e.present) {
        s.encoder_count = static_cast<std::uint32_t>(encoder_.step(raw[index(FieldQuantity::EncoderCount)]));
    } else {
        const double angle = valueOf(raw[index(FieldQuantity::EncoderAngle)], F[index(FieldQuantity::EncoderAngle)]);
        const double counts = angle / (2 * std::numbers::pi) * profile_.countsPerTurn;
        s.encoder_count = std::isfinite(counts) && std::abs(counts) < 9e18
                              ? static_cast<std::uint32_t>(static_cast<std::int64_t>(std::llround(counts)))
                              : 0u;
    }

    if (F[index(FieldQuantity::Flags)].present) {
        const std::uint64_t flags = raw[index(FieldQuantity::Flags)];
        if (!mapFlags_) {
            s.flags = static_cast<std::uint16_t>(flags);
        } else {
            for (std::size_t bit = 0; bit < profile_.flagBits.size(); ++bit)
                if (profile_.flagBits[bit] >= 0 && (flags >> profile_.flagBits[bit]) & 1u)
                    s.flags = static_cast<std::uint16_t>(s.flags | (1u << bit));
        }
    }
    if (const Compiled& c = F[index(FieldQuantity::Temperature)]; c.present)
        s.temperature_c = static_cast<float>(valueOf(raw[index(FieldQuantity::Temperature)], c));
    if (const Compiled& c = F[index(FieldQuantity::TiltX)]; c.present)
        s.tilt_x_rad = static_cast<float>(valueOf(raw[index(FieldQuantity::TiltX)], c));
    if (const Compiled& c = F[index(FieldQuantity::TiltY)]; c.present)
        s.tilt_y_rad = static_cast<float>(valueOf(raw[index(FieldQuantity::TiltY)], c));

    track_.accept(stats_, hunt_, s.sequence, bytes);
}

void ProfileFrameDecoder::keepLastFrame() {
    if (!lastAt_) return;
    std::memcpy(lastFrame_.data(), lastAt_, lastLength_);
    lastFrameBytes_ = lastLength_;
    lastAt_ = nullptr;
}

std::vector<DecodedField> ProfileFrameDecoder::lastFrameFields() const {
    std::vector<DecodedField> fields;
    if (lastFrameBytes_ == 0) return fields;
    Raw raw{};
    if (profile_.form == FrameForm::Line) {
        if (!parseLine(reinterpret_cast<const char*>(lastFrame_.data()), lastFrameBytes_, raw)) return fields;
    } else {
        loadFields(lastFrame_.data(), raw);
    }
    for (const FrameField& f : profile_.fields) {
        const Compiled& c = fields_[index(f.quantity)];
        Compiled unscaled = c;
        unscaled.scale = 1.0;
        unscaled.add = 0.0;
        fields.push_back({f.quantity, valueOf(raw[index(f.quantity)], unscaled), valueOf(raw[index(f.quantity)], c)});
    }
    return fields;
}

}  // namespace nf::protocol
