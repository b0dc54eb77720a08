// Load calibration: pick a JSON calibration file or a CSV error curve (fitted to harmonics of
// the chosen order), see the curve f(alpha) (the paper's Fig. 3) and the azimuth bias it would
// cause at the current site (Fig. 2), and accept it. A file that cannot be loaded shows why,
// and whatever calibration was shown before stays (and stays acceptable).
#pragma once

#include <QDialog>

#include <optional>

#include "app/station/calibration_loader.h"

class QDialogButtonBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace nf::ui {

class TimePlot;

class CalibrationDialog : public QDialog {
    Q_OBJECT
public:
    /// The site latitude, gyro tilt and table rate the bias is predicted for.
    CalibrationDialog(double latitude_rad, double tilt_rad, double tableRate_rad_s, QWidget* parent = nullptr);
    ~CalibrationDialog() override;

    /// Show a calibration that is already loaded (the one a failed load falls back to).
    void setCurrent(const nf::op::LoadedCalibration& loaded);
    /// Where the file chooser starts (the last calibration's folder).
    void setStartDirectory(const QString& directory);
    /// Modal message boxes on a failed load (on by default; tests turn them off).
    void setMessageBoxesEnabled(bool enabled) { messageBoxes_ = enabled; }

    /// Load and show `path` (the file chooser's path, and the tests'). On failure shows the
    /// message in the dialog (and a message box when enabled), keeps what was shown before
    /// and returns false.
    bool loadFile(const QString& path);

    /// The calibration on show (loaded or set), null if none.
    const nf::op::LoadedCalibration* candidate() const { return candidate_ ? &*candidate_ : nullptr; }
    /// The calibration the operator accepted with OK; null before that or after Cancel.
    const nf::op::LoadedCalibration* accepted() const;
    /// The last load error, empty after a successful load.
    QString errorText() const;

    TimePlot* curvePlot() const { return curvePlot_; }
    TimePlot* biasPlot() const { return biasPlot_; }
    QPushButton* okButton() const;
    QSpinBox* orderSpin() const { return order_; }

protected:
    void changeEvent(QEvent* event) override;

private:
    void browse();
    void orderChanged(int order);
    void retranslate();
    void showCandidate();
    void showError(const QString& message);
    QString siteText() const;

    double latitude_rad_, tilt_rad_, tableRate_rad_s_;
    std::optional<nf::op::LoadedCalibration> candidate_;
    QString startDirectory_;
    bool messageBoxes_ = true;

    QLabel* fileLabel_ = nullptr;
    QLineEdit* path_ = nullptr;
    QPushButton* browse_ = nullptr;
    QLabel* orderLabel_ = nullptr;
    QSpinBox* order_ = nullptr;
    QLabel* error_ = nullptr;
    TimePlot* curvePlot_ = nullptr;
    TimePlot* biasPlot_ = nullptr;
    int curveSeries_ = -1, pointsSeries_ = -1, biasSeries_ = -1;
    QLabel* summary_ = nullptr;
    QTableWidget* harmonics_ = nullptr;
    QDialogButtonBox* buttons_ = nullptr;
};

}  // namespace nf::ui
