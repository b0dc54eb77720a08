// The device profiles shipped in resources/profiles, as the tests find them, and the SHA-256
// of a file computed by sha256sum: an independent check of the hash the program stores.
#pragma once

#include <gtest/gtest.h>

#include <QLatin1String>
#include <QProcess>
#include <QString>

namespace nf::test {

inline QString shippedProfile(const char* file) {
    return QStringLiteral(NF_TEST_DATA_DIR "/../../resources/profiles/") + QLatin1String(file);
}

inline QString sha256sum(const QString& path) {
    QProcess p;
    p.start(QStringLiteral("sha256sum"), {path});
    EXPECT_TRUE(p.waitForFinished(5000));
    return QString::fromLatin1(p.readAllStandardOutput().left(64));
}

}  // namespace nf::test
