// A turntable controller commanded over Modbus RTU (a servo drive on RS-485), behind the
// Turntable interface; its register map comes from a TurntableProfile. Each Turntable command
// becomes a short list of register writes (RATE: enable, direction, set-point, start) or reads
// (STAT?: status word, rate, position, turns, fault code), sent one request at a time by Qt's
// QModbusRtuSerialClient. Command names in commandCompleted() are those of the line protocol
// ("RATE 10.000", "STOP", "STAT?"), so the session's logic reads both drivers alike.
//
// Errors: a Modbus exception names the command, the register and the exception; a request
// unanswered after the profile's timeout and retries is reported as "turntable not answering"
// and drops what was queued behind it (as the line driver does); the port failing is a
// disconnect. While connected the status is read every poll period, which also keeps a drive's
// communication watchdog fed.
#pragma once

#include <QHash>
#include <QModbusDataUnit>
#include <QModbusRtuSerialClient>
#include <QQueue>
#include <QTimer>

#include "devices/modbus/turntable_profile.h"
#include "devices/turntable.h"

namespace nf::devices {

class ModbusTurntable : public Turntable {
    Q_OBJECT
public:
    ModbusTurntable(const QString& port, const TurntableProfile& profile, QObject* parent = nullptr);
    ~ModbusTurntable() override;

    void connectDevice() override;
    void disconnectDevice() override;
    bool isConnected() const override { return connected_; }
    QString identity() const override;
    void setRate(double rad_s) override;
    void setAcceleration(double rad_s2) override;
    void stop() override;
    void home() override;
    void moveTo(double rad) override;
    void queryStatus() override;
    TurntableStatus status() const override { return status_; }
    void setWatchdog(double seconds) override;
    QString profileName() const override { return profile_.name; }
    QString profileSha256() const override { return profile_.sha256; }

    const TurntableProfile& profile() const { return profile_; }

private:
    struct Step {
        const RegisterSpec* reg = nullptr;
        QVector<quint16> words;  ///< written; empty: read
    };
    struct Command {
        QString text;
        QVector<Step> steps;
        int next = 0;
    };
    void enqueue(Command c);
    // A command of one write, or of none when the profile has no such register (`otherwise`
    // says what then applies, for the log).
    void enqueueOptionalWrite(const QString& text, const RegisterSpec& reg, double si, const char* otherwise);
    Command statusCommand() const;
    void sendNext();
    void onReplyFinished(class QModbusReply* reply, quint64 generation);
    void fail(const QString& message, bool dropQueue);
    void finishStatus();
    void onStateChanged(QModbusDevice::State state);
    void onClientError(QModbusDevice::Error error);
    // A step that writes `si` to the register, or a message when the value does not fit it.
    [[nodiscard]] QString addWrite(Command& c, const RegisterSpec& reg, double si);
    void addSwitch(Command& c, const SwitchRegister& s, bool first);
    QString stepText(const Step& s) const;

    TurntableProfile profile_;
    QString port_;
    QModbusRtuSerialClient client_;
    QQueue<Command> queue_;
    bool inFlight_ = false;
    quint64 generation_ = 0;  // replies of an earlier connection are ignored
    bool connected_ = false;
    bool connecting_ = false;
    QTimer poll_;
    double commanded_ = 0.0;                             // rad/s of the last RATE
    QHash<const RegisterSpec*, QVector<quint16>> read_;  // words of the status read in progress
    TurntableStatus status_;
};

}  // namespace nf::devices
