#include "devices/gyro_profile.h"

#include <QCryptographicHash>
#include <QFile>

namespace nf::devices {

QString loadGyroProfile(const QString& path, GyroProfile& out) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return QStringLiteral("gyro profile %1: cannot read it (%2)").arg(path, file.errorString());
    if (file.size() > kMaxGyroProfileBytes)
        return QStringLiteral("gyro profile %1: %2 bytes is too large for a profile").arg(path).arg(file.size());
    const QByteArray bytes = file.readAll();
    GyroProfile p;
    if (const std::string e = protocol::parseFrameProfile(bytes.toStdString(), p.frame); !e.empty())
        return QStringLiteral("gyro profile %1: %2").arg(path, QString::fromStdString(e));
    p.path = path;
    p.name = QString::fromStdString(p.frame.name);
    p.sha256 = QString::fromLatin1(QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex());
    out = std::move(p);
    return {};
}

}  // namespace nf::devices
