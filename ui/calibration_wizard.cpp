#include "ui/calibration_wizard.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>
#include <algorithm>
#include <functional>

#include "app/presentation/planning.h"
#include "app/station/station.h"
#include "core/calibration_file.h"
#include "core/constants.h"
#include "core/units.h"
#include "ui/plot/time_plot.h"

namespace nf::ui {
namespace {

// A page whose Next/Finish waits for a condition the wizard reports with completeChanged().
class GatedPage : public QWizardPage {
public:
    std::function<bool()> complete;
    bool isComplete() const override { return complete ? complete() : QWizardPage::isComplete(); }
};

double arcsec(double rad) { return units::radToArcsec(rad); }

QString pm(double value_rad, double sigma_rad) {
    return QStringLiteral("%1 ± %2").arg(arcsec(value_rad), 0, 'f', 4).arg(arcsec(sigma_rad), 0, 'f', 4);
}

QString stateText(session::CalibrationState s) {
    using S = session::CalibrationState;
    switch (s) {
    case S::Idle: return CalibrationWizard::tr("Idle");
    case S::Preparing: return CalibrationWizard::tr("Preparing the instrument");
    case S::SpinningUp: return CalibrationWizard::tr("Spinning up");
    case S::Settling: return CalibrationWizard::tr("Waiting for a steady rate");
    case S::Acquiring: return CalibrationWizard::tr("Recording whole turns");
    case S::Reversing: return CalibrationWizard::tr("Reversing");
    case S::SpinningDown: return CalibrationWizard::tr("Spinning down");
    case S::Fitting: return CalibrationWizard::tr("Fitting the harmonics");
    case S::Done: return CalibrationWizard::tr("Done");
    case S::Failed: return CalibrationWizard::tr("Failed");
    case S::Aborted: return CalibrationWizard::tr("Aborted");
    }
    return {};
}

}  // namespace

CalibrationWizard::CalibrationWizard(op::Station& station, const CalibrationWizardContext& context, QWidget* parent)
    : QWizard(parent), station_(station), context_(context), run_(station) {
    setWindowTitle(tr("Calibrate turntable"));
    setWizardStyle(QWizard::ClassicStyle);
    setOption(QWizard::NoBackButtonOnLastPage, true);
    setPage(ParametersPage, buildParameters());
    setPage(RunningPage, buildRunning());
    setPage(ResultPage, buildResult());
    setPage(SavePage, buildSave());
    setButtonText(QWizard::CommitButton, tr("Start"));
    connect(&run_, &op::CalibrationRun::stateChanged, this, &CalibrationWizard::onState);
    connect(&run_, &op::CalibrationRun::progress, this, &CalibrationWizard::onProgress);
    connect(&run_, &op::CalibrationRun::finished, this, &CalibrationWizard::onFinished);
    connect(&run_, &op::CalibrationRun::archiveError, this,
            [this](const QString& m) { runProgress_->setText(tr("Archive: %1").arg(m)); });
    resize(980, 760);
}

CalibrationWizard::~CalibrationWizard() = default;

QWizardPage* CalibrationWizard::buildParameters() {
    auto* page = new QWizardPage(this);
    page->setTitle(tr("Calibration parameters"));
    page->setSubTitle(
        tr("The table turns whole turns clockwise, then counter-clockwise; the gyro measures the "
           "encoder's periodic error. Keep the instrument still and level."));
    // Starting the procedure commits: there is no going back to change it mid-run.
    page->setCommitPage(true);
    auto* form = new QFormLayout(page);
    turns_ = new QSpinBox(page);
    turns_->setObjectName(QStringLiteral("turns"));
    turns_->setRange(1, 100000);
    turns_->setValue(10);
    turns_->setSuffix(tr(" turns"));
    form->addRow(tr("Turns per direction:"), turns_);
    rate_ = new QDoubleSpinBox(page);
    rate_->setObjectName(QStringLiteral("tableRate"));
    rate_->setRange(0.5, 60.0);
    rate_->setDecimals(1);
    rate_->setSuffix(tr(" °/s"));
    rate_->setValue(units::radToDeg(station_.instrumentProfile().table_rate_rad_s));
    form->addRow(tr("Table rate:"), rate_);
    order_ = new QSpinBox(page);
    order_->setObjectName(QStringLiteral("order"));
    order_->setRange(1, 64);
    order_->setValue(8);
    form->addRow(tr("Harmonic order:"), order_);
    biasLimit_ = new QDoubleSpinBox(page);
    biasLimit_->setObjectName(QStringLiteral("biasLimit"));
    biasLimit_->setRange(0.1, 3600.0);
    biasLimit_->setDecimals(1);
    biasLimit_->setValue(defaultBiasLimitArcsec());
    biasLimit_->setSuffix(tr(" ″"));
    biasLimit_->setToolTip(
        tr("Warn when the first harmonic's standard error would leave more azimuth bias than this "
           "(1σ) on a north-finding session"));
    form->addRow(tr("Bias limit:"), biasLimit_);
    turntableName_ = new QLineEdit(station_.turntableIdentity(), page);
    form->addRow(tr("Turntable name:"), turntableName_);
    recommendation_ = new QLabel(page);
    recommendation_->setObjectName(QStringLiteral("recommendation"));
    recommendation_->setWordWrap(true);
    useRecommendation_ = new QPushButton(tr("Use the recommendation"), page);
    connect(useRecommendation_, &QPushButton::clicked, this, [this] {
        if (recommended_s_ > 0)
            turns_->setValue(
                static_cast<int>(std::ceil(recommended_s_ * units::degToRad(rate_->value()) / kTwoPi - 1e-9)));
    });
    form->addRow(recommendation_);
    form->addRow(QString(), useRecommendation_);
    startError_ = new QLabel(page);
    startError_->setObjectName(QStringLiteral("startError"));
    startError_->setWordWrap(true);
    startError_->setStyleSheet(QStringLiteral("color: #b00020"));
    form->addRow(startError_);
    for (auto* s : {rate_, biasLimit_})
        connect(s, &QDoubleSpinBox::valueChanged, this, &CalibrationWizard::updateRecommendation);
    connect(turns_, &QSpinBox::valueChanged, this, &CalibrationWizard::updateRecommendation);
    updateRecommendation();
    return page;
}

QWizardPage* CalibrationWizard::buildRunning() {
    auto* page = new GatedPage;
    page->setParent(this);
    page->complete = [this] { return finished_ && run_.result().valid; };
    page->setTitle(tr("Calibrating"));
    auto* layout = new QVBoxLayout(page);
    state_ = new QLabel(tr("Starting…"), page);
    state_->setObjectName(QStringLiteral("state"));
    state_->setWordWrap(true);
    runProgress_ = new QLabel(page);
    progress_ = new QProgressBar(page);
    progress_->setRange(0, 1000);
    progress_->setValue(0);
    abort_ = new QPushButton(tr("Abort"), page);
    abort_->setObjectName(QStringLiteral("abort"));
    abort_->setToolTip(tr("Stop the table and end the calibration; the recorded runs stay in the archive"));
    connect(abort_, &QPushButton::clicked, this, &CalibrationWizard::abortRun);
    layout->addWidget(state_);
    layout->addWidget(runProgress_);
    layout->addWidget(progress_);
    auto* row = new QHBoxLayout;
    row->addStretch(1);
    row->addWidget(abort_);
    layout->addLayout(row);
    layout->addStretch(1);
    return page;
}

QWizardPage* CalibrationWizard::buildResult() {
    auto* page = new QWizardPage(this);
    page->setTitle(tr("Result"));
    auto* layout = new QVBoxLayout(page);
    auto* plots = new QHBoxLayout;
    curvePlot_ = createTimePlot(page);
    curvePlot_->setTitle(tr("Fitted encoder error f(α)"));
    curvePlot_->setAxisTitles(tr("Table angle (°)"), tr("Error (″)"));
    curvePlot_->addBand(tr("±1σ"), QColor(30, 110, 200, 70));
    curvePlot_->addSeries(tr("Fitted"), QColor(30, 110, 200));
    curvePlot_->addSeries(tr("Observed (binned)"), QColor(120, 120, 120));
    curvePlot_->setXRange(0.0, 360.0);
    residualPlot_ = createTimePlot(page);
    residualPlot_->setTitle(tr("Residuals"));
    residualPlot_->setAxisTitles(tr("Table angle (°)"), tr("Error (″)"));
    residualPlot_->addSeries(tr("Observed − fitted"), QColor(200, 80, 30));
    residualPlot_->addSeries(tr("New − loaded calibration"), QColor(40, 150, 60));
    residualPlot_->setXRange(0.0, 360.0);
    curvePlot_->setMinimumHeight(260);
    residualPlot_->setMinimumHeight(260);
    plots->addWidget(curvePlot_, 1);
    plots->addWidget(residualPlot_, 1);
    layout->addLayout(plots, 3);
    auto* lower = new QHBoxLayout;
    harmonics_ = new QTableWidget(0, 4, page);
    harmonics_->setObjectName(QStringLiteral("harmonics"));
    harmonics_->setHorizontalHeaderLabels({tr("k"), tr("sin (″, ±1σ)"), tr("cos (″, ±1σ)"), tr("Amplitude (″)")});
    harmonics_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    harmonics_->verticalHeader()->setVisible(false);
    harmonics_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    lower->addWidget(harmonics_, 3);
    auto* text = new QVBoxLayout;
    summary_ = new QLabel(page);
    summary_->setObjectName(QStringLiteral("summary"));
    summary_->setWordWrap(true);
    warning_ = new QLabel(page);
    warning_->setObjectName(QStringLiteral("warning"));
    warning_->setWordWrap(true);
    warning_->setStyleSheet(QStringLiteral("color: #b00020"));
    comparison_ = new QLabel(page);
    comparison_->setObjectName(QStringLiteral("comparison"));
    comparison_->setWordWrap(true);
    text->addWidget(summary_);
    text->addWidget(warning_);
    text->addWidget(comparison_);
    text->addStretch(1);
    lower->addLayout(text, 2);
    layout->addLayout(lower, 2);
    return page;
}

QWizardPage* CalibrationWizard::buildSave() {
    auto* page = new GatedPage;
    page->setParent(this);
    page->complete = [this] { return !path_->text().trimmed().isEmpty(); };
    page->setTitle(tr("Save the calibration"));
    page->setSubTitle(
        tr("The file carries the harmonics with their standard errors, the procedure and the archive "
           "sessions of both runs."));
    page->setFinalPage(true);
    auto* layout = new QVBoxLayout(page);
    auto* row = new QHBoxLayout;
    path_ = new QLineEdit(page);
    path_->setObjectName(QStringLiteral("path"));
    path_->setPlaceholderText(tr("calibration file (.json)"));
    auto* browseButton = new QPushButton(tr("Browse…"), page);
    connect(browseButton, &QPushButton::clicked, this, &CalibrationWizard::browse);
    connect(path_, &QLineEdit::textChanged, page, [page] { emit page->completeChanged(); });
    row->addWidget(path_, 1);
    row->addWidget(browseButton);
    layout->addLayout(row);
    loadAfterSave_ = new QCheckBox(tr("Load it as the current calibration"), page);
    loadAfterSave_->setChecked(true);
    layout->addWidget(loadAfterSave_);
    saveError_ = new QLabel(page);
    saveError_->setObjectName(QStringLiteral("saveError"));
    saveError_->setWordWrap(true);
    saveError_->setStyleSheet(QStringLiteral("color: #b00020"));
    layout->addWidget(saveError_);
    layout->addStretch(1);
    return page;
}

void CalibrationWizard::setTurns(int turns) { turns_->setValue(turns); }
void CalibrationWizard::setTableRate(double rad_s) { rate_->setValue(units::radToDeg(rad_s)); }
void CalibrationWizard::setOrder(int order) { order_->setValue(order); }
double CalibrationWizard::defaultBiasLimitArcsec() const {
    // Half the expected sigma of the session the calibration serves: the bias it leaves then
    // adds 12 % to that sigma in quadrature, and the run lasts twice that session per
    // direction (20 min for 10-min sessions with the default 0.003 deg/sqrt(h) gyro). A fixed
    // 10" asked that gyro for 30 hours per direction.
    const double sigma =
        op::expectedSigma(station_.instrumentProfile(), context_.site.latitude_rad, context_.sessionDuration_s);
    constexpr double kFallbackArcsec = 10.0;  // a profile without a noise figure
    return std::isfinite(sigma) && sigma > 0 ? std::clamp(0.5 * units::radToArcsec(sigma), 0.1, 3600.0)
                                             : kFallbackArcsec;
}

double CalibrationWizard::biasLimit() const { return units::arcsecToRad(biasLimit_->value()); }

void CalibrationWizard::setBiasLimit(double rad) { biasLimit_->setValue(units::radToArcsec(rad)); }

void CalibrationWizard::updateRecommendation() {
    const double arw = station_.instrumentProfile().arw_rad_sqrt_s;
    const double rate = units::degToRad(rate_->value());
    recommended_s_ = arw > 0 ? recommendedDurationPerDirection(arw, context_.site.latitude_rad,
                                                               station_.instrumentProfile().tilt_rad, rate,
                                                               units::arcsecToRad(biasLimit_->value()))
                             : 0.0;
    useRecommendation_->setEnabled(recommended_s_ > 0);
    recommendation_->setText(recommendationText());
}

QString CalibrationWizard::recommendationText() const {
    const double arw = station_.instrumentProfile().arw_rad_sqrt_s;
    const double rate = units::degToRad(rate_->value());
    const double planned = turns_->value() * kTwoPi / rate;
    if (!(recommended_s_ > 0))
        return tr("The instrument profile has no gyro noise figure: no recommendation. Planned: %1 s per direction.")
            .arg(planned, 0, 'f', 0);
    const int turns = static_cast<int>(std::ceil(recommended_s_ * rate / kTwoPi - 1e-9));
    return tr("Recommended for a gyro of %1 °/√h and a first-harmonic bias of %2″ (1σ): %3 s per direction "
              "(%4 turns). Planned: %5 s per direction.")
        .arg(units::radPerSqrtSecToDegPerSqrtHour(arw), 0, 'g', 3)
        .arg(biasLimit_->value(), 0, 'f', 1)
        .arg(recommended_s_, 0, 'f', 0)
        .arg(turns)
        .arg(planned, 0, 'f', 0);
}

QString CalibrationWizard::startRun() {
    op::CalibrationRunRequest r;
    r.plan.site = context_.site;
    r.plan.tableRate_rad_s = units::degToRad(rate_->value());
    r.plan.turns = turns_->value();
    r.plan.fit.order = order_->value();
    r.biasLimit_rad = units::arcsecToRad(biasLimit_->value());
    r.turntableName = turntableName_->text().trimmed();
    r.reference = context_.loaded;
    finished_ = false;
    const QString e = run_.start(r);
    startError_->setText(e.isEmpty() ? QString() : tr("Cannot start: %1").arg(e));
    return e;
}

void CalibrationWizard::abortRun() {
    if (run_.isRunning()) {
        abort_->setEnabled(false);
        state_->setText(tr("Aborting: stopping the table…"));
        run_.abort();
    }
}

QString CalibrationWizard::statusText() const { return state_->text(); }

bool CalibrationWizard::validateCurrentPage() {
    if (currentId() == ParametersPage) return startRun().isEmpty();
    if (currentId() == SavePage) {
        const QString path = path_->text().trimmed();
        if (saved_ == path) return true;
        const QString e = saveTo(path);
        saveError_->setText(e);
        return e.isEmpty();
    }
    return QWizard::validateCurrentPage();
}

void CalibrationWizard::onState(session::CalibrationState state, const QString& detail) {
    state_->setText(detail.isEmpty() ? stateText(state) : tr("%1: %2").arg(stateText(state), detail));
}

void CalibrationWizard::onProgress(int run, double done, double planned) {
    const QString direction = run == 0 ? tr("first direction") : tr("second direction");
    runProgress_->setText(tr("Run %1 of 2 (%2): %3 of %4 turns")
                              .arg(run + 1)
                              .arg(direction)
                              .arg(done, 0, 'f', 2)
                              .arg(planned, 0, 'f', 0));
    if (planned > 0) progress_->setValue(static_cast<int>(std::lround(500.0 * (run + std::min(1.0, done / planned)))));
}

void CalibrationWizard::onFinished(const op::CalibrationRunResult& r) {
    finished_ = true;
    abort_->setEnabled(false);
    using S = session::CalibrationState;
    if (r.valid) {
        progress_->setValue(1000);
        state_->setText(tr("Done: the fit is ready. Press Next to see it."));
        showResult();
    } else if (r.outcome.state == S::Done) {
        state_->setText(tr("No calibration: %1").arg(QString::fromStdString(r.outcome.fit.problem)));
    } else {
        state_->setText(
            tr("%1: %2. The recorded runs are kept in the archive.").arg(stateText(r.outcome.state), r.outcome.reason));
    }
    if (QWizardPage* p = page(RunningPage)) emit p->completeChanged();
}

void CalibrationWizard::showResult() {
    const op::CalibrationRunResult& r = run_.result();
    const CalibrationFit& fit = r.outcome.fit;
    QList<QPointF> fitted, lower, upper, observed, residual;
    for (const CalibrationCurvePoint& c : fit.curve) {
        const double x = units::radToDeg(c.angle_rad);
        fitted << QPointF(x, arcsec(c.fitted_rad));
        lower << QPointF(x, arcsec(c.fitted_rad - c.sigma_rad));
        upper << QPointF(x, arcsec(c.fitted_rad + c.sigma_rad));
        if (c.count > 0 && std::isfinite(c.observed_rad)) {
            observed << QPointF(x, arcsec(c.observed_rad));
            residual << QPointF(x, arcsec(c.residual_rad));
        }
    }
    curvePlot_->setBand(0, lower, upper);
    curvePlot_->setPoints(0, fitted);
    curvePlot_->setPoints(1, observed);
    residualPlot_->setPoints(0, residual);
    QList<QPointF> difference;
    if (r.comparison)
        for (std::size_t i = 0; i < r.comparison->angle_rad.size(); ++i)
            difference << QPointF(units::radToDeg(r.comparison->angle_rad[i]), arcsec(r.comparison->difference_rad[i]));
    residualPlot_->setPoints(1, difference);
    residualPlot_->setTitle(r.comparison ? tr("Residuals, and the difference from the loaded calibration")
                                         : tr("Residuals"));

    harmonics_->setRowCount(static_cast<int>(fit.harmonics.size()));
    for (int row = 0; row < static_cast<int>(fit.harmonics.size()); ++row) {
        const FittedHarmonic& h = fit.harmonics[static_cast<std::size_t>(row)];
        const QStringList cells{QString::number(h.k), pm(h.sin, h.sigmaSin), pm(h.cos, h.sigmaCos),
                                QString::number(arcsec(std::hypot(h.sin, h.cos)), 'f', 4)};
        for (int col = 0; col < cells.size(); ++col) {
            auto* item = new QTableWidgetItem(cells[col]);
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            harmonics_->setItem(row, col, item);
        }
    }
    summary_->setText(tr("%1 turns CW, %2 turns CCW at %3 °/s.\nUncompensated, this error would bias north-finding "
                         "by up to %4°.\nBias left by the first harmonic's standard error: %5″ (1σ).\n"
                         "Earth-rate ratio %6, residual rms %7″, gyro noise found %8 °/√h.")
                          .arg(fit.positive.turns, 0, 'f', 2)
                          .arg(fit.negative.turns, 0, 'f', 2)
                          .arg(units::radToDeg(std::abs(fit.positive.rate_rad_s)), 0, 'f', 2)
                          .arg(units::radToDeg(r.predictedMaxBias_rad), 0, 'f', 4)
                          .arg(arcsec(r.firstHarmonicBiasSigma_rad), 0, 'f', 2)
                          .arg(fit.earthRateRatio, 0, 'f', 4)
                          .arg(arcsec(fit.residualRms_rad), 0, 'f', 4)
                          .arg(units::radPerSqrtSecToDegPerSqrtHour(fit.arw_rad_sqrt_s), 0, 'g', 3));
    warning_->setText(resultWarningText());
    // A calibration worse than asked for is not offered as the new current one by default:
    // clicking through would replace a good calibration with it.
    loadAfterSave_->setChecked(!r.biasAboveLimit);
    if (r.comparison) {
        comparison_->setText(tr("Against the loaded calibration %1: rms difference %2″, largest %3″; the predicted "
                                "azimuth bias changes by up to %4″.")
                                 .arg(context_.loadedName)
                                 .arg(arcsec(r.comparison->rmsDifference_rad), 0, 'f', 4)
                                 .arg(arcsec(r.comparison->maxDifference_rad), 0, 'f', 4)
                                 .arg(arcsec(r.comparison->maxBiasChange_rad), 0, 'f', 1));
    } else {
        comparison_->setText(tr("No calibration is loaded: nothing to compare with."));
    }
}

QString CalibrationWizard::resultWarningText() const {
    const op::CalibrationRunResult& r = run_.result();
    QStringList lines;
    if (r.biasAboveLimit)
        lines << tr("Warning: the first harmonic's standard error leaves %1″ of azimuth bias (1σ), above the limit of "
                    "%2″. Calibrate with more turns.")
                     .arg(arcsec(r.firstHarmonicBiasSigma_rad), 0, 'f', 1)
                     .arg(biasLimit_->value(), 0, 'f', 1);
    for (const std::string& w : r.outcome.fit.warnings) lines << tr("Warning: %1").arg(QString::fromStdString(w));
    return lines.join(QLatin1Char('\n'));
}

QString CalibrationWizard::saveTo(const QString& path) {
    if (!run_.result().valid) return tr("There is no valid calibration to save.");
    if (path.trimmed().isEmpty()) return tr("Choose a file to save the calibration to.");
    if (std::string e = writeCalibrationFile(path.toStdString(), run_.result().calibration); !e.empty())
        return tr("Cannot save the calibration: %1").arg(QString::fromStdString(e));
    saved_ = path;
    if (path_->text().trimmed() != path) path_->setText(path);
    saveError_->clear();
    return {};
}

void CalibrationWizard::browse() {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Save calibration"), path_->text(), tr("Calibration files (*.json)"));
    if (!path.isEmpty())
        path_->setText(path.endsWith(QStringLiteral(".json"), Qt::CaseInsensitive) ? path
                                                                                   : path + QStringLiteral(".json"));
}

void CalibrationWizard::accept() {
    if (!saved_.isEmpty() && loadAfterSave_->isChecked()) emit loadCalibrationRequested(saved_);
    QWizard::accept();
}

void CalibrationWizard::reject() {
    // Cancel mid-run stops the table; CalibrationRun's destructor ends the archive sessions.
    abortRun();
    QWizard::reject();
}

}  // namespace nf::ui
