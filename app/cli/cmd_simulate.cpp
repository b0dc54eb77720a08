#include <QCommandLineParser>
#include <QDateTime>

#include <vector>

#include "cli_common.h"
#include "commands.h"
#include "core/epoch_builder.h"
#include "core/find_pipeline.h"
#include "core/recording/binary_recording.h"
#include "core/recording/csv_recording.h"
#include "core/simulator.h"
#include "core/units.h"

namespace nf::cli {

int runSimulate(const QStringList& args) {
    QCommandLineParser p;
    addSiteOptions(p);
    addInstrumentOptions(p);
    addSimulationOptions(p);
    p.addOption(QCommandLineOption("calibration", "Simulate this encoder error (a calibration file, JSON).", "file"));
    p.addOption(QCommandLineOption("out", "Recording to write: .nfr (binary) or .csv.", "file"));
    if (!parseOrHelp(p, "simulate", args, "Simulate a north-finding session and write the recording.")) return 0;
    if (!p.positionalArguments().isEmpty())
        throw UsageError{QStringLiteral("unexpected argument '%1'").arg(p.positionalArguments().first())};
    if (!p.isSet("out")) throw UsageError{"--out FILE is required"};
    const QString out = p.value("out");
    const auto kind = recordingKindOf(out.toStdString());
    if (!kind) throw UsageError{QStringLiteral("--out: '%1' must end in .nfr or .csv").arg(out)};

    const SimulationConfig config = readSimulationConfig(p, /*calibrationIsTruth=*/true);

    RecordingHeader header;
    header.created_utc = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
    header.source = "simulator";
    header.site = config.site;
    header.instrument = config.instrument;
    header.truth = config;

    Simulator sim(config);
    std::vector<Sample> chunk(65536);
    std::string error;
    if (*kind == RecordingKind::Binary) {
        BinaryRecordingWriter writer;
        error = writer.open(out.toStdString(), header);
        while (error.empty() && !sim.finished()) {
            const std::size_t n = sim.generate(chunk);
            error = writer.append(std::span<const Sample>(chunk.data(), n));
        }
        if (error.empty()) error = writer.close();
    } else {
        EpochBuilder builder(config.instrument.counts_per_turn);
        std::vector<Epoch> epochs;
        epochs.reserve(sim.totalSamples());
        Epoch e;
        while (!sim.finished()) {
            const std::size_t n = sim.generate(chunk);
            for (std::size_t i = 0; i < n; ++i)
                if (builder.push(chunk[i], e)) epochs.push_back(e);
        }
        error = writeCsvRecording(out.toStdString(), epochs);
    }
    if (!error.empty()) return failure("simulate", QString::fromStdString(error));
    std::printf("wrote %llu samples (%.1f s, azimuth %s) to %s\n", static_cast<unsigned long long>(sim.totalSamples()),
                config.duration_s, units::formatAngle(config.azimuth_rad, units::AngleUnit::Degrees, 6).c_str(),
                out.toUtf8().constData());
    return 0;
}

}  // namespace nf::cli
