#include "devices/protocol/profile_encoder.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace nf::protocol {
namespace {

void store(std::uint8_t* p, std::uint64_t v, std::size_t bytes, ByteOrder order) {
    for (std::size_t i = 0; i < bytes; ++i) {
        const auto b = static_cast<std::uint8_t>(v >> (8 * i));
        p[order == ByteOrder::Little ? i : bytes - 1 - i] = b;
    }
}

// The wire bits of a value of `type`: rounded and clamped for integers.
std::uint64_t wireBits(double v, FieldType type) {
    if (type == FieldType::F32) return std::bit_cast<std::uint32_t>(static_cast<float>(v));
    if (type == FieldType::F64) return std::bit_cast<std::uint64_t>(v);
    const unsigned bits = static_cast<unsigned>(8 * fieldTypeBytes(type));
    const double lo = isSignedType(type) ? -std::ldexp(1.0, static_cast<int>(bits) - 1) : 0.0;
    const double hi = isSignedType(type) ? std::ldexp(1.0, static_cast<int>(bits) - 1) - 1
                                         : std::ldexp(1.0, static_cast<int>(bits)) - 1;
    if (std::isnan(v)) return 0;
    const double r = std::clamp(std::round(v), lo, std::min(hi, 9.2e18));
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(r));
}

std::uint64_t lowBits(std::uint64_t v, unsigned bits) { return bits >= 64 ? v : v & ((std::uint64_t{1} << bits) - 1); }

}  // namespace

void ProfileFrameEncoder::append(const Sample& s, std::vector<std::uint8_t>& out) {
    const FrameProfile& p = profile_;
    const std::int32_t gyroStep =
        have_ ? static_cast<std::int32_t>(s.gyro_count - lastGyro_) : static_cast<std::int32_t>(s.gyro_count);
    time_us_ = have_ ? time_us_ + static_cast<std::int32_t>(s.time_us - lastTime_) : s.time_us;
    lastGyro_ = s.gyro_count;
    lastTime_ = s.time_us;
    have_ = true;

    // Each field's wire bits.
    std::array<std::uint64_t, kFieldQuantities> raw{};
    for (const FrameField& f : p.fields) {
        const auto physical = [&](double v) { return wireBits((v - f.add) / f.scale, f.type); };
        std::uint64_t& r = raw[static_cast<std::size_t>(f.quantity)];
        switch (f.quantity) {
        case FieldQuantity::Sequence: r = lowBits(s.sequence, f.bits); break;
        case FieldQuantity::Time:
            r = lowBits(static_cast<std::uint64_t>(std::llround(static_cast<double>(time_us_) / (f.scale * 1e6))),
                        f.bits);
            break;
        case FieldQuantity::GyroCount: r = lowBits(s.gyro_count, f.bits); break;
        case FieldQuantity::GyroIncrement: r = lowBits(static_cast<std::uint64_t>(std::int64_t{gyroStep}), 64); break;
        case FieldQuantity::EncoderCount: r = lowBits(s.encoder_count, f.bits); break;
        case FieldQuantity::EncoderAngle:
            r = physical(static_cast<double>(s.encoder_count % p.countsPerTurn) / p.countsPerTurn * 2 *
                         std::numbers::pi);
            break;
        case FieldQuantity::Flags: {
            std::uint64_t flags = s.flags;
            if (p.flagBits != std::array<int, 4>{0, 1, 2, 3}) {
                flags = 0;
                for (std::size_t bit = 0; bit < p.flagBits.size(); ++bit)
                    if (p.flagBits[bit] >= 0 && (s.flags >> bit) & 1u) flags |= std::uint64_t{1} << p.flagBits[bit];
            }
            r = flags;
            break;
        }
        case FieldQuantity::Temperature: r = physical(s.temperature_c); break;
        case FieldQuantity::TiltX: r = physical(s.tilt_x_rad); break;
        case FieldQuantity::TiltY: r = physical(s.tilt_y_rad); break;
        }
    }

    if (p.form == FrameForm::Line) {
        std::vector<std::string> columns(p.columns, "0");
        for (const FrameField& f : p.fields) {
            const std::uint64_t r = raw[static_cast<std::size_t>(f.quantity)];
            std::array<char, 64> buf{};
            std::to_chars_result end{};
            if (f.type == FieldType::F32)
                end = std::to_chars(buf.data(), buf.data() + buf.size(),
                                    std::bit_cast<float>(static_cast<std::uint32_t>(r)));
            else if (f.type == FieldType::F64)
                end = std::to_chars(buf.data(), buf.data() + buf.size(), std::bit_cast<double>(r));
            else if (isSignedType(f.type)) {
                const unsigned bits = static_cast<unsigned>(8 * fieldTypeBytes(f.type));
                const std::uint64_t sign = std::uint64_t{1} << (bits - 1);
                const std::uint64_t v = lowBits(r, bits);
                end = std::to_chars(buf.data(), buf.data() + buf.size(), static_cast<std::int64_t>((v ^ sign) - sign));
            } else
                end = std::to_chars(buf.data(), buf.data() + buf.size(),
                                    lowBits(r, static_cast<unsigned>(8 * fieldTypeBytes(f.type))));
            columns[f.offset] = std::string(buf.data(), end.ptr);
        }
        std::string line = p.prefix;
        for (std::size_t i = 0; i < columns.size(); ++i) line += (i ? std::string(1, p.separator) : "") + columns[i];
        line += "\r\n";
        out.insert(out.end(), line.begin(), line.end());
        return;
    }

    const std::size_t length = p.minLength;
    const std::size_t start = out.size();
    out.resize(start + length, 0);
    std::uint8_t* f = out.data() + start;
    std::copy(p.sync.begin(), p.sync.end(), f);
    if (p.hasLengthField)
        store(f + p.lengthField.offset,
              static_cast<std::uint64_t>(static_cast<std::int64_t>(length) - p.lengthField.adjust),
              fieldTypeBytes(p.lengthField.type), p.lengthField.order);
    for (const FrameField& field : p.fields)
        store(f + field.offset, raw[static_cast<std::size_t>(field.quantity)], fieldTypeBytes(field.type), field.order);
    if (p.checksum.kind() != ChecksumKind::None) {
        const auto at = [length](std::int64_t v) {
            return static_cast<std::size_t>(v < 0 ? static_cast<std::int64_t>(length) + v : v);
        };
        const std::size_t from = at(p.checksumFrom), to = at(p.checksumTo);
        store(f + at(p.checksumAt), p.checksum.compute(f + from, to - from), p.checksum.valueBytes(), p.checksumOrder);
    }
}

}  // namespace nf::protocol
