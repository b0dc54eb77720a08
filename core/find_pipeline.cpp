#include "core/find_pipeline.h"

#include <algorithm>
#include <cctype>
#include <memory>
#include <vector>

#include "core/increment_guard.h"
#include "core/recording/binary_recording.h"

namespace nf {
namespace {

bool endsWith(std::string s, const char* suffix) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    const std::string suf(suffix);
    return s.size() >= suf.size() && s.compare(s.size() - suf.size(), suf.size(), suf) == 0;
}

/// The estimators of one pass: the requested one and, with compensation, a twin without.
class EstimatorPair : public EpochSink {
public:
    EstimatorPair(const Site& site, const Instrument& instrument, const EstimatorOptions& options)
        : main_(site, instrument, options), harmonics_(instrument, site, options.compensation) {
        if (!options.compensation.empty()) {
            EstimatorOptions plain = options;
            plain.compensation = HarmonicSeries();
            plain_ = std::make_unique<Estimator>(site, instrument, plain);
        }
    }
    void setReference(double angle, double time) {
        main_.setReferenceAngle(angle);
        main_.setTimeOrigin(time);
        if (plain_) {
            plain_->setReferenceAngle(angle);
            plain_->setTimeOrigin(time);
        }
    }
    void consume(std::span<const Epoch> epochs) override {
        main_.add(epochs);
        if (plain_) plain_->add(epochs);
        harmonics_.add(epochs);
    }
    void mergeLater(const EstimatorPair& later) {
        main_.mergeLater(later.main_);
        if (plain_) plain_->mergeLater(*later.plain_);
        harmonics_.mergeLater(later.harmonics_);
    }
    void fill(PipelineRun& run) const {
        run.result = main_.result();
        run.harmonics = harmonics_.result();
        if (plain_) run.uncompensated = plain_->result();
    }
    std::uint64_t epochs() const { return main_.epochs(); }

private:
    Estimator main_;
    std::unique_ptr<Estimator> plain_;
    TurntableHarmonicsTest harmonics_;
};

PipelineRun runBinary(const std::string& path, const Site& site, const Instrument& instrument,
                      const EstimatorOptions& options) {
    PipelineRun run;
    BinaryRecordingReader reader;
    if (std::string e = reader.open(path); !e.empty()) {
        run.error = e;
        return run;
    }
    EstimatorPair estimators(site, instrument, options);
    EpochBuilder builder(instrument.counts_per_turn);
    IncrementGuard guard(instrument);
    std::vector<Sample> block;
    std::vector<Epoch> epochs;
    bool first = true;
    while (reader.readBlock(block)) {
        epochs.clear();
        Epoch e;
        for (const Sample& s : block)
            if (builder.push(s, e)) epochs.push_back(e);
        if (epochs.empty()) continue;
        guard.apply(epochs);
        if (first) {
            run.firstTime_s = epochs.front().time_s;
            first = false;
        }
        run.lastTime_s = epochs.back().time_s;
        estimators.consume(epochs);
    }
    if (!reader.error().empty()) {
        run.error = reader.error();
        return run;
    }
    run.truncated = reader.truncated();
    run.link = builder.stats();
    run.link.implausible = guard.refused();
    run.epochs = estimators.epochs();
    estimators.fill(run);
    return run;
}

PipelineRun runCsv(const std::string& path, const Site& site, const Instrument& instrument,
                   const EstimatorOptions& options, int threads) {
    PipelineRun run;
    // Every chunk shares the file's whole-turn reference angle and drift time origin.
    const std::optional<Epoch> first = readCsvFirstRow(path);
    std::vector<std::unique_ptr<EstimatorPair>> chunks;
    std::vector<std::unique_ptr<GuardedSink>> guards;
    run.csv = readCsvRecording(path, std::max(1, threads), [&](int k) -> EpochSink* {
        const auto index = static_cast<std::size_t>(k);
        if (chunks.size() <= index) {
            chunks.resize(index + 1);
            guards.resize(index + 1);
        }
        chunks[index] = std::make_unique<EstimatorPair>(site, instrument, options);
        if (first) chunks[index]->setReference(first->angle_rad, first->time_s);
        // Each chunk's first epoch is a seed (the previous chunk's last row), never checked
        // twice: a guard checks only increments it forms itself.
        guards[index] = std::make_unique<GuardedSink>(instrument, *chunks[index]);
        return guards[index].get();
    });
    if (!run.csv.ok()) {
        run.error = run.csv.error;
        return run;
    }
    if (chunks.empty() || !chunks[0]) {
        run.error = path + ": no data rows";
        return run;
    }
    for (std::size_t i = 1; i < chunks.size(); ++i)
        if (chunks[i]) chunks[0]->mergeLater(*chunks[i]);
    run.firstTime_s = run.csv.first_time_s;
    run.lastTime_s = run.csv.last_time_s;
    run.epochs = run.csv.rows;
    for (const auto& g : guards)
        if (g) run.link.implausible += g->guard().refused();
    chunks[0]->fill(run);
    return run;
}

}  // namespace

std::optional<RecordingKind> recordingKindOf(const std::string& path) {
    if (endsWith(path, ".nfr")) return RecordingKind::Binary;
    if (endsWith(path, ".csv")) return RecordingKind::Csv;
    return std::nullopt;
}

std::string readRecordingHeaderOnly(const std::string& path, RecordingHeader& header) {
    BinaryRecordingReader reader;
    std::string e = reader.open(path);
    if (e.empty()) header = reader.header();
    return e;
}

PipelineRun runFinder(const std::string& path, const Site& site, const Instrument& instrument,
                      const EstimatorOptions& options, int threads) {
    const auto kind = recordingKindOf(path);
    if (!kind) {
        PipelineRun run;
        run.error = path + ": unknown recording type (expected a .nfr or .csv file)";
        return run;
    }
    return *kind == RecordingKind::Binary ? runBinary(path, site, instrument, options)
                                          : runCsv(path, site, instrument, options, threads);
}

namespace {

class ResidualSink : public EpochSink {
public:
    explicit ResidualSink(ResidualSeries& series) : series_(series) {}
    void consume(std::span<const Epoch> epochs) override { series_.add(epochs); }

private:
    ResidualSeries& series_;
};

}  // namespace

std::string residualsOf(const std::string& path, const Site& site, const Instrument& instrument,
                        const EstimatorOptions& options, const PipelineRun& run, int blockIncrements,
                        std::vector<ResidualPoint>& out) {
    ResidualSeries series(site, instrument, options, run.result, run.firstTime_s, blockIncrements);
    const auto kind = recordingKindOf(path);
    if (kind == RecordingKind::Csv) {
        ResidualSink sink(series);
        GuardedSink guarded(instrument, sink);
        // One chunk: the series needs the epochs in order from one consumer.
        const CsvReadResult r = readCsvRecording(path, 1, [&](int) -> EpochSink* { return &guarded; });
        if (!r.ok()) return r.error;
    } else {
        BinaryRecordingReader reader;
        if (std::string e = reader.open(path); !e.empty()) return e;
        EpochBuilder builder(instrument.counts_per_turn);
        IncrementGuard guard(instrument);
        std::vector<Sample> block;
        std::vector<Epoch> epochs;
        Epoch e;
        while (reader.readBlock(block)) {
            epochs.clear();
            for (const Sample& smp : block)
                if (builder.push(smp, e)) epochs.push_back(e);
            guard.apply(epochs);
            series.add(epochs);
        }
        if (!reader.error().empty()) return reader.error();
    }
    out = series.points();
    return {};
}

void gateRun(PipelineRun& run, const Site& site, const Instrument& instrument, const QualityLimits& limits) {
    run.quality = judgeQuality(run.result, site, instrument, limits);
    if (run.result.valid && !run.quality.valid) {
        run.rejected = run.result;
        applyVerdict(run.result, run.quality);
    }
}

PipelineRun runFinder(std::span<const Epoch> epochs, const Site& site, const Instrument& instrument,
                      const EstimatorOptions& options) {
    PipelineRun run;
    EstimatorPair estimators(site, instrument, options);
    estimators.consume(epochs);
    run.epochs = epochs.size();
    if (!epochs.empty()) {
        run.firstTime_s = epochs.front().time_s;
        run.lastTime_s = epochs.back().time_s;
    }
    estimators.fill(run);
    return run;
}

}  // namespace nf
