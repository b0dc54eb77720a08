// Running the built northfinder-cli from a test (RUNS_CLI tests): exit code, stdout, stderr,
// and stdout as one JSON object.
#pragma once

#include <gtest/gtest.h>

#include <QByteArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStringList>

#include <functional>

namespace nf::test {

struct CliRun {
    int code = -1;  ///< -1: did not finish in time
    QByteArray out, err;
    std::string errText() const { return err.toStdString(); }
};

/// `childSetup` runs in the child before the program starts (e.g. a resource limit).
inline CliRun runCli(const QStringList& args, int timeoutMs = 60000, const std::function<void()>& childSetup = {}) {
    QProcess p;
    if (childSetup) p.setChildProcessModifier(childSetup);
    p.start(QString(NF_BIN_DIR) + "/northfinder-cli", args);
    CliRun r;
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished(2000);
        return r;
    }
    r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

/// A command that must succeed and print one JSON object (on failure the test fails, {} is returned).
inline QJsonObject runCliJson(const QStringList& args, int timeoutMs = 60000) {
    const CliRun r = runCli(args, timeoutMs);
    EXPECT_EQ(r.code, 0) << args.join(' ').toStdString() << "\nstderr: " << r.errText();
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(r.out, &error);
    EXPECT_TRUE(doc.isObject()) << args.join(' ').toStdString() << ": stdout is not one JSON object ("
                                << error.errorString().toStdString() << "):\n"
                                << r.out.toStdString();
    return doc.object();
}

}  // namespace nf::test
