// A frame-profile file as the application holds it: the validated profile plus what names
// it in settings, archives and reports (its file, its name, the SHA-256 of its bytes).
#pragma once

#include <QString>

#include "devices/protocol/frame_profile.h"

namespace nf::devices {

struct GyroProfile {
    QString path;    ///< the file it was read from
    QString name;    ///< the profile's "name"
    QString sha256;  ///< hex digest of the file's bytes: the exact profile a session used
    protocol::FrameProfile frame;
};

/// Profiles are small; a file larger than this is not one.
inline constexpr qint64 kMaxGyroProfileBytes = 1 << 20;

/// "" and the profile, or a message naming the file and the problem (unreadable, too large,
/// not a valid profile: the parser's message). `out` is unchanged on error.
[[nodiscard]] QString loadGyroProfile(const QString& path, GyroProfile& out);

}  // namespace nf::devices
