#include "ui/calibration_dialog.h"

#include <QDialogButtonBox>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <vector>

#include "core/harmonic_curve_fit.h"
#include "core/units.h"
#include "ui/plot/decimate.h"
#include "ui/plot/time_plot.h"

namespace nf::ui {
namespace {

// Below this the Fig. 2 curve reads better in arcsec than in degrees.
constexpr double kArcsecPlotBelow_rad = 0.05 * nf::kDegToRad;

QString fromStd(const std::string& s) { return QString::fromStdString(s); }

QString number(double v, int decimals) { return QLocale().toString(v, 'f', decimals); }

QString withSigma(double value, double sigma) {
    if (sigma < 0.0) return number(value, 4);
    return QStringLiteral("%1 \u00b1 %2").arg(number(value, 4), number(sigma, 4));
}

QList<QPointF> sortedByX(QList<QPointF> points) {
    std::sort(points.begin(), points.end(), [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); });
    return points;
}

}  // namespace

CalibrationDialog::CalibrationDialog(double latitude_rad, double tilt_rad, double tableRate_rad_s, QWidget* parent)
    : QDialog(parent), latitude_rad_(latitude_rad), tilt_rad_(tilt_rad), tableRate_rad_s_(tableRate_rad_s) {
    setObjectName(QStringLiteral("CalibrationDialog"));
    auto* layout = new QVBoxLayout(this);

    auto* fileRow = new QHBoxLayout;
    fileLabel_ = new QLabel(this);
    path_ = new QLineEdit(this);
    path_->setReadOnly(true);
    path_->setObjectName(QStringLiteral("calibrationPath"));
    browse_ = new QPushButton(this);
    browse_->setObjectName(QStringLiteral("browse"));
    orderLabel_ = new QLabel(this);
    order_ = new QSpinBox(this);
    order_->setObjectName(QStringLiteral("csvOrder"));
    order_->setRange(1, nf::kMaxFitOrder);
    order_->setValue(nf::op::kDefaultCsvOrder);
    orderLabel_->setBuddy(order_);
    fileLabel_->setBuddy(path_);
    fileRow->addWidget(fileLabel_);
    fileRow->addWidget(path_, 1);
    fileRow->addWidget(browse_);
    fileRow->addSpacing(12);
    fileRow->addWidget(orderLabel_);
    fileRow->addWidget(order_);
    layout->addLayout(fileRow);

    error_ = new QLabel(this);
    error_->setObjectName(QStringLiteral("calibrationError"));
    error_->setWordWrap(true);
    error_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    error_->setStyleSheet(QStringLiteral("QLabel { color: #b00020; }"));
    error_->hide();
    layout->addWidget(error_);

    auto* plots = new QSplitter(Qt::Horizontal, this);
    curvePlot_ = createTimePlot(plots);
    biasPlot_ = createTimePlot(plots);
    curvePlot_->setMinimumSize(320, 240);
    biasPlot_->setMinimumSize(320, 240);
    // The measured points first, so the fitted series is drawn over them and both show.
    pointsSeries_ = curvePlot_->addSeries(tr("Measured points"), QColor(0xd6, 0x27, 0x28));
    curveSeries_ = curvePlot_->addSeries(tr("Harmonic series"), QColor(0x1f, 0x77, 0xb4));
    biasSeries_ = biasPlot_->addSeries(tr("Predicted bias"), QColor(0x2c, 0xa0, 0x2c));
    curvePlot_->setXRange(0.0, 360.0);
    biasPlot_->setXRange(0.0, 360.0);
    plots->addWidget(curvePlot_);
    plots->addWidget(biasPlot_);
    layout->addWidget(plots, 1);

    auto* details = new QHBoxLayout;
    summary_ = new QLabel(this);
    summary_->setObjectName(QStringLiteral("calibrationSummary"));
    summary_->setWordWrap(true);
    summary_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    summary_->setMinimumWidth(300);
    harmonics_ = new QTableWidget(0, 5, this);
    harmonics_->setObjectName(QStringLiteral("harmonicsTable"));
    harmonics_->verticalHeader()->hide();
    harmonics_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    harmonics_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    harmonics_->horizontalHeader()->setStretchLastSection(true);
    harmonics_->setMinimumHeight(150);
    details->addWidget(summary_, 1);
    details->addWidget(harmonics_, 1);
    layout->addLayout(details);

    buttons_ = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    layout->addWidget(buttons_);

    connect(browse_, &QPushButton::clicked, this, &CalibrationDialog::browse);
    connect(order_, &QSpinBox::valueChanged, this, &CalibrationDialog::orderChanged);
    connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);

    retranslate();
    browse_->setFocus();  // the first thing to do; the read-only path field needs no focus
    resize(980, 680);
}

CalibrationDialog::~CalibrationDialog() = default;

QPushButton* CalibrationDialog::okButton() const { return buttons_->button(QDialogButtonBox::Ok); }

const nf::op::LoadedCalibration* CalibrationDialog::accepted() const {
    return result() == QDialog::Accepted && candidate_ ? &*candidate_ : nullptr;
}

QString CalibrationDialog::errorText() const { return error_->isHidden() ? QString() : error_->text(); }

void CalibrationDialog::setCurrent(const nf::op::LoadedCalibration& loaded) {
    candidate_ = loaded;
    error_->clear();
    error_->hide();
    showCandidate();
}

void CalibrationDialog::setStartDirectory(const QString& directory) { startDirectory_ = directory; }

bool CalibrationDialog::loadFile(const QString& path) {
    nf::op::LoadedCalibration loaded;
    const QString e = nf::op::loadCalibration(path, order_->value(), loaded);
    if (!e.isEmpty()) {
        showError(e);
        return false;
    }
    candidate_ = std::move(loaded);
    error_->clear();
    error_->hide();
    showCandidate();
    return true;
}

void CalibrationDialog::browse() {
    QString dir = startDirectory_;
    if (candidate_ && !candidate_->path.isEmpty()) dir = QFileInfo(candidate_->path).absolutePath();
    const QString filters = tr("Calibration files (*.json *.csv)") + QStringLiteral(";;") +
                            tr("JSON calibration (*.json)") + QStringLiteral(";;") + tr("CSV error curve (*.csv)") +
                            QStringLiteral(";;") + tr("All files (*)");
    const QString path = QFileDialog::getOpenFileName(this, tr("Load calibration"), dir, filters);
    if (!path.isEmpty()) loadFile(path);
}

void CalibrationDialog::orderChanged(int order) {
    // A new order re-fits the curve on show; a failed re-fit leaves the previous fit and
    // puts the spin box back to the order it was made with, so what is shown is what OK takes.
    if (!candidate_ || !candidate_->fit || candidate_->fit->order == order) return;
    if (!loadFile(candidate_->path)) {
        const QSignalBlocker block(order_);
        order_->setValue(candidate_->fit->order);
    }
}

void CalibrationDialog::showError(const QString& message) {
    const QString kept = candidate_ ? tr("The previous calibration (%1) stays loaded.").arg(candidate_->name)
                                    : tr("No calibration is loaded.");
    error_->setText(tr("Not loaded: %1").arg(message) + QLatin1Char('\n') + kept);
    error_->show();
    if (messageBoxes_)
        QMessageBox::warning(this, tr("Calibration not loaded"), message + QStringLiteral("\n\n") + kept);
}

QString CalibrationDialog::siteText() const {
    return tr("latitude %1, tilt %2, table rate %3 \u00b0/s")
        .arg(fromStd(nf::units::formatLatitude(latitude_rad_)),
             fromStd(nf::units::formatAngle(tilt_rad_, nf::units::AngleUnit::Degrees, 2)),
             number(nf::units::radToDeg(tableRate_rad_s_), 2));
}

void CalibrationDialog::showCandidate() {
    okButton()->setEnabled(candidate_.has_value());
    harmonics_->setRowCount(0);
    if (!candidate_) {
        path_->clear();
        summary_->setText(tr("No calibration loaded. Choose a JSON calibration file or a CSV error curve."));
        curvePlot_->setPoints(curveSeries_, {});
        curvePlot_->setPoints(pointsSeries_, {});
        biasPlot_->setPoints(biasSeries_, {});
        return;
    }
    const nf::op::LoadedCalibration& c = *candidate_;
    path_->setText(c.path);
    if (c.fit) {
        const QSignalBlocker block(order_);
        order_->setValue(c.fit->order);
    }

    // Fig. 3: the series, and the points it was fitted to.
    curvePlot_->setPoints(curveSeries_, nf::op::errorCurvePoints(c.cal.series));
    const QList<QPointF> measured = sortedByX(nf::op::measuredPoints(c));
    std::vector<double> x, y;
    x.reserve(static_cast<std::size_t>(measured.size()));
    y.reserve(static_cast<std::size_t>(measured.size()));
    for (const QPointF& p : measured) {
        x.push_back(p.x());
        y.push_back(p.y());
    }
    curvePlot_->setPoints(
        pointsSeries_, decimateMinMax(x.data(), y.data(), x.size(), 0.0, 360.0, std::max(1, curvePlot_->plotWidth())));

    // Fig. 2: the bias at this site if the calibration were not applied.
    QStringList lines;
    lines << tr("<b>Turntable:</b> %1").arg(c.name.toHtmlEscaped());
    lines << tr("<b>Date:</b> %1").arg(c.cal.date.empty() ? tr("not given") : fromStd(c.cal.date));
    if (c.fit) {
        lines << tr("<b>Source:</b> CSV error curve, %1 points, fitted with %2 harmonics")
                     .arg(c.fit->points)
                     .arg(c.fit->order);
        lines << tr("<b>Fit:</b> rms residual %1\u2033, largest %2\u2033")
                     .arg(number(nf::units::radToArcsec(c.fit->rmsResidual_rad), 4),
                          number(nf::units::radToArcsec(c.fit->maxResidual_rad), 4));
        lines << tr("<b>a0:</b> %1\u2033")
                     .arg(withSigma(nf::units::radToArcsec(c.cal.series.a0()),
                                    nf::units::radToArcsec(c.fit->a0StdError_rad)));
    } else {
        lines << tr("<b>Source:</b> JSON calibration file");
        lines << tr("<b>a0:</b> %1\u2033").arg(number(nf::units::radToArcsec(c.cal.series.a0()), 4));
    }
    nf::op::BiasPrediction bias;
    const QString why =
        nf::op::predictBias(c.cal.series, latitude_rad_, tilt_rad_, tableRate_rad_s_, nf::op::BiasUnit::Degrees, bias);
    if (why.isEmpty()) {
        const double maxBias = bias.maxBias_rad;
        const bool arcsec = maxBias < kArcsecPlotBelow_rad;
        if (arcsec)
            nf::op::predictBias(c.cal.series, latitude_rad_, tilt_rad_, tableRate_rad_s_, nf::op::BiasUnit::Arcsec,
                                bias);
        biasPlot_->setAxisTitles(tr("Azimuth (\u00b0)"),
                                 arcsec ? tr("Predicted bias (\u2033)") : tr("Predicted bias (\u00b0)"));
        biasPlot_->setPoints(biasSeries_, bias.curve);
        lines << tr("<b>Largest predicted azimuth bias without compensation:</b> %1 (%2\u2033) at %3")
                     .arg(fromStd(nf::units::formatAngle(maxBias, nf::units::AngleUnit::Degrees, 3)),
                          number(nf::units::radToArcsec(maxBias), 1), siteText());
    } else {
        biasPlot_->setPoints(biasSeries_, {});
        lines << tr("<b>Predicted bias:</b> not available (%1)").arg(why.toHtmlEscaped());
    }
    summary_->setText(lines.join(QStringLiteral("<br>")));

    const std::vector<nf::op::HarmonicRow> rows = nf::op::harmonicRows(c);
    harmonics_->setRowCount(static_cast<int>(rows.size()));
    for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
        const nf::op::HarmonicRow& r = rows[static_cast<std::size_t>(i)];
        const QStringList cells = {QString::number(r.k), withSigma(r.sin_arcsec, r.sinSigma_arcsec),
                                   withSigma(r.cos_arcsec, r.cosSigma_arcsec), number(r.amplitude_arcsec, 4),
                                   number(r.phase_deg, 2)};
        for (int col = 0; col < cells.size(); ++col) {
            auto* item = new QTableWidgetItem(cells[col]);
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            harmonics_->setItem(i, col, item);
        }
    }
}

void CalibrationDialog::retranslate() {
    setWindowTitle(tr("Load calibration"));
    fileLabel_->setText(tr("&File:"));
    path_->setPlaceholderText(tr("No file chosen"));
    browse_->setText(tr("&Browse\u2026"));
    browse_->setToolTip(
        tr("Choose a calibration file (JSON) or a measured error curve (CSV: angle in degrees, "
           "error in arcsec)"));
    orderLabel_->setText(tr("CSV fit &order:"));
    order_->setToolTip(tr("Number of harmonics fitted to a CSV error curve (the paper's turntable needs 5)"));
    curvePlot_->setTitle(tr("Angle-measurement error f(\u03b1)"));
    curvePlot_->setAxisTitles(tr("Table angle \u03b1 (\u00b0)"), tr("Error (\u2033)"));
    biasPlot_->setTitle(tr("Predicted azimuth bias at this site"));
    biasPlot_->setAxisTitles(tr("Azimuth (\u00b0)"), tr("Predicted bias (\u00b0)"));
    harmonics_->setHorizontalHeaderLabels(
        {tr("k"), tr("sin (\u2033)"), tr("cos (\u2033)"), tr("Amplitude (\u2033)"), tr("Phase (\u00b0)")});
    okButton()->setText(tr("Use this calibration"));
    buttons_->button(QDialogButtonBox::Cancel)->setText(tr("Cancel"));
    showCandidate();
}

void CalibrationDialog::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QDialog::changeEvent(event);
}

}  // namespace nf::ui
