// The in-situ turntable calibration on the station's connected instrument (the wizard's
// engine, docs/calibration.md "GUI"): runs the CalibrationController on the station's devices
// with the station marked busy, archives each direction as a session of its own (as
// `northfinder-cli calibrate` does), and when the fit is valid hands back the fit, the
// calibration file to save (with the source session ids) and the comparison against the
// calibration loaded now. Abort and device faults end it cleanly: the controller stops the
// table, the recorded samples stay in the archive, the sessions end Aborted / Failed.
#pragma once

#include <QObject>
#include <QString>

#include <memory>
#include <optional>
#include <vector>

#include "app/archive/records.h"
#include "app/station/session_recorder.h"
#include "app/session/calibration_controller.h"
#include "core/calibration_file.h"
#include "core/calibration_fit.h"

namespace nf::op {

class Station;

struct CalibrationRunRequest {
    session::CalibrationPlan plan;
    QString turntableName;                   ///< written into the calibration file ("" : the turntable's identity)
    QString operatorName, stationId, notes;  ///< archive fields
    /// The calibration loaded now, to compare the new one against (none: no comparison).
    std::optional<HarmonicSeries> reference;
    /// Warn (biasAboveLimit) when the first harmonic's uncertainty leaves more azimuth bias
    /// (1 sigma) than this, rad; 0: no warning. Kept out of plan.fit so that the warning is
    /// the caller's own (translated) text and not the fit's English one as well.
    double biasLimit_rad = 0.0;
};

struct CalibrationRunResult {
    session::CalibrationOutcome outcome;
    qint64 sessionIds[2] = {0, 0};  ///< archive ids of run 1 and run 2 (0: not archived)
    bool valid = false;             ///< Done with a valid fit: `calibration` can be saved
    Calibration calibration;        ///< the file to save (date today, UTC)
    std::optional<CalibrationComparison> comparison;
    /// At the calibration's own site, tilt and rate: the north-finding bias the fitted series
    /// would cause uncompensated, and the bias (1 sigma) its first-harmonic error leaves.
    double predictedMaxBias_rad = 0.0;
    double firstHarmonicBiasSigma_rad = 0.0;
    bool biasAboveLimit = false;  ///< firstHarmonicBiasSigma above request.biasLimit_rad (> 0)
};

class CalibrationRun : public QObject {
    Q_OBJECT
public:
    /// The station must outlive the run.
    explicit CalibrationRun(Station& station, QObject* parent = nullptr);
    ~CalibrationRun() override;

    /// "" or why it cannot start (not connected, the station busy, a bad plan).
    [[nodiscard]] QString start(const CalibrationRunRequest& request);
    /// Stop the table; finished() follows with the state Aborted.
    void abort();
    bool isRunning() const;
    const CalibrationRunResult& result() const { return result_; }
    const CalibrationRunRequest& request() const { return request_; }

signals:
    void stateChanged(nf::session::CalibrationState state, const QString& detail);
    /// Whole turns of the current run (0 or 1).
    void progress(int run, double turnsDone, double turnsPlanned);
    void finished(const nf::op::CalibrationRunResult& result);
    /// The archive refused a write; the procedure goes on.
    void archiveError(const QString& message);

private:
    void onRunStarted(int run, int direction);
    void onFinished(const session::CalibrationOutcome& outcome);

    Station& station_;
    CalibrationRunRequest request_;
    CalibrationRunResult result_;
    std::unique_ptr<session::CalibrationController> controller_;
    runs::SessionRecorder recorders_[2];  // one archive session per direction
    bool running_ = false;
};

}  // namespace nf::op

Q_DECLARE_METATYPE(nf::op::CalibrationRunResult)
