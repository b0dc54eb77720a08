// The device end of a pseudo-terminal, for the emulator: openpty() gives a master (ours) and
// a slave (/dev/pts/N, which the application opens as a serial port); a symlink at a chosen
// path points to the slave so that tests and users have a stable name. Raw mode, non-blocking,
// driven by a QSocketNotifier; writes are buffered and drained as the kernel accepts them.
#pragma once

#include <QByteArray>
#include <QObject>
#include <QSocketNotifier>
#include <QString>

#include <memory>

namespace nf::devices {

class PtyEndpoint : public QObject {
    Q_OBJECT
public:
    explicit PtyEndpoint(QObject* parent = nullptr);
    ~PtyEndpoint() override;

    /// Create the pty and the symlink `linkPath` (replacing an old symlink, never a regular
    /// file); an empty `linkPath` makes no symlink. Returns "" or an error naming the path and
    /// the reason.
    [[nodiscard]] QString open(const QString& linkPath);
    /// Remove the symlink and close the pty: the application sees the device vanish.
    void close();
    bool isOpen() const { return master_ >= 0; }
    QString slavePath() const { return slave_; }
    QString linkPath() const { return link_; }

    void write(const QByteArray& bytes);
    /// Bytes queued but not yet accepted by the kernel.
    qsizetype pending() const { return out_.size(); }

signals:
    void received(const QByteArray& bytes);

private:
    void onReadable();
    void onWritable();
    void drain();

    int master_ = -1;
    int slaveKeep_ = -1;  // kept open so the pty survives while no client has it open
    QString slave_, link_;
    QByteArray out_;
    std::unique_ptr<QSocketNotifier> readNotifier_, writeNotifier_;
};

}  // namespace nf::devices
