// The in-situ turntable calibration wizard (docs/calibration.md, "GUI"): 1) parameters (turns
// per direction, table rate, harmonic order, bias limit) with the recommended duration for the
// profile's gyro noise; 2) the running procedure with its progress and Abort; 3) the result:
// fitted curve with its 1-sigma band, binned residuals, harmonics with standard errors, the
// bias the first harmonic's uncertainty leaves, and the comparison with the loaded
// calibration; 4) save to a JSON file and optionally load it as the current calibration.
// The procedure itself is op::CalibrationRun; the wizard only shows it.
#pragma once

#include <QWizard>

#include <optional>

#include "app/station/calibration_run.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace nf::op {
class Station;
}

namespace nf::ui {

class TimePlot;

struct CalibrationWizardContext {
    Site site;                             ///< the session panel's site and latitude
    std::optional<HarmonicSeries> loaded;  ///< the calibration loaded now (for the comparison)
    QString loadedName;
    /// The north-finding session the calibration serves (the session panel's duration): the
    /// default bias limit is half that session's expected sigma.
    double sessionDuration_s = 600.0;
};

class CalibrationWizard : public QWizard {
    Q_OBJECT
public:
    enum Page { ParametersPage, RunningPage, ResultPage, SavePage };

    CalibrationWizard(op::Station& station, const CalibrationWizardContext& context, QWidget* parent = nullptr);
    ~CalibrationWizard() override;

    // ---- the parameters page ---------------------------------------------------------------
    void setTurns(int turns);
    void setTableRate(double rad_s);
    void setOrder(int order);
    /// The bias (1 sigma) above which the result warns, rad.
    void setBiasLimit(double rad);
    double biasLimit() const;  ///< rad
    /// The recommended duration per direction for the profile's gyro noise and the bias
    /// limit at the chosen rate (s; 0 when the profile has no ARW figure).
    double recommendedDuration() const { return recommended_s_; }
    QString recommendationText() const;

    /// Start the procedure (what Next on the first page does): "" or why it cannot start.
    [[nodiscard]] QString startRun();
    void abortRun();
    op::CalibrationRun& run() { return run_; }
    bool runFinished() const { return finished_; }
    /// The Running page's status line (state, or why it failed).
    QString statusText() const;

    // ---- result and save -------------------------------------------------------------------
    const op::CalibrationRunResult& result() const { return run_.result(); }
    QString resultWarningText() const;
    /// Write the fitted calibration: "" or a message naming the problem (nothing written then).
    [[nodiscard]] QString saveTo(const QString& path);
    QString savedPath() const { return saved_; }
    QCheckBox* loadAfterSaveBox() const { return loadAfterSave_; }
    TimePlot* curvePlot() const { return curvePlot_; }
    TimePlot* residualPlot() const { return residualPlot_; }
    QTableWidget* harmonicsTable() const { return harmonics_; }

    void accept() override;
    void reject() override;

signals:
    /// Finish with a saved file and "load it" checked: the main window loads it.
    void loadCalibrationRequested(const QString& path);

protected:
    bool validateCurrentPage() override;

private:
    double defaultBiasLimitArcsec() const;
    QWizardPage* buildParameters();
    QWizardPage* buildRunning();
    QWizardPage* buildResult();
    QWizardPage* buildSave();
    void updateRecommendation();
    void onState(session::CalibrationState state, const QString& detail);
    void onProgress(int run, double done, double planned);
    void onFinished(const op::CalibrationRunResult& result);
    void showResult();
    void browse();

    op::Station& station_;
    CalibrationWizardContext context_;
    op::CalibrationRun run_;
    bool finished_ = false;
    double recommended_s_ = 0.0;
    QString saved_;

    QSpinBox* turns_ = nullptr;
    QDoubleSpinBox* rate_ = nullptr;
    QSpinBox* order_ = nullptr;
    QDoubleSpinBox* biasLimit_ = nullptr;
    QLineEdit* turntableName_ = nullptr;
    QLabel* recommendation_ = nullptr;
    QPushButton* useRecommendation_ = nullptr;
    QLabel* startError_ = nullptr;

    QLabel* state_ = nullptr;
    QLabel* runProgress_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QPushButton* abort_ = nullptr;

    TimePlot* curvePlot_ = nullptr;
    TimePlot* residualPlot_ = nullptr;
    QTableWidget* harmonics_ = nullptr;
    QLabel* summary_ = nullptr;
    QLabel* warning_ = nullptr;
    QLabel* comparison_ = nullptr;

    QLineEdit* path_ = nullptr;
    QLabel* saveError_ = nullptr;
    QCheckBox* loadAfterSave_ = nullptr;
};

}  // namespace nf::ui
