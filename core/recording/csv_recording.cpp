#include "core/recording/csv_recording.h"

#include "core/atomic_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string_view>
#include <system_error>
#include <thread>
#include <vector>

#include "core/constants.h"
#include "core/csv_fields.h"
#include "core/printable_excerpt.h"

namespace nf {
namespace {

constexpr std::string_view kHeader = "time_s,angle_deg,pulses";
constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
constexpr const char* kColumns[3] = {"time_s", "angle_deg", "pulses"};
constexpr std::size_t kMaxLineBytes = 4096;  // content, without the line terminator
// Only one window per worker is resident at a time; this bounds the reader's RSS at about
// threads x window regardless of the file size.
constexpr std::size_t kDataWindowBytes = std::size_t{4} << 20;
constexpr std::size_t kHeaderWindowBytes = std::size_t{64} << 10;
// Below this many bytes per chunk the thread start-up costs more than it saves.
constexpr std::uint64_t kMinChunkBytes = std::uint64_t{1} << 20;
constexpr std::size_t kBatchEpochs = 4096;
constexpr int kMaxThreads = 64;

// ---- small text helpers ------------------------------------------------------------------

/// A short, printable excerpt of untrusted text for an error message.
std::string excerpt(std::string_view text) { return printableExcerpt(text, 43); }

std::string shortest(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

std::string notIncreasing(double previous, double current) {
    return "time_s not strictly increasing (" + shortest(current) + " after " + shortest(previous) + ")";
}

std::string fixed3(double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 3);
    return std::string(buf, r.ptr);
}

/// Six significant digits: a time step without the noise of a difference of two decimals.
std::string sixDigits(double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6);
    return std::string(buf, r.ptr);
}

/// The hot-path test of the step between two consecutive rows: true when it is certainly
/// acceptable. False sends it to stepProblem(), which also forgives an angle wrap (once a
/// turn), so the common row costs one multiply-add, three compares and one branch.
inline bool plainStep(double dt, double dAngle) {
    return (dt > 0.0) & (dt <= kCsvMaxGap_s) & (std::abs(dAngle) <= kCsvMaxTableRate_rad_s * dt + kCsvAngleReading_rad);
}

/// Why the step from (t0, a0) to (t1, a1) cannot be in a recording, or "" when it can.
std::string stepProblem(double t0, double a0, double t1, double a1) {
    const double dt = t1 - t0;
    if (!(dt > 0.0)) return notIncreasing(t0, t1);
    if (dt > kCsvMaxGap_s)
        return "a gap of " + sixDigits(dt) + " s in time_s (at most " + shortest(kCsvMaxGap_s) +
               " s between rows; split the recording there)";
    const double limit = kCsvMaxTableRate_rad_s * dt + kCsvAngleReading_rad;
    // At half a turn or more the wrapped angle cannot tell a jump from a legal step.
    if (limit >= kPi) return {};
    const double jump = std::abs(std::remainder(a1 - a0, kTwoPi));
    if (jump <= limit) return {};
    return "the table angle jumps by " + fixed3(jump * kRadToDeg) + "\u00B0 in one sample of " + sixDigits(dt) +
           " s (at most " + fixed3(limit * kRadToDeg) + "\u00B0 at this sample interval)";
}

std::string_view stripCr(std::string_view line) {
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return line;
}

// ---- rows ----------------------------------------------------------------------------------

/// Parses the three fields at b (bounded by e); returns where parsing stopped (the
/// terminator, if the row is valid) or nullptr. Says nothing about why a row is refused:
/// the slow diagnose() below does that once, for the error message.
inline const char* parseFields(const char* b, const char* e, Epoch& out) {
    double t = 0.0, a = 0.0;
    std::int64_t n = 0;
    const auto rt = std::from_chars(b, e, t);
    if (rt.ec != std::errc{} || rt.ptr == e || *rt.ptr != ',') return nullptr;
    const auto ra = std::from_chars(rt.ptr + 1, e, a);
    if (ra.ec != std::errc{} || ra.ptr == e || *ra.ptr != ',') return nullptr;
    const auto rn = std::from_chars(ra.ptr + 1, e, n);
    if (rn.ec != std::errc{} || !std::isfinite(t) || !std::isfinite(a)) return nullptr;
    out.time_s = t;
    out.angle_rad = a * kDegToRad;
    out.pulses = n;
    return rn.ptr;
}

/// True when the line [b, e) (terminator removed) is a valid data row.
inline bool parseRow(const char* b, const char* e, Epoch& out) { return parseFields(b, e, out) == e; }

/// The hot path: parses the row starting at b within the mapped bytes [b, e) and returns
/// the start of the next line, or nullptr when the row needs the slow path (invalid, too
/// long, or cut by the end of the window). Splitting lines with memchr first would cost a
/// quarter of the parse time on 30-byte rows; the number parsers stop at the separators.
inline const char* parseLineFast(const char* b, const char* e, Epoch& out) {
    const char* p = parseFields(b, e, out);
    if (!p || p == e || static_cast<std::size_t>(p - b) > kMaxLineBytes) return nullptr;
    if (*p == '\r' && ++p == e) return nullptr;
    return *p == '\n' ? p + 1 : nullptr;
}

std::string diagnoseField(int column, std::string_view field) {
    const std::string name = std::string("column ") + kColumns[column] + ": ";
    if (field.empty()) return name + "empty field";
    const char* b = field.data();
    const char* e = b + field.size();
    std::errc ec{};
    const char* end = nullptr;
    bool finite = true;
    if (column == 2) {
        std::int64_t n = 0;
        const auto r = std::from_chars(b, e, n);
        ec = r.ec;
        end = r.ptr;
    } else {
        double v = 0.0;
        const auto r = std::from_chars(b, e, v);
        ec = r.ec;
        end = r.ptr;
        finite = std::isfinite(v);
    }
    const std::string quoted = " \"" + excerpt(field) + "\"";
    if (ec == std::errc::result_out_of_range) return name + "number out of range" + quoted;
    if (ec != std::errc{}) return name + (column == 2 ? "not an integer" : "not a number") + quoted;
    if (end != e) {
        double asDouble = 0.0;
        const auto r = std::from_chars(b, e, asDouble);
        if (column == 2 && r.ec == std::errc{} && r.ptr == e) return name + "not an integer" + quoted;
        return name + "trailing characters after the number" + quoted;
    }
    if (!finite) return name + "not a finite number" + quoted;
    return {};
}

/// Why parseRow() refused a non-empty line.
std::string diagnose(std::string_view line) {
    if (line.front() == '#') return "comment lines are allowed only before the header";
    const std::vector<std::string_view> fields = splitCsvFields(line);
    if (fields.size() != 3)
        return "expected 3 columns (" + std::string(kHeader) + "), found " + std::to_string(fields.size());
    for (int c = 0; c < 3; ++c)
        if (std::string e = diagnoseField(c, fields[c]); !e.empty()) return e;
    return "unreadable row";  // unreachable while parseRow and diagnoseField agree
}

// ---- the file ------------------------------------------------------------------------------

class FileDescriptor {
public:
    explicit FileDescriptor(int fd) : fd_(fd) {}
    ~FileDescriptor() {
        if (fd_ >= 0) ::close(fd_);
    }
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    FileDescriptor& operator=(FileDescriptor&& other) noexcept {
        std::swap(fd_, other.fd_);
        return *this;
    }
    int get() const { return fd_; }

private:
    int fd_;
};

/// pread that retries short reads; returns the bytes read (fewer only at end of file).
std::size_t readAt(int fd, char* buf, std::size_t n, std::uint64_t offset) {
    std::size_t done = 0;
    while (done < n) {
        const ssize_t r = ::pread(fd, buf + done, n - done, static_cast<off_t>(offset + done));
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) break;
        done += static_cast<std::size_t>(r);
    }
    return done;
}

/// Walks the lines of the byte range [begin, end) of a file through a sliding read-only
/// mapping. `end` must be a line start or the file size.
class LineWindow {
public:
    enum class Next { Line, End, TooLong, MapFailed };

    LineWindow(int fd, std::uint64_t begin, std::uint64_t end, std::size_t window)
        : fd_(fd), pos_(begin), end_(end), mapStart_(begin), mapEnd_(begin), window_(window) {}
    ~LineWindow() { unmap(); }
    LineWindow(const LineWindow&) = delete;
    LineWindow& operator=(const LineWindow&) = delete;

    /// Offset of the next line start.
    std::uint64_t position() const { return pos_; }

    /// The mapped bytes from the next line start on (possibly empty), for the fast path;
    /// consume() moves past whole lines taken from them.
    const char* cursor() const { return map_ ? map_ + (pos_ - mapStart_) : nullptr; }
    const char* limit() const { return map_ ? map_ + (std::min(end_, mapEnd_) - mapStart_) : nullptr; }
    void consume(const char* to) { pos_ = mapStart_ + static_cast<std::uint64_t>(to - map_); }

    /// The next line without its "\n" or "\r\n".
    Next next(std::string_view& line) {
        if (pos_ >= end_) return Next::End;
        for (;;) {
            const char* base = map_ + (pos_ - mapStart_);
            const std::uint64_t limit = std::min(end_, mapEnd_);
            const auto avail = static_cast<std::size_t>(limit - pos_);
            const void* nl = avail > 0 ? std::memchr(base, '\n', avail) : nullptr;
            if (nl || limit == end_) {
                const std::size_t len = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - base) : avail;
                pos_ += len + (nl ? 1 : 0);
                line = stripCr(std::string_view(base, len));
                return line.size() > kMaxLineBytes ? Next::TooLong : Next::Line;
            }
            // The window ends inside this line: more than a whole line's worth without a
            // newline is an error, anything less means slide the window forward.
            if (avail > kMaxLineBytes + 1) return Next::TooLong;
            if (!remap()) return Next::MapFailed;
        }
    }

private:
    bool remap() {
        unmap();
        static const auto page = static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
        const std::uint64_t start = pos_ - pos_ % page;
        const auto length = static_cast<std::size_t>(std::min<std::uint64_t>(window_, end_ - start));
        // MAP_POPULATE: one page-table fill per window instead of a fault per page.
        void* p = ::mmap(nullptr, length, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd_, static_cast<off_t>(start));
        if (p == MAP_FAILED) return false;
        map_ = static_cast<const char*>(p);
        mapStart_ = start;
        mapEnd_ = start + length;
        return true;
    }

    void unmap() {
        if (map_) ::munmap(const_cast<char*>(map_), static_cast<std::size_t>(mapEnd_ - mapStart_));
        map_ = nullptr;
        mapStart_ = mapEnd_ = pos_;
    }

    int fd_;
    std::uint64_t pos_, end_, mapStart_, mapEnd_;
    std::size_t window_;
    const char* map_ = nullptr;
};

// ---- header and chunks ---------------------------------------------------------------------

struct Problem {
    std::uint64_t line = 0;  ///< 1-based, in the numbering of whoever produced it
    std::string what;
    bool any() const { return !what.empty(); }
};

struct HeaderInfo {
    std::uint64_t dataBegin = 0;  ///< byte offset of the first line after the header
    std::uint64_t lines = 0;      ///< comment lines + the header line
    Problem problem;
};

HeaderInfo readHeader(int fd, std::uint64_t size) {
    HeaderInfo h;
    LineWindow lines(fd, 0, size, kHeaderWindowBytes);
    std::string_view line;
    for (;;) {
        const LineWindow::Next st = lines.next(line);
        ++h.lines;
        if (st == LineWindow::Next::End) {
            h.problem = {h.lines, "missing header: expected '" + std::string(kHeader) + "'"};
            return h;
        }
        if (st == LineWindow::Next::TooLong) {
            h.problem = {h.lines, "line longer than " + std::to_string(kMaxLineBytes) + " bytes"};
            return h;
        }
        if (st == LineWindow::Next::MapFailed) {
            h.problem = {h.lines, std::string("cannot map the file: ") + std::strerror(errno)};
            return h;
        }
        if (h.lines == 1 && line.starts_with(kUtf8Bom)) line.remove_prefix(kUtf8Bom.size());
        if (line.starts_with('#')) continue;
        if (line != kHeader) {
            h.problem = {h.lines, "missing or wrong header: expected '" + std::string(kHeader) + "', found '" +
                                      excerpt(line) + "'"};
            return h;
        }
        h.dataBegin = lines.position();
        return h;
    }
}

/// Chunk boundaries: dataBegin, the line starts that split the data evenly, and the file size.
std::vector<std::uint64_t> chunkBounds(int fd, std::uint64_t dataBegin, std::uint64_t size, int threads) {
    const std::uint64_t bytes = size - dataBegin;
    const auto wanted = static_cast<int>(std::clamp<std::uint64_t>(bytes / kMinChunkBytes, 1, threads));
    std::vector<std::uint64_t> bounds{dataBegin};
    std::vector<char> probe(kMaxLineBytes + 3);
    for (int i = 1; i < wanted; ++i) {
        const std::uint64_t nominal =
            dataBegin + bytes * static_cast<std::uint64_t>(i) / static_cast<std::uint64_t>(wanted);
        // Start one byte early so that a nominal point that already is a line start stays put.
        const std::size_t got = readAt(fd, probe.data(), probe.size(), nominal - 1);
        const void* nl = std::memchr(probe.data(), '\n', got);
        // No newline nearby: the line there is too long and the previous chunk will report
        // it, so this boundary is simply dropped.
        if (!nl) continue;
        const std::uint64_t start = nominal + static_cast<std::uint64_t>(static_cast<const char*>(nl) - probe.data());
        if (start > bounds.back() && start < size) bounds.push_back(start);
    }
    bounds.push_back(size);
    return bounds;
}

/// The last line before `start` (a line start > `floor`), if it is a valid data row: the
/// seed a chunk hands its sink first.
bool seedBefore(int fd, std::uint64_t floor, std::uint64_t start, Epoch& seed) {
    std::vector<char> buf(kMaxLineBytes + 2);
    const std::uint64_t lineEnd = start - 1;  // the '\n' ending the previous line
    const std::uint64_t from = std::max(floor, lineEnd > buf.size() ? lineEnd - buf.size() : 0);
    const std::size_t got = readAt(fd, buf.data(), static_cast<std::size_t>(lineEnd - from), from);
    std::string_view text(buf.data(), got);
    const std::size_t nl = text.rfind('\n');
    if (nl == std::string_view::npos && from > floor) return false;  // longer than any valid row
    const std::string_view line = stripCr(nl == std::string_view::npos ? text : text.substr(nl + 1));
    return !line.empty() && parseRow(line.data(), line.data() + line.size(), seed);
}

// ---- parsing one chunk ---------------------------------------------------------------------

struct ChunkResult {
    Problem problem;          ///< line numbers local to the chunk
    std::uint64_t lines = 0;  ///< lines scanned (all of them unless stopped early)
    std::uint64_t rows = 0;
    std::uint64_t firstRowLine = 0;
    double firstTime = 0.0, lastTime = 0.0;
    double firstAngle = 0.0, lastAngle = 0.0;  ///< rad, for the step across the seam
    double minDt = std::numeric_limits<double>::infinity();
    double maxDt = -std::numeric_limits<double>::infinity();
    bool content = false;                 ///< any non-blank line
    std::uint64_t trailingBlankLine = 0;  ///< first line of the blank run ending the chunk, 0 if none
};

/// Records that chunk `index` failed, keeping the smallest failed index.
void markFailed(std::atomic<int>& firstFailed, int index) {
    int seen = firstFailed.load(std::memory_order_relaxed);
    while (seen > index && !firstFailed.compare_exchange_weak(seen, index, std::memory_order_relaxed)) {
    }
}

struct ChunkJob {
    int fd = -1;
    int index = 0;
    std::uint64_t floor = 0, begin = 0, end = 0;  ///< floor: start of the previous chunk
    EpochSink* sink = nullptr;
    std::atomic<int>* firstFailedChunk = nullptr;
};

class ChunkParser {
public:
    ChunkParser(const ChunkJob& job, ChunkResult& result) : job_(job), r_(result) { batch_.reserve(kBatchEpochs); }

    void run() {
        Epoch seed;
        if (job_.index > 0 && seedBefore(job_.fd, job_.floor, job_.begin, seed)) batch_.push_back(seed);
        LineWindow lines(job_.fd, job_.begin, job_.end, kDataWindowBytes);
        std::string_view line;
        std::uint64_t blankRun = 0;
        for (;;) {
            // Whole valid rows in the mapped window go through the fast path; anything else
            // (blank, invalid, window edge, end of chunk) takes one line of the slow path.
            if (blankRun == 0 && !fastRows(lines)) return;
            const LineWindow::Next st = lines.next(line);
            if (st == LineWindow::Next::End) break;
            ++r_.lines;
            if (st == LineWindow::Next::MapFailed) return fail(r_.lines, lineProblem(st));
            if (st == LineWindow::Next::Line && line.empty()) {
                if (blankRun == 0) blankRun = r_.lines;
                continue;
            }
            r_.content = true;
            if (blankRun != 0) return fail(blankRun, "blank line inside the data");
            if (st == LineWindow::Next::TooLong) return fail(r_.lines, lineProblem(st));
            if (!acceptRow(line)) return;
            if (batch_.size() == kBatchEpochs && !deliver()) return;
        }
        r_.trailingBlankLine = blankRun;
        if (r_.rows == 0) batch_.clear();  // a seed alone forms no increment
        deliver();
    }

private:
    static std::string lineProblem(LineWindow::Next st) {
        if (st == LineWindow::Next::TooLong) return "line longer than " + std::to_string(kMaxLineBytes) + " bytes";
        return std::string("cannot map the file: ") + std::strerror(errno);
    }

    /// Runs the fast path as far as it goes; false on an error or when told to stop.
    bool fastRows(LineWindow& lines) {
        const char* p = lines.cursor();
        const char* const end = lines.limit();
        if (!p) return true;
        Epoch e;
        bool ok = true;
        while (p < end) {
            const char* next = parseLineFast(p, end, e);
            if (!next) break;
            p = next;
            ++r_.lines;
            r_.content = true;
            if (!acceptEpoch(e)) {
                ok = false;
                break;
            }
            if (batch_.size() == kBatchEpochs && !deliver()) {
                ok = false;
                break;
            }
        }
        lines.consume(p);
        return ok;
    }

    bool acceptRow(std::string_view line) {
        Epoch e;
        if (!parseRow(line.data(), line.data() + line.size(), e)) {
            fail(r_.lines, diagnose(line));
            return false;
        }
        return acceptEpoch(e);
    }

    bool acceptEpoch(const Epoch& e) {
        if (r_.rows == 0) {
            r_.firstTime = e.time_s;
            r_.firstAngle = e.angle_rad;
            r_.firstRowLine = r_.lines;
        } else {
            const double dt = e.time_s - r_.lastTime;
            if (!plainStep(dt, e.angle_rad - r_.lastAngle)) {
                if (std::string why = stepProblem(r_.lastTime, r_.lastAngle, e.time_s, e.angle_rad); !why.empty()) {
                    fail(r_.lines, std::move(why));
                    return false;
                }
            }
            r_.minDt = std::min(r_.minDt, dt);
            r_.maxDt = std::max(r_.maxDt, dt);
        }
        r_.lastTime = e.time_s;
        r_.lastAngle = e.angle_rad;
        ++r_.rows;
        batch_.push_back(e);
        return true;
    }

    /// Hands the batch over; false when an earlier chunk has failed, so this one can stop.
    bool deliver() {
        if (job_.sink && !batch_.empty()) job_.sink->consume(batch_);
        batch_.clear();
        return job_.firstFailedChunk->load(std::memory_order_relaxed) > job_.index;
    }

    void fail(std::uint64_t line, std::string what) {
        r_.problem = {line, std::move(what)};
        markFailed(*job_.firstFailedChunk, job_.index);
    }

    const ChunkJob& job_;
    ChunkResult& r_;
    std::vector<Epoch> batch_;
};

void runChunk(const ChunkJob& job, ChunkResult& result) {
    try {
        ChunkParser(job, result).run();
    } catch (const std::exception& e) {
        // A sink that throws must not take the process down from a worker thread.
        result.problem = {result.lines == 0 ? 1 : result.lines, std::string("sink failed: ") + e.what()};
        markFailed(*job.firstFailedChunk, job.index);
    }
}

/// Runs chunk 0 on the calling thread and the others on workers.
void runChunks(const std::vector<ChunkJob>& jobs, std::vector<ChunkResult>& results) {
    std::vector<std::thread> workers;
    std::vector<std::size_t> unstarted;
    for (std::size_t k = 1; k < jobs.size(); ++k) {
        try {
            workers.emplace_back(runChunk, std::cref(jobs[k]), std::ref(results[k]));
        } catch (const std::system_error&) {
            unstarted.push_back(k);  // no thread available: still correct, just slower
        }
    }
    runChunk(jobs[0], results[0]);
    for (std::size_t k : unstarted) runChunk(jobs[k], results[k]);
    for (std::thread& t : workers) t.join();
}

// ---- merging chunk results in file order ---------------------------------------------------

class Merger {
public:
    Merger(const std::string& path, std::uint64_t headerLines, CsvReadResult& out)
        : path_(path), base_(headerLines), headerLines_(headerLines), out_(out) {}

    /// False once the first error in file order has been recorded.
    bool add(const ChunkResult& r) {
        if (pendingBlank_ != 0 && r.content) return fail(pendingBlank_, "blank line inside the data");
        // The chunks were parsed apart: the step from one chunk's last row to the next
        // chunk's first is checked here, as acceptEpoch() checks every other step.
        if (r.rows > 0 && out_.rows > 0) {
            if (std::string why = stepProblem(out_.last_time_s, lastAngle_, r.firstTime, r.firstAngle); !why.empty())
                return fail(base_ + r.firstRowLine, why);
            noteDt(r.firstTime - out_.last_time_s);
        }
        if (r.problem.any()) return fail(base_ + r.problem.line, r.problem.what);
        if (r.rows > 0) {
            if (out_.rows == 0) out_.first_time_s = r.firstTime;
            out_.last_time_s = r.lastTime;
            lastAngle_ = r.lastAngle;
            out_.rows += r.rows;
            if (r.rows > 1) {
                noteDt(r.minDt);
                noteDt(r.maxDt);
            }
        }
        if (r.content) pendingBlank_ = r.trailingBlankLine ? base_ + r.trailingBlankLine : 0;
        else if (pendingBlank_ == 0 && r.trailingBlankLine) pendingBlank_ = base_ + r.trailingBlankLine;
        base_ += r.lines;
        return true;
    }

    void finish() {
        if (out_.rows == 0) {
            fail(headerLines_ + 1, "no data rows after the header");
            return;
        }
        if (out_.rows == 1) out_.min_dt_s = out_.max_dt_s = 0.0;
        else {
            out_.min_dt_s = minDt_;
            out_.max_dt_s = maxDt_;
        }
    }

private:
    void noteDt(double dt) {
        minDt_ = std::min(minDt_, dt);
        maxDt_ = std::max(maxDt_, dt);
    }

    bool fail(std::uint64_t line, const std::string& what) {
        out_.error = path_ + ":" + std::to_string(line) + ": " + what;
        return false;
    }

    const std::string& path_;
    std::uint64_t base_, headerLines_, pendingBlank_ = 0;
    double lastAngle_ = 0.0;  ///< rad, of the last row so far
    double minDt_ = std::numeric_limits<double>::infinity();
    double maxDt_ = -std::numeric_limits<double>::infinity();
    CsvReadResult& out_;
};

// ---- writing -------------------------------------------------------------------------------

/// Degrees in [0, 360) that still print below 360 at the writer's 9 decimals.
double wrappedDegrees(double rad) {
    double deg = std::fmod(rad * kRadToDeg, 360.0);
    if (deg < 0.0) deg += 360.0;
    if (deg >= 360.0 - 0.5e-9) deg = 0.0;
    return deg;
}

char* formatRow(char* p, char* end, const Epoch& e) {
    p = std::to_chars(p, end, e.time_s, std::chars_format::fixed, 6).ptr;
    *p++ = ',';
    p = std::to_chars(p, end, wrappedDegrees(e.angle_rad), std::chars_format::fixed, 9).ptr;
    *p++ = ',';
    p = std::to_chars(p, end, e.pulses).ptr;
    *p++ = '\n';
    return p;
}

/// Opens `path` as a CSV recording and reads its header; "" or the reader's message.
std::string openRecording(const std::string& path, FileDescriptor& fd, std::uint64_t& size, HeaderInfo& header) {
    // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer before the
    // regular-file check below could refuse it. It changes nothing for regular files.
    fd = FileDescriptor(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK));
    struct stat st {};
    if (fd.get() < 0 || ::fstat(fd.get(), &st) != 0) return path + ": cannot open: " + std::strerror(errno);
    if (!S_ISREG(st.st_mode)) return path + ": not a regular file";
    size = static_cast<std::uint64_t>(st.st_size);
    if (size == 0) return path + ":1: empty file";
    header = readHeader(fd.get(), size);
    if (header.problem.any()) return path + ":" + std::to_string(header.problem.line) + ": " + header.problem.what;
    return {};
}

}  // namespace

std::optional<Epoch> readCsvFirstRow(const std::string& path) {
    FileDescriptor fd(-1);
    std::uint64_t size = 0;
    HeaderInfo header;
    if (!openRecording(path, fd, size, header).empty()) return std::nullopt;
    LineWindow lines(fd.get(), header.dataBegin, size, kHeaderWindowBytes);
    std::string_view line;
    Epoch first;
    if (lines.next(line) != LineWindow::Next::Line || !parseRow(line.data(), line.data() + line.size(), first))
        return std::nullopt;
    return first;
}

CsvReadResult readCsvRecording(const std::string& path, int threads,
                               const std::function<EpochSink*(int chunk)>& makeSink, int* chunksUsed) {
    CsvReadResult result;
    if (chunksUsed) *chunksUsed = 0;
    FileDescriptor fd(-1);
    std::uint64_t size = 0;
    HeaderInfo header;
    if (std::string e = openRecording(path, fd, size, header); !e.empty()) {
        result.error = std::move(e);
        return result;
    }

    const std::vector<std::uint64_t> bounds =
        chunkBounds(fd.get(), header.dataBegin, size, std::clamp(threads, 1, kMaxThreads));
    const int chunks = static_cast<int>(bounds.size()) - 1;
    if (chunksUsed) *chunksUsed = chunks;
    std::atomic<int> firstFailedChunk{chunks};
    std::vector<ChunkJob> jobs(static_cast<std::size_t>(chunks));
    for (int k = 0; k < chunks; ++k) {
        ChunkJob& j = jobs[static_cast<std::size_t>(k)];
        j.fd = fd.get();
        j.index = k;
        j.floor = bounds[static_cast<std::size_t>(k > 0 ? k - 1 : 0)];
        j.begin = bounds[static_cast<std::size_t>(k)];
        j.end = bounds[static_cast<std::size_t>(k) + 1];
        j.sink = makeSink ? makeSink(k) : nullptr;
        j.firstFailedChunk = &firstFailedChunk;
    }
    std::vector<ChunkResult> results(static_cast<std::size_t>(chunks));
    runChunks(jobs, results);

    Merger merger(path, header.lines, result);
    for (const ChunkResult& r : results)
        if (!merger.add(r)) return result;
    merger.finish();
    return result;
}

std::string writeCsvRecording(const std::string& path, std::span<const Epoch> epochs) {
    for (std::size_t i = 0; i < epochs.size(); ++i) {
        const Epoch& e = epochs[i];
        if (!std::isfinite(e.time_s) || !std::isfinite(e.angle_rad))
            return path + ": epoch " + std::to_string(i) + " has a non-finite time or angle";
    }
    // Written beside the target and put in place complete (nf::commitFile).
    std::string refused;
    const std::string staging = stagingPathFor(path, &refused);
    if (staging.empty()) return refused;
    std::FILE* f = std::fopen(staging.c_str(), "wb");
    if (!f) return path + ": cannot create: " + std::strerror(errno);

    // A row is at most ~360 characters (a 1e308 time printed in fixed notation).
    constexpr std::size_t kBufferBytes = std::size_t{1} << 16, kRowReserve = 1024;
    std::vector<char> buffer(kBufferBytes);
    char* const begin = buffer.data();
    char* const end = begin + buffer.size();
    char* p = std::copy(kHeader.begin(), kHeader.end(), begin);
    *p++ = '\n';
    int writeErrno = 0;  // the first failure's cause; later calls may overwrite errno
    const auto drain = [&] {
        const auto n = static_cast<std::size_t>(p - begin);
        if (writeErrno == 0 && std::fwrite(begin, 1, n, f) != n) writeErrno = errno ? errno : EIO;
        p = begin;
    };
    for (const Epoch& e : epochs) {
        if (static_cast<std::size_t>(end - p) < kRowReserve) drain();
        p = formatRow(p, end, e);
    }
    drain();
    if (std::fclose(f) != 0 && writeErrno == 0) writeErrno = errno ? errno : EIO;
    if (writeErrno != 0) {
        abandonFile(staging, path);
        return path + ": write failed: " + std::strerror(writeErrno);
    }
    return commitFile(staging, path);
}

}  // namespace nf
