// Incremental decoder of a board's sample stream described by a frame profile
// (devices/protocol/frame_profile.h): binary frames (sync, fixed length or a length field,
// checksum) or text lines (prefix, separated columns). Plain C++20.
//
// It behaves like the built-in decoder (gyro_decoder.h): the same samples and statistics
// whatever chunks the port delivers; after garbage or a refused candidate the hunt for the next
// sync restarts at the byte after the failed one; no allocation per frame (the unresolved tail
// is kept in a fixed buffer, samples go to a caller-reserved vector). The board's counters are
// extended from their own width to the Sample's 32-bit wrapping counters by differencing, so a
// counter narrower than 32 bits must not move by half its range between two accepted frames.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/sample.h"
#include "devices/protocol/frame_profile.h"
#include "devices/protocol/gyro_decoder.h"

namespace nf::protocol {

/// One field of a decoded frame, for a person bringing up a board.
struct DecodedField {
    FieldQuantity quantity = FieldQuantity::Sequence;
    double raw = 0.0;    ///< the value on the wire (integers exact up to 2^53)
    double value = 0.0;  ///< raw * scale + add, in the quantity's unit (s, rad, degC; counts)
};

class ProfileFrameDecoder {
public:
    explicit ProfileFrameDecoder(FrameProfile profile);

    /// Decode `n` more bytes; samples are appended to `out` in stream order.
    void feed(const std::uint8_t* data, std::size_t n, std::vector<Sample>& out);

    /// Most samples one feed of `n` bytes can append: reserve this much and feed never allocates.
    std::size_t maxSamples(std::size_t n) const { return (buffered_ + n) / minFrameBytes_ + 1; }

    /// bytes == frameBytes + discardedBytes + bufferedBytes() at all times. Line form: a line
    /// refused for its prefix, column count or a number counts in `malformed`; an over-long
    /// line in badLength.
    const GyroDecoderStats& stats() const { return stats_; }
    std::size_t bufferedBytes() const { return buffered_; }
    const FrameProfile& profile() const { return profile_; }

    /// The fields of the last accepted frame (empty before the first). Allocates: for display.
    std::vector<DecodedField> lastFrameFields() const;

    /// Forget the buffered tail, the counters' history and the statistics (a new connection).
    void reset();

private:
    enum class Kind : std::uint8_t { Unsigned, Signed, Float32, Float64 };
    struct Compiled {
        bool present = false;
        std::uint16_t offset = 0;  ///< byte offset, or column in the line form
        std::uint8_t bytes = 0;
        Kind kind = Kind::Unsigned;
        unsigned bits = 32;
        double scale = 1.0, add = 0.0;
    };
    /// The field plan, made when the profile is loaded: the present fields only, each read
    /// as one 8-byte little-endian window of the frame that holds it and shifted out of it
    /// (a big-endian one byte-swapped first), so the per-frame loops have no branch on a
    /// field's type or byte order: one loop for the little-endian fields, one for the others.
    struct PlanStep {
        std::uint8_t quantity = 0;
        std::uint8_t up = 0;       ///< left shift that drops the window's bytes above the field
        std::uint8_t down = 0;     ///< then the right shift that leaves the field alone
        std::uint16_t window = 0;  ///< the window's byte offset
    };
    /// A board counter extended by differencing to 64 bits (the Sample keeps the low 32).
    struct Counter {
        std::uint64_t value = 0, lastRaw = 0;
        bool have = false;
        std::uint64_t mask = ~std::uint64_t{0}, sign = std::uint64_t{1} << 63;  ///< of the board's width
        void setWidth(unsigned bits);
        std::uint64_t step(std::uint64_t raw);
        void restart() { value = lastRaw = 0, have = false; }
    };
    using Raw = std::array<std::uint64_t, kFieldQuantities>;

    std::size_t decodeBinary(const std::uint8_t* p, std::size_t n, std::vector<Sample>& out);
    void decodeLines(const std::uint8_t* p, std::size_t n, std::vector<Sample>& out);
    bool parseLine(const char* line, std::size_t n, Raw& raw) const;
    void loadFields(const std::uint8_t* frame, Raw& raw) const;
    bool syncAt(const std::uint8_t* f, std::size_t avail) const;
    std::size_t bytesToDecideFront() const;
    std::size_t frameLength(const std::uint8_t* f) const;
    bool checksumMatches(const std::uint8_t* f, std::size_t length) const;
    void acceptFrame(const std::uint8_t* f, std::size_t length, std::vector<Sample>& out);
    void accept(const Raw& raw, std::size_t bytes, std::vector<Sample>& out);
    void keepLastFrame();
    double valueOf(std::uint64_t raw, const Compiled& c) const;
    std::int64_t integerOf(std::uint64_t raw, const Compiled& c) const;

    FrameProfile profile_;
    std::array<Compiled, kFieldQuantities> fields_{};
    std::array<PlanStep, kFieldQuantities> littlePlan_{}, bigPlan_{};
    std::size_t littleSteps_ = 0, bigSteps_ = 0;
    std::uint64_t syncWord_ = 0, syncMask_ = 0;  ///< the sync's first 8 bytes, little-endian
    std::size_t headerBytes_ = 0;                ///< bytes that decide a candidate's length
    std::size_t minFrameBytes_ = 1;              ///< the shortest possible frame or line
    bool mapFlags_ = false;
    double timeToMicroseconds_ = 1e6;
    std::uint64_t timeIntegerFactor_ = 0;  ///< the factor when it is a whole number, else 0

    std::array<std::uint8_t, 2 * kMaxProfileFrameBytes> buffer_{};
    std::size_t buffered_ = 0;
    bool overlong_ = false;  ///< line form: dropping the rest of a line too long to hold
    GyroDecoderStats stats_;
    Counter sequence_, time_, gyro_, encoder_;
    SampleTrack track_;
    FrameHunt hunt_;
    const std::uint8_t* lastAt_ = nullptr;  ///< the last accepted frame, until keepLastFrame()
    std::size_t lastLength_ = 0;
    std::array<std::uint8_t, kMaxProfileFrameBytes> lastFrame_{};
    std::size_t lastFrameBytes_ = 0;
};

}  // namespace nf::protocol
