#include "devices/link/serial_link.h"

#include <QSerialPortInfo>

#include <QFileInfo>

#include "devices/logging.h"

namespace nf::devices {

QString serialPortName(const QString& path) {
    const QFileInfo info(path);
    return info.isSymLink() ? info.symLinkTarget() : path;
}

SerialLink::SerialLink(const QString& port, qint32 baud, QObject* parent) : Link(parent), name_(port), baud_(baud) {
    port_.setPortName(serialPortName(port));
    port_.setBaudRate(baud);
    port_.setDataBits(QSerialPort::Data8);
    port_.setParity(QSerialPort::NoParity);
    port_.setStopBits(QSerialPort::OneStop);
    port_.setFlowControl(QSerialPort::NoFlowControl);
    connect(&port_, &QSerialPort::readyRead, this, &Link::readyRead);
    connect(&port_, &QSerialPort::errorOccurred, this, &SerialLink::onError);
}

bool SerialLink::open(QString* error) {
    if (port_.isOpen()) return true;
    if (!port_.open(QIODevice::ReadWrite)) {
        const QString why = QStringLiteral("cannot open %1: %2").arg(name_, port_.errorString());
        qCDebug(lcLink) << why;
        if (error) *error = why;
        return false;
    }
    port_.clear();
    qCDebug(lcLink) << "opened" << description() << "(" << port_.portName() << ")";
    return true;
}

void SerialLink::close() {
    if (!port_.isOpen()) return;
    port_.close();
    qCDebug(lcLink) << "closed" << description();
}

bool SerialLink::isOpen() const { return port_.isOpen(); }

void SerialLink::write(const QByteArray& bytes) {
    if (port_.isOpen()) port_.write(bytes);
}

QByteArray SerialLink::readAll() { return port_.readAll(); }

QString SerialLink::description() const { return QStringLiteral("serial %1 @ %2").arg(name_).arg(baud_); }

void SerialLink::onError(QSerialPort::SerialPortError error) {
    // ResourceError is what an unplugged USB adapter gives; a pty whose other end closed
    // reads EIO, which Qt reports as ReadError. Either way the device is gone.
    if (error == QSerialPort::NoError || error == QSerialPort::TimeoutError) return;
    qCDebug(lcLink) << description() << "error" << error << port_.errorString();
    if (error == QSerialPort::ResourceError || error == QSerialPort::PermissionError ||
        error == QSerialPort::DeviceNotFoundError || error == QSerialPort::ReadError) {
        const QString reason = QStringLiteral("device disconnected (%1: %2)").arg(name_, port_.errorString());
        if (port_.isOpen()) port_.close();
        emit disconnected(reason);
    }
}

QStringList SerialLink::availablePorts() {
    QStringList out;
    for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) out << info.systemLocation();
    out.sort();
    return out;
}

}  // namespace nf::devices
