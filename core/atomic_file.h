// Writing an output file (exports, reports, calibration files, recordings) so that it is
// complete or absent, never partial, and never at the cost of something that is not a file.
#pragma once

#include <string>
#include <string_view>

namespace nf {

/// Write `bytes` to `path` completely, or report why not ("" on success). A new file or a
/// regular file is written beside the target, flushed to disk (fsync) with every write
/// checked, then renamed over it: a full disk or a crash leaves the old file or none, never a
/// partial one, and the temporary is removed. A target that exists and is not a regular file
/// (a device such as /dev/full, a FIFO, a socket) is never replaced by a file: a character
/// device or a FIFO is written in place, opened without blocking, and anything else is refused.
/// Messages name the file and the system's reason ("No space left on device", "File too large").
[[nodiscard]] std::string writeFileAtomically(const std::string& path, std::string_view bytes);

/// For writers that stream (recordings): where to write before commitFile(), i.e. a temporary
/// beside a regular or new target, or the target itself when it is a device or a FIFO; ""
/// with *error set when the target may not be written at all.
std::string stagingPathFor(const std::string& path, std::string* error);
/// Finish a streamed write begun at stagingPathFor(path): flush (fsync) and rename the
/// temporary over the target. On failure the temporary is removed. "" or why.
[[nodiscard]] std::string commitFile(const std::string& staging, const std::string& path);
/// Give up a streamed write: remove the temporary (never the target's device).
void abandonFile(const std::string& staging, const std::string& path);

}  // namespace nf
