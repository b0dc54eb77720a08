// Gyro characterisation from recordings, shared by `northfinder-cli characterize` and the
// GUI's Tools ▸ Characterise gyro: the recordings are read (.nfr, or CSV with the instrument
// the caller supplies), each one's gyro rate integral is formed (core/allan_deviation.h), the
// integrals are joined end to end (each continues from the last value of the one before) and
// the overlapping Allan deviation and its fitted noise figures are computed. The SHA-256 of
// the recordings' bytes, in order, names what was characterised.
//
// CharacterisationRunner does the same on a worker thread with progress and cancel, so that
// a window stays responsive over an hour-long recording.
#pragma once

#include <QMetaType>
#include <QObject>
#include <QList>
#include <QStringList>

#include <atomic>
#include <functional>
#include <optional>
#include <vector>

#include "core/allan_deviation.h"
#include "core/params.h"

class QThread;

namespace nf::op {

/// What a CSV recording (which carries no header) was made with.
struct CsvContext {
    Site site;
    Instrument instrument;
};

struct CharacterisationSetup {
    std::optional<double> latitude_rad;  ///< overrides every recording's latitude
    std::optional<CsvContext> csv;       ///< nullopt: CSV recordings are refused
};

struct Characterisation {
    std::vector<AllanPoint> points;  ///< octave-spaced, SI
    AllanFit fit;                    ///< SI
    double duration_s = 0.0;         ///< of the joined rate integral
    QString sha256;                  ///< hex, of the files' bytes in the order given
    QStringList files;
};

/// The fitted lines of an Allan plot, each one term of fitAllan()'s model.
enum class AllanTerm { AngleRandomWalk, BiasInstability, RateRandomWalk };

/// That term's Allan deviation at tau (rad/s): N/sqrt(tau), 0.664*B, K*sqrt(tau/3); 0 when
/// the fit has no such term.
double fittedAllanTerm(AllanTerm term, const AllanFit& fit, double tau_s);

/// Progress in [0, 1]; returning false cancels.
using CharacterisationProgress = std::function<bool(double fraction)>;

/// "" and `out` filled, or a message naming the file and the problem ("cancelled" when the
/// progress callback said so); `out` is left as it was on any error.
[[nodiscard]] QString characterise(const QStringList& files, const CharacterisationSetup& setup, Characterisation& out,
                                   const CharacterisationProgress& progress = {});

/// The same from a session in the archive file at `archivePath`: its raw samples, read with a
/// read-only connection of the calling thread's own, and its site and instrument. The hash is
/// of the samples as the archive stores them (32-byte records, in order); `files` names the
/// session. A session that does not exist, or has no samples, is refused with a message.
[[nodiscard]] QString characteriseArchivedSession(const QString& archivePath, qint64 sessionId, Characterisation& out,
                                                  const CharacterisationProgress& progress = {});

/// A session a characterisation can be taken from: one line of the archive's list.
struct ArchivedSessionChoice {
    qint64 id = 0;
    QString label;  ///< "#12  2026-12-17 10:00  Pillar 3  (600 s, 600000 samples)"
    qint64 samples = 0;
};

/// The archive's sessions, newest first, through a read-only connection; "" or why not.
[[nodiscard]] QString archivedSessionChoices(const QString& archivePath, QList<ArchivedSessionChoice>& out);

/// How characteriseArchivedSession() names a session in Characterisation::files.
QString archivedSessionName(qint64 sessionId);

/// The message characterise() returns when cancelled.
QString characterisationCancelled();

/// characterise() on a worker thread. Signals arrive in the thread that owns the runner.
class CharacterisationRunner : public QObject {
    Q_OBJECT
public:
    explicit CharacterisationRunner(QObject* parent = nullptr);
    ~CharacterisationRunner() override;  ///< cancels a run under way and waits for it

    /// "" or why it did not start (one is running, no files).
    [[nodiscard]] QString start(const QStringList& files, const CharacterisationSetup& setup);
    /// The same from an archived session (characteriseArchivedSession()).
    [[nodiscard]] QString startArchivedSession(const QString& archivePath, qint64 sessionId);
    /// The run ends with cancelled() (not succeeded()), however far it had got.
    void cancel();
    bool isRunning() const { return worker_ != nullptr; }

signals:
    void progress(double fraction);
    void succeeded(const nf::op::Characterisation& result);
    void failed(const QString& message);
    void cancelled();

private:
    using Job = std::function<QString(Characterisation&, const CharacterisationProgress&)>;
    [[nodiscard]] QString startJob(Job job);
    void onWorkerDone(const QString& error, const nf::op::Characterisation& result);

    QThread* worker_ = nullptr;
    std::atomic<bool> cancel_{false};
};

}  // namespace nf::op

Q_DECLARE_METATYPE(nf::op::Characterisation)
