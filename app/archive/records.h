// What the archive stores about a session and its results, as plain values. Numbers are SI
// (rad, s, rad/s); the edges convert. Schema and rules: docs/archive.md.
#pragma once

#include <QDateTime>
#include <QString>

#include <cstdint>
#include <optional>

#include "core/acquisition_plan.h"
#include "core/params.h"

namespace nf::archive {

/// Running while samples may still arrive; every other state is final.
enum class SessionState { Running, Done, Failed, Aborted, Interrupted };

/// "Running", "Done", ... (the text stored in the database and shown to people).
QString stateName(SessionState state);
std::optional<SessionState> stateFromName(const QString& name);

/// Which calibration was loaded: enough to tell later whether a file is the same one.
struct CalibrationIdentity {
    QString name;    ///< turntable name or file name
    QString sha256;  ///< SHA-256 of the file's bytes, 64 lowercase hex digits; empty: none loaded
    QString json;    ///< the calibration file's text, kept so that a reprocess can reuse it
    bool operator==(const CalibrationIdentity&) const = default;
};

/// A device profile a session ran with (the board's frame profile, the turntable's register
/// map): its name and the SHA-256 of its file. Kept in the instrument_json column, so it has
/// no column of its own; empty: the built-in protocol.
struct ProfileIdentity {
    QString name;
    QString sha256;
    bool isEmpty() const { return name.isEmpty() && sha256.isEmpty(); }
    bool operator==(const ProfileIdentity&) const = default;
};

/// One measurement session. createSession() reads the operator's fields; the archive assigns
/// id, and uuid / createdUtc unless they are given.
struct SessionRecord {
    // Assigned or maintained by the archive.
    qint64 id = 0;
    QString uuid;           ///< without braces
    QDateTime createdUtc;   ///< millisecond precision
    QDateTime finishedUtc;  ///< invalid while Running and for Interrupted sessions
    SessionState state = SessionState::Running;
    QString failureReason;   ///< Failed / Aborted / Interrupted: why
    qint64 sampleCount = 0;  ///< raw samples recorded so far (read only)

    // Set up by the operator and the devices.
    QString siteName;
    double latitude_rad = 0.0;
    QString stationId;  ///< station or survey mark id, optional
    QString operatorName;
    QString notes;
    AcquisitionPlan plan;  ///< the acquisition asked for (duration: whole session)
    Instrument instrument;
    CalibrationIdentity calibration;
    QString turntableIdentity;
    QString boardIdentity;
    ProfileIdentity gyroProfile;                ///< the board's frame profile (empty: the built-in frame)
    ProfileIdentity turntableProfile;           ///< the turntable's profile (empty: the built-in line protocol)
    QString source = QStringLiteral("device");  ///< "device", "simulator", ...
};

/// One estimate of a session. Never overwritten: a reprocess adds another.
struct ResultRecord {
    qint64 id = 0;                               ///< assigned by addResult()
    qint64 sessionId = 0;                        ///< assigned by addResult()
    QString uuid;                                ///< stable across archives; assigned by addResult() unless given
    QDateTime createdUtc;                        ///< assigned by addResult() unless given
    QString label = QStringLiteral("live");      ///< "live", "reprocess", ...
    QString optionsJson = QStringLiteral("{}");  ///< the options that produced it (a JSON object)
    bool compensated = false;
    double azimuth_rad = 0.0;
    double sigma_rad = 0.0;
    double earthRateRatio = 0.0;
    double residualRms_rad = 0.0;
    qint64 samples = 0;  ///< increments used
    double turns = 0.0;
    qint64 droppedSamples = 0;   ///< frames lost on the link (sequence gaps)
    double rateStability = 0.0;  ///< relative table-rate variation, std/mean
    double tilt_rad = 0.0;       ///< level tilt magnitude during acquisition
    /// When compensated: the uncompensated estimate of the same data, reported beside it.
    std::optional<double> uncompensatedAzimuth_rad;
    std::optional<double> uncompensatedSigma_rad;
};

/// One line of listSessions().
struct SessionSummary {
    qint64 id = 0;
    QString uuid;
    QDateTime createdUtc;
    QString siteName;
    QString stationId;
    QString notes;  ///< the operator's notes (the archive browser filters on them)
    SessionState state = SessionState::Running;
    qint64 sampleCount = 0;
    qint64 resultCount = 0;
    std::optional<double> azimuth_rad;  ///< of the latest result, if any
    std::optional<double> sigma_rad;
    bool compensated = false;  ///< of the latest result
};

}  // namespace nf::archive
