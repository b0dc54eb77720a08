// Recordings are read from regular files only: opening a FIFO with no writer blocks forever,
// and a device or directory is never a recording.
#pragma once

#include <sys/stat.h>

#include <string>

namespace nf {

/// "" when `path` (symlinks followed) is a regular file, otherwise why it cannot be a recording.
inline std::string notARegularFile(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0 || S_ISREG(st.st_mode)) return {};  // a missing file: the open says so
    const char* what = S_ISFIFO(st.st_mode) ? "a FIFO" : S_ISDIR(st.st_mode) ? "a directory" : "a device or socket";
    return path + ": not a regular file (it is " + what + "; a recording must be a file)";
}

}  // namespace nf
