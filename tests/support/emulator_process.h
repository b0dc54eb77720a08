// `northfinder-cli emulate` as a child process of a test (RUNS_CLI tests): its turntable,
// acquisition board and GNSS receiver on pseudo-terminals whose links live in a temporary
// directory; ready() once the emulator has announced the board's pty.
#pragma once

#include <QProcess>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>

#include "qt_wait.h"

namespace nf::test {

class EmulatorProcess {
public:
    /// `args` after the links (--turntable-link, --gyro-link, and --gnss-link when `withGnss`).
    explicit EmulatorProcess(const QStringList& args, bool withGnss = false) {
        qtApp();
        turntable_ = dir_.filePath("turntable");
        gyro_ = dir_.filePath("gyro");
        QStringList all{"emulate", "--turntable-link", turntable_, "--gyro-link", gyro_};
        if (withGnss) {
            gnss_ = dir_.filePath("gnss");
            all << "--gnss-link" << gnss_;
        }
        process_.setProcessChannelMode(QProcess::SeparateChannels);
        process_.start(QString(NF_BIN_DIR) + "/northfinder-cli", all + args);
        ready_ = process_.waitForStarted(5000) && waitFor([this] { return output().contains("gyro: "); }, 5000);
    }
    ~EmulatorProcess() { end(); }
    EmulatorProcess(const EmulatorProcess&) = delete;
    EmulatorProcess& operator=(const EmulatorProcess&) = delete;

    /// Stop it (SIGTERM) and return everything it printed.
    QString end() {
        if (process_.state() != QProcess::NotRunning) {
            process_.terminate();
            if (!process_.waitForFinished(3000)) process_.kill();
        }
        return output();
    }
    /// The instrument of the protocol tests: azimuth 123°, ARW 0.003°/√h, exit after 60 s.
    static QStringList protocolTestInstrument() {
        return {"--azimuth", "123", "--arw", "0.003", "--exit-after", "60"};
    }

    /// Everything it printed on stdout so far.
    QString output() {
        out_ += QString::fromUtf8(process_.readAllStandardOutput());
        return out_;
    }
    bool ready() const { return ready_; }
    QString turntable() const { return turntable_; }
    QString gyro() const { return gyro_; }
    QString gnss() const { return gnss_; }

private:
    QTemporaryDir dir_;
    QProcess process_;
    QString turntable_, gyro_, gnss_, out_;
    bool ready_ = false;
};

}  // namespace nf::test
