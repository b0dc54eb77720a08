// Recording one run into the archive as it happens: the session is created when the run
// starts, its samples are stored as they arrive (a crash loses at most about a second; the
// next start finds the session Interrupted, with its data), and at the end the result and
// the final state. Nothing is kept in memory but the mean level tilt, so a run of any length
// records in bounded memory. One recorder per archive session: the station and the CLI's
// find use one, a calibration (one session per direction) two.
#pragma once

#include <QString>

#include <optional>
#include <span>

#include "app/archive/archive.h"
#include "app/archive/result_from_find.h"
#include "app/session/session_controller.h"

namespace nf::runs {

class SessionRecorder {
public:
    /// `archive` may be null or closed: the recorder then records nothing (and says nothing).
    explicit SessionRecorder(archive::Archive* archive = nullptr) : archive_(archive) {}
    void setArchive(archive::Archive* archive) { archive_ = archive; }

    /// Start again: no session, no tilt.
    void reset();
    /// Create the archive session (after reset()); "" or why it was refused, in the archive's
    /// words (the run goes on unrecorded). "" also when there is no open archive.
    [[nodiscard]] QString begin(const archive::SessionRecord& record);
    /// The archive id of the session (also once finished); 0 when it is not recorded.
    qint64 id() const { return id_; }
    /// The session exists and has not been finished.
    bool recording() const { return open_; }

    /// Samples as they arrive: into the mean tilt, and to the archive when recording.
    /// "" or the archive's error (the run goes on; the session's data may be incomplete).
    [[nodiscard]] QString append(std::span<const Sample> samples);
    /// Mean level tilt over the samples appended since reset(), rad.
    double meanTilt() const { return tilt_.value(); }

    /// Flush, store `result` when given, and end the session in `state`; "" or every error,
    /// joined by "; ". Does nothing when not recording; afterwards the recorder is not.
    [[nodiscard]] QString finish(archive::SessionState state, const QString& reason,
                                 const std::optional<archive::ResultRecord>& result = std::nullopt);
    /// The same for a finished north-finding session: its live result (when valid) with the
    /// mean tilt, its reason.
    [[nodiscard]] QString finish(const session::SessionOutcome& outcome, archive::SessionState state);

private:
    archive::Archive* archive_;
    qint64 id_ = 0;
    bool open_ = false;
    archive::TiltMean tilt_;
};

}  // namespace nf::runs
