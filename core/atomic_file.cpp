#include "core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <random>
#include <system_error>

namespace nf {
namespace {

std::string reason(int err) { return std::generic_category().message(err); }

enum class Target { Missing, Regular, WriteInPlace, Refused };

Target classify(const std::string& path, int* err) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        *err = errno;
        return errno == ENOENT ? Target::Missing : Target::Refused;
    }
    if (S_ISREG(st.st_mode)) return Target::Regular;
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) return Target::WriteInPlace;
    *err = S_ISDIR(st.st_mode) ? EISDIR : EINVAL;
    return Target::Refused;
}

std::string temporaryBeside(const std::string& path) {
    std::random_device rd;
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, ".part-%08x", rd());
    return path + suffix;
}

// Every byte, or the first error (EINTR retried).
int writeAll(int fd, std::string_view bytes) {
    while (!bytes.empty()) {
        const ssize_t n = ::write(fd, bytes.data(), bytes.size());
        if (n < 0) {
            if (errno == EINTR) continue;
            return errno;
        }
        bytes.remove_prefix(static_cast<std::size_t>(n));
    }
    return 0;
}

std::string failed(const std::string& path, int err) { return "cannot write " + path + ": " + reason(err); }

}  // namespace

std::string stagingPathFor(const std::string& path, std::string* error) {
    int err = 0;
    switch (classify(path, &err)) {
    case Target::Missing:
    case Target::Regular: return temporaryBeside(path);
    case Target::WriteInPlace: return path;
    case Target::Refused: break;
    }
    if (error)
        *error = err == EISDIR   ? "cannot write " + path + ": it is a directory"
                 : err == EINVAL ? "cannot write " + path + ": it exists and is not a regular file"
                                 : failed(path, err);
    return {};
}

std::string commitFile(const std::string& staging, const std::string& path) {
    if (staging == path) return {};  // a device or FIFO, written in place
    const int fd = ::open(staging.c_str(), O_WRONLY | O_CLOEXEC);
    int err = fd < 0 ? errno : 0;
    if (fd >= 0) {
        if (::fsync(fd) != 0) err = errno;
        if (::close(fd) != 0 && err == 0) err = errno;
    }
    if (err == 0 && ::rename(staging.c_str(), path.c_str()) != 0) err = errno;
    if (err != 0) {
        ::unlink(staging.c_str());
        return failed(path, err);
    }
    return {};
}

void abandonFile(const std::string& staging, const std::string& path) {
    if (!staging.empty() && staging != path) ::unlink(staging.c_str());
}

std::string writeFileAtomically(const std::string& path, std::string_view bytes) {
    std::string error;
    const std::string staging = stagingPathFor(path, &error);
    if (staging.empty()) return error;
    const bool inPlace = staging == path;
    // In place: never create or truncate a device; O_NONBLOCK so a FIFO without a reader
    // fails at once (ENXIO) instead of hanging.
    const int flags = inPlace ? (O_WRONLY | O_NONBLOCK | O_CLOEXEC) : (O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC);
    const int fd = ::open(staging.c_str(), flags, 0666);
    if (fd < 0) return failed(path, errno);
    if (inPlace) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    int err = writeAll(fd, bytes);
    if (err == 0 && !inPlace && ::fsync(fd) != 0) err = errno;
    if (::close(fd) != 0 && err == 0) err = errno;
    if (err != 0) {
        abandonFile(staging, path);
        return failed(path, err);
    }
    if (!inPlace && ::rename(staging.c_str(), path.c_str()) != 0) {
        err = errno;
        abandonFile(staging, path);
        return failed(path, err);
    }
    return {};
}

}  // namespace nf
