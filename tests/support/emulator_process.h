// `northfinder-cli emulate` in a process of its own for the pty tests: both instruments on
// links in a temporary directory (the simulated azimuth 123 deg, ARW 0.003 deg/sqrt(h), exit
// after 60 s at the latest), extra options appended; ended by SIGTERM.
#pragma once

#include <QProcess>
#include <QStringList>
#include <QTemporaryDir>

#include "qt_wait.h"

namespace nf::test {

class EmulatorProcess {
public:
    explicit EmulatorProcess(const QStringList& extra) {
        qtApp();
        turntable_ = dir_.filePath("turntable");
        gyro_ = dir_.filePath("gyro");
        QStringList args{"emulate", "--turntable-link", turntable_, "--gyro-link", gyro_, "--azimuth", "123", "--arw",
                         "0.003",   "--exit-after",     "60"};
        args += extra;
        process_.setProcessChannelMode(QProcess::SeparateChannels);
        process_.start(QString(NF_BIN_DIR) + "/northfinder-cli", args);
        ready_ = process_.waitForStarted(5000) && waitFor([this] { return output().contains("gyro: "); }, 5000);
    }
    ~EmulatorProcess() { end(); }
    /// Stop it (SIGTERM) and return everything it printed.
    QString end() {
        if (process_.state() != QProcess::NotRunning) {
            process_.terminate();
            if (!process_.waitForFinished(3000)) process_.kill();
        }
        return output();
    }
    /// What it printed so far.
    QString output() {
        out_ += QString::fromUtf8(process_.readAllStandardOutput());
        return out_;
    }
    bool ready() const { return ready_; }
    QString turntable() const { return turntable_; }
    QString gyro() const { return gyro_; }

private:
    QTemporaryDir dir_;
    QProcess process_;
    QString turntable_, gyro_, out_;
    bool ready_ = false;
};

}  // namespace nf::test
