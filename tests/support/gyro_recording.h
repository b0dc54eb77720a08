// Test helper: a simulated gyro recording on the turning table written as a .nfr file, with
// its truth in the header, for the characterisation tests.
#pragma once

#include <gtest/gtest.h>

#include <QCryptographicHash>
#include <QFile>
#include <QString>
#include <QStringList>

#include <string>

#include "core/recording/binary_recording.h"
#include "core/simulator.h"
#include "session.h"

namespace nf::test {

/// The paper's geometry with a gyro of this ARW (deg/sqrt(h)), duration_s long.
inline SimulationConfig gyroRecordingConfig(double arwDegSqrtH, double duration_s, std::uint64_t seed) {
    SimulationConfig c = paperSession(120.0, duration_s);
    c.gyro.arw_rad_sqrt_s = arwDegSqrtH * kDegToRad / 60.0;
    c.instrument.arw_rad_sqrt_s = c.gyro.arw_rad_sqrt_s;
    c.seed = seed;
    return c;
}

/// Write the simulation of `c` to `path`; false (after a gtest failure) when it cannot.
inline bool writeGyroRecording(const QString& path, const SimulationConfig& c) {
    RecordingHeader h;
    h.created_utc = "2026-12-17T10:00:00Z";
    h.source = "simulator";
    h.site = c.site;
    h.instrument = c.instrument;
    h.truth = c;
    const std::string e = writeBinaryRecording(path.toStdString(), h, simulate(c));
    EXPECT_TRUE(e.empty()) << e;
    return e.empty();
}

/// The SHA-256 of the files' bytes in order, hex: the independent check of the checksum.
inline QString sha256Of(const QStringList& files) {
    QCryptographicHash h(QCryptographicHash::Sha256);
    for (const QString& f : files) {
        QFile file(f);
        EXPECT_TRUE(file.open(QIODevice::ReadOnly)) << f.toStdString();
        h.addData(file.readAll());
    }
    return QString::fromLatin1(h.result().toHex());
}

}  // namespace nf::test
