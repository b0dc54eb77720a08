// A byte link to one device: a serial port, or a simulated device behind the same interface
// (the idea of QGroundControl's LinkInterface). Clients (the turntable and acquisition
// drivers) speak the wire protocol over a Link and never know which one they have.
#pragma once

#include <QByteArray>
#include <QObject>
#include <QString>

namespace nf::devices {

class Link : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;
    ~Link() override = default;

    /// Open the link; false with *error set (naming the port and the reason) on failure.
    [[nodiscard]] virtual bool open(QString* error) = 0;
    virtual void close() = 0;
    virtual bool isOpen() const = 0;
    /// Queue bytes for the device (never blocks).
    virtual void write(const QByteArray& bytes) = 0;
    /// Everything received since the last call.
    virtual QByteArray readAll() = 0;
    /// "serial /dev/ttyUSB0 @ 921600" or "simulated turntable".
    virtual QString description() const = 0;

signals:
    void readyRead();
    /// The device went away (unplugged, port error). The link is closed when this is emitted.
    void disconnected(const QString& reason);
};

}  // namespace nf::devices
