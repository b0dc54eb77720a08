#include "app/station/gyro_characterisation.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QFile>
#include <QFileInfo>
#include <QLocale>
#include <QThread>

#include <algorithm>
#include <cmath>

#include "app/archive/archive.h"
#include "app/station/logging.h"
#include "core/epoch_builder.h"
#include "core/find_pipeline.h"
#include "core/recording/binary_recording.h"
#include "core/recording/csv_recording.h"
#include "core/recording/sample_record.h"

namespace nf::op {
namespace {

// Reading is nearly all of the time; the Allan deviation and its fit take the rest.
constexpr double kReadShare = 0.9;

// The messages' translation context (characterise() is a free function).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(nf::op::Characterisation)
};

struct EpochCollector : EpochSink {
    std::vector<Epoch>* epochs = nullptr;
    void consume(std::span<const Epoch> e) override { epochs->insert(epochs->end(), e.begin(), e.end()); }
};

// One recording's epochs, site and instrument; "" or the problem (without the file name).
// fraction(f) reports the part of this file read and returns false to cancel.
QString readRecording(const QString& path, const CharacterisationSetup& setup, std::vector<Epoch>& epochs, Site& site,
                      Instrument& instrument, const std::function<bool(double)>& fraction) {
    const std::optional<RecordingKind> kind = recordingKindOf(path.toStdString());
    if (!kind) return Text::tr("not a recording (expected a binary .nfr or a .csv file)");
    if (*kind == RecordingKind::Csv) {
        if (!setup.csv) return Text::tr("a CSV recording carries no instrument; expected a binary .nfr recording");
        instrument = setup.csv->instrument;
        site = setup.csv->site;
        if (setup.latitude_rad) site.latitude_rad = *setup.latitude_rad;
        EpochCollector sink;
        sink.epochs = &epochs;
        const CsvReadResult r = readCsvRecording(path.toStdString(), 1, [&](int) -> EpochSink* { return &sink; });
        if (!r.ok()) return QString::fromStdString(r.error);
        return fraction(1.0) ? QString() : characterisationCancelled();
    }
    BinaryRecordingReader reader;
    if (std::string e = reader.open(path.toStdString()); !e.empty()) return QString::fromStdString(e);
    site = reader.header().site;
    if (setup.latitude_rad) site.latitude_rad = *setup.latitude_rad;
    instrument = reader.header().instrument;
    const double bytes = std::max<double>(1.0, static_cast<double>(QFileInfo(path).size()));
    std::vector<Sample> samples, block;
    while (reader.readBlock(block)) {
        samples.insert(samples.end(), block.begin(), block.end());
        const double done = static_cast<double>(reader.samplesRead() * kSampleRecordBytes) / bytes;
        if (!fraction(std::min(done, 1.0))) return characterisationCancelled();
    }
    if (!reader.error().empty()) return QString::fromStdString(reader.error());
    EpochBuilder builder(instrument.counts_per_turn);
    epochs = builder.convert(samples);
    return {};
}

// The part every source shares: the joined rate integral to its Allan deviation and fit.
QString finishCharacterisation(const std::vector<double>& angle, double tau0, const QString& sha256,
                               const QStringList& files, Characterisation& out,
                               const std::function<bool(double)>& report) {
    const double duration = angle.empty() ? 0.0 : static_cast<double>(angle.size() - 1) * tau0;
    std::vector<AllanPoint> points = overlappingAllanDeviation(angle, tau0);
    if (points.size() < 4)
        return Text::tr("the recordings are too short for an Allan deviation (%1 s; at least about %2 s are needed)")
            .arg(duration, 0, 'f', 1)
            .arg(64.0 * tau0, 0, 'g', 3);
    if (!report(0.95)) return characterisationCancelled();
    Characterisation c;
    c.fit = fitAllan(points);
    // The fitted points carry the edf of the noise the fit found, hence the plot's band.
    c.points = c.fit.points.empty() ? std::move(points) : c.fit.points;
    c.duration_s = duration;
    c.sha256 = sha256;
    c.files = files;
    out = std::move(c);
    report(1.0);
    qCDebug(runs::lcStation) << "characterisation of" << files << ":" << out.duration_s << "s, sha256" << out.sha256;
    return {};
}

}  // namespace

double fittedAllanTerm(AllanTerm term, const AllanFit& fit, double tau_s) {
    switch (term) {
    case AllanTerm::AngleRandomWalk: return fit.arw.value / std::sqrt(tau_s);
    case AllanTerm::BiasInstability: return kFlickerAllanFloor * fit.biasInstability.value;
    case AllanTerm::RateRandomWalk: return fit.rateRandomWalk.value * std::sqrt(tau_s / 3.0);
    }
    return 0.0;
}

QString characterisationCancelled() { return Text::tr("cancelled"); }

QString characterise(const QStringList& files, const CharacterisationSetup& setup, Characterisation& out,
                     const CharacterisationProgress& progress) {
    if (files.isEmpty()) return Text::tr("no recordings given");
    auto report = [&](double f) { return !progress || progress(std::clamp(f, 0.0, 1.0)); };
    std::vector<double> angle;
    double tau0 = 0.0;
    QCryptographicHash hash(QCryptographicHash::Sha256);
    const double n = static_cast<double>(files.size());
    for (int i = 0; i < files.size(); ++i) {
        const QString& file = files[i];
        std::vector<Epoch> epochs;
        Site site;
        Instrument instrument;
        const QString e = readRecording(file, setup, epochs, site, instrument,
                                        [&](double f) { return report(kReadShare * (i + f) / n); });
        if (e == characterisationCancelled()) return e;
        if (!e.isEmpty()) return QStringLiteral("'%1': %2").arg(file, e);
        if (std::string v = validate(site); !v.empty())
            return QStringLiteral("'%1': %2").arg(file, QString::fromStdString(v));
        const GyroRecord rec = gyroRecord(epochs, site, instrument);
        if (!rec.problem.empty()) return QStringLiteral("'%1': %2").arg(file, QString::fromStdString(rec.problem));
        if (tau0 > 0 && std::abs(rec.tau0 / tau0 - 1.0) > 1e-6)
            return Text::tr("'%1' has another sample rate than the first recording").arg(file);
        tau0 = rec.tau0;
        const double offset = angle.empty() ? 0.0 : angle.back() - rec.angle.front();
        for (double a : rec.angle) angle.push_back(a + offset);
        QFile f(file);
        if (!f.open(QIODevice::ReadOnly) || !hash.addData(&f))
            return Text::tr("'%1': cannot be read again for its checksum").arg(file);
    }
    if (!report(kReadShare)) return characterisationCancelled();
    return finishCharacterisation(angle, tau0, QString::fromLatin1(hash.result().toHex()), files, out, report);
}

QString characteriseArchivedSession(const QString& archivePath, qint64 sessionId, Characterisation& out,
                                    const CharacterisationProgress& progress) {
    auto report = [&](double f) { return !progress || progress(std::clamp(f, 0.0, 1.0)); };
    const QString name = archivedSessionName(sessionId);
    archive::Archive archive;  // made in this thread, so its connection belongs to this thread
    archive::OpenOptions options;
    options.createIfMissing = false;
    options.readOnly = true;  // characterising never writes
    if (QString e = archive.open(archivePath, options); !e.isEmpty()) return e;
    const std::optional<archive::SessionRecord> session = archive.session(sessionId);
    if (!session) return Text::tr("%1 cannot be read: %2").arg(name, archive.lastError());
    if (session->sampleCount == 0) return Text::tr("%1 has no raw samples to characterise").arg(name);
    std::vector<Sample> samples;
    if (QString e = archive.readSamples(sessionId, samples); !e.isEmpty()) return QStringLiteral("%1: %2").arg(name, e);
    if (!report(0.5 * kReadShare)) return characterisationCancelled();
    Site site;
    site.name = session->siteName.toStdString();
    site.latitude_rad = session->latitude_rad;
    if (std::string v = validate(site); !v.empty())
        return QStringLiteral("%1: %2").arg(name, QString::fromStdString(v));
    EpochBuilder builder(session->instrument.counts_per_turn);
    const GyroRecord rec = gyroRecord(builder.convert(samples), site, session->instrument);
    if (!rec.problem.empty()) return QStringLiteral("%1: %2").arg(name, QString::fromStdString(rec.problem));
    QByteArray bytes(static_cast<qsizetype>(samples.size() * kSampleRecordBytes), Qt::Uninitialized);
    encodeSampleRecords(samples, reinterpret_cast<unsigned char*>(bytes.data()));
    const QString sha256 = archive::Archive::sha256Hex(bytes);
    if (!report(kReadShare)) return characterisationCancelled();
    return finishCharacterisation(rec.angle, rec.tau0, sha256, {name}, out, report);
}

QString archivedSessionName(qint64 sessionId) { return Text::tr("archived session #%1").arg(sessionId); }

QString archivedSessionChoices(const QString& archivePath, QList<ArchivedSessionChoice>& out) {
    archive::Archive archive;
    archive::OpenOptions options;
    options.createIfMissing = false;
    options.readOnly = true;
    if (QString e = archive.open(archivePath, options); !e.isEmpty()) return e;
    QList<ArchivedSessionChoice> choices;
    for (const archive::SessionSummary& s : archive.listSessions()) {
        ArchivedSessionChoice c;
        c.id = s.id;
        c.samples = s.sampleCount;
        c.label = Text::tr("#%1  %2  %3  (%4 samples)")
                      .arg(s.id)
                      .arg(QLocale().toString(s.createdUtc.toLocalTime(), QLocale::ShortFormat), s.siteName)
                      .arg(s.sampleCount);
        choices.push_back(c);
    }
    if (!archive.lastError().isEmpty()) return archive.lastError();
    out = std::move(choices);
    return {};
}

CharacterisationRunner::CharacterisationRunner(QObject* parent) : QObject(parent) {
    qRegisterMetaType<nf::op::Characterisation>();
}

CharacterisationRunner::~CharacterisationRunner() {
    if (!worker_) return;
    cancel_ = true;
    worker_->wait();
    delete worker_;
}

QString CharacterisationRunner::start(const QStringList& files, const CharacterisationSetup& setup) {
    if (files.isEmpty()) return tr("no recordings given");
    return startJob([files, setup](Characterisation& result, const CharacterisationProgress& progress) {
        return characterise(files, setup, result, progress);
    });
}

QString CharacterisationRunner::startArchivedSession(const QString& archivePath, qint64 sessionId) {
    if (archivePath.isEmpty()) return tr("no archive is set");
    return startJob([archivePath, sessionId](Characterisation& result, const CharacterisationProgress& progress) {
        return characteriseArchivedSession(archivePath, sessionId, result, progress);
    });
}

QString CharacterisationRunner::startJob(Job job) {
    if (worker_) return tr("a characterisation is already running");
    cancel_ = false;
    worker_ = QThread::create([this, job = std::move(job)] {
        double shown = -1.0;
        Characterisation result;
        const QString error = job(result, [this, &shown](double f) {
            // About a hundred steps: more would only flood the window's event queue.
            if (f - shown >= 0.01 || f >= 1.0) {
                shown = f;
                QMetaObject::invokeMethod(
                    this, [this, f] { emit progress(f); }, Qt::QueuedConnection);
            }
            return !cancel_.load();
        });
        QMetaObject::invokeMethod(
            this, [this, error, result] { onWorkerDone(error, result); }, Qt::QueuedConnection);
    });
    worker_->start();
    return {};
}

void CharacterisationRunner::cancel() { cancel_ = true; }

void CharacterisationRunner::onWorkerDone(const QString& error, const Characterisation& result) {
    worker_->wait();
    delete worker_;
    worker_ = nullptr;
    // A cancel that came after the last progress check still discards the result: the
    // operator asked for nothing to change.
    if (error == characterisationCancelled() || cancel_) emit cancelled();
    else if (!error.isEmpty()) emit failed(error);
    else emit succeeded(result);
}

}  // namespace nf::op
