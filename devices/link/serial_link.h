// A Link over a serial port (QSerialPort). Accepts enumerated port names ("ttyUSB0") and typed
// device paths, including pseudo-terminals ("/dev/pts/5", or a symlink to one), which port
// enumeration does not list.
#pragma once

#include <QSerialPort>

#include "devices/link/link.h"

namespace nf::devices {

/// The name QSerialPort opens for a path: a symlink (the emulator's --turntable-link PATH) is
/// resolved to the pty itself; a bare name like "ttyUSB0" is left for QSerialPort to complete.
QString serialPortName(const QString& path);

class SerialLink : public Link {
    Q_OBJECT
public:
    SerialLink(const QString& port, qint32 baud, QObject* parent = nullptr);
    [[nodiscard]] bool open(QString* error) override;
    void close() override;
    bool isOpen() const override;
    void write(const QByteArray& bytes) override;
    QByteArray readAll() override;
    QString description() const override;
    /// Device paths of the serial ports this machine enumerates ("/dev/ttyUSB0", ...), sorted.
    /// Pseudo-terminals are not enumerated: type their path.
    static QStringList availablePorts();

private:
    void onError(QSerialPort::SerialPortError error);
    QSerialPort port_;
    QString name_;
    qint32 baud_;
};

}  // namespace nf::devices
