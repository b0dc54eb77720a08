#include "ui/live_plots_panel.h"

#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>
#include <QtDebug>

#include <algorithm>
#include <utility>
#include <cmath>

#include "core/units.h"
#include "ui/plot/decimate.h"

namespace nf::ui {

namespace {

// Display units: every conversion is linear, so it is applied to the decimated points
// (min/max survive scaling) instead of to the whole window.
const double kRadToDeg = units::radToDeg(1.0);
const double kRadPerSecToDegPerHour = units::radPerSecToDegPerHour(1.0);

// Pixels per decimation column. A Qt Charts line update costs in proportion to its points
// (the series outlines the whole path for hit-testing), and at ten samples per pixel a
// 2-pixel column's first/min/max/last draws the same envelope and spikes as a 1-pixel one.
constexpr int kPixelsPerColumn = 2;

// The scrolling plots move their time axis in steps of this fraction of the window, not on
// every refresh: changing an axis re-lays out its labels and re-maps every series, which
// doubled the cost of a refresh.
constexpr double kScrollStep = 0.05;

// Smallest half height of the convergence plot: below this the azimuth is as good as fixed.
constexpr double kMinConvergenceHalf_deg = 0.002;

// 1, 2 or 5 times a power of ten, at least v.
double niceCeiling(double v) {
    const double power = std::pow(10.0, std::floor(std::log10(v)));
    for (double m : {1.0, 2.0, 5.0})
        if (m * power >= v) return m * power;
    return 10.0 * power;
}

}  // namespace

LivePlotsPanel::LivePlotsPanel(QWidget* parent) : QWidget(parent) {
    // Titles and axis titles are set in retranslate().
    struct Spec {
        QString name;
        QColor color;
    };
    const Spec specs[kPlotCount] = {
        {tr("gyro"), QColor(31, 119, 180)},    {tr("encoder"), QColor(44, 160, 44)},
        {tr("encoder"), QColor(255, 127, 14)}, {tr("residual"), QColor(148, 103, 189)},
        {tr("azimuth"), QColor(214, 39, 40)},
    };
    for (int i = 0; i < kPlotCount; ++i) {
        TimePlot* p = createTimePlot(this);
        p->addSeries(specs[i].name, specs[i].color);
        plots_[i] = p;
        // A zoom needs the points of the new range (also while paused).
        connect(p, &TimePlot::zoomChanged, this, &LivePlotsPanel::refreshNow);
    }
    plot(Plot::Convergence)->addBand(tr("±1σ"), QColor(214, 39, 40));

    pauseButton_ = new QToolButton(this);
    pauseButton_->setCheckable(true);
    pauseButton_->setIcon(style()->standardIcon(QStyle::SP_MediaPause));
    pauseButton_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    connect(pauseButton_, &QToolButton::toggled, this, &LivePlotsPanel::setPaused);
    auto* resetZoom = new QToolButton(this);
    resetZoomButton_ = resetZoom;
    connect(resetZoom, &QToolButton::clicked, this, [this] {
        for (TimePlot* p : plots_) p->resetZoom();
    });

    auto* tools = new QHBoxLayout;
    tools->setContentsMargins(0, 0, 0, 0);
    tools->addWidget(pauseButton_);
    tools->addWidget(resetZoom);
    tools->addStretch(1);

    auto* grid = new QGridLayout;
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setSpacing(2);
    grid->addWidget(plot(Plot::GyroRate), 0, 0);
    grid->addWidget(plot(Plot::Residual), 0, 1);
    grid->addWidget(plot(Plot::TableAngle), 1, 0);
    grid->addWidget(plot(Plot::TableRate), 1, 1);
    grid->addWidget(plot(Plot::Convergence), 2, 0, 1, 2);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(tools);
    layout->addLayout(grid, 1);

    timer_.setInterval(1000 / kRefreshHz);
    connect(&timer_, &QTimer::timeout, this, &LivePlotsPanel::onTick);
    retranslate();
}

LivePlotsPanel::~LivePlotsPanel() = default;

// Titles, legends and buttons, again on a language change (live switching).
void LivePlotsPanel::retranslate() {
    const std::pair<QString, QString> titles[kPlotCount] = {
        {tr("Gyro rate"), tr("°/s")},
        {tr("Table angle"), tr("°")},
        {tr("Table rate"), tr("°/s")},
        {tr("Residual"), tr("°/h")},
        {tr("Azimuth convergence"), convergenceUnitText()},
    };
    const QString names[kPlotCount] = {tr("gyro"), tr("encoder"), tr("encoder"), tr("residual"), tr("azimuth")};
    for (int i = 0; i < kPlotCount; ++i) {
        plots_[i]->setTitle(titles[i].first);
        plots_[i]->setAxisTitles(tr("time (s)"), titles[i].second);
        plots_[i]->setSeriesName(0, names[i]);
    }
    plot(Plot::Convergence)->setBandName(0, tr("±1σ"));
    pauseButton_->setText(tr("Pause"));
    pauseButton_->setToolTip(tr("Freeze the plots (the session goes on)"));
    resetZoomButton_->setText(tr("Reset zoom"));
    resetZoomButton_->setToolTip(tr("Follow the data again (the mouse wheel zooms the time axis)"));
}

// The convergence plot shows the azimuth in the operator's unit (DMS as decimal degrees: an
// axis cannot tick in minutes and seconds usefully).
double LivePlotsPanel::convergenceScale() const {
    switch (unit_) {
    case units::AngleUnit::Mil: return units::radToMil(1.0);
    case units::AngleUnit::Mil6000: return units::radToMil6000(1.0);
    case units::AngleUnit::Gon: return units::radToGon(1.0);
    default: return kRadToDeg;
    }
}

QString LivePlotsPanel::convergenceUnitText() const {
    switch (unit_) {
    case units::AngleUnit::Mil: return tr("mil");
    case units::AngleUnit::Mil6000: return tr("mil (6000)");
    case units::AngleUnit::Gon: return tr("gon");
    default: return tr("°");
    }
}

void LivePlotsPanel::setAngleUnit(units::AngleUnit unit) {
    if (unit == unit_) return;
    unit_ = unit;
    convYMin_ = convYMax_ = 0.0;  // re-centred in the new unit
    plot(Plot::Convergence)->setAxisTitles(tr("time (s)"), convergenceUnitText());
    refreshNow();
}

void LivePlotsPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(event);
}

void LivePlotsPanel::setSource(const op::LiveSignals* source) {
    source_ = source;
    shownAny_ = false;
    frozen_.reset();
    if (pauseButton_->isChecked()) {
        const QSignalBlocker block(pauseButton_);
        pauseButton_->setChecked(false);
        emit pausedChanged(false);
    }
    if (source_) refreshNow();
    else showFrame(op::LiveFrame{});  // nothing to show: empty plots, not the last session's
}

void LivePlotsPanel::start() { timer_.start(); }
void LivePlotsPanel::stop() { timer_.stop(); }

void LivePlotsPanel::setPaused(bool paused) {
    if (paused == isPaused()) return;
    if (paused) {
        if (!source_) return;
        frozen_ = std::make_unique<op::LiveSnapshot>(source_->snapshot());
    } else {
        frozen_.reset();
    }
    {
        const QSignalBlocker block(pauseButton_);
        pauseButton_->setChecked(paused);
    }
    emit pausedChanged(paused);
    refreshNow();
}

void LivePlotsPanel::setWindow(double seconds) {
    if (!(seconds > 0.0) || !std::isfinite(seconds)) {
        qWarning("LivePlotsPanel::setWindow: the window must be a positive number of seconds, not %g", seconds);
        return;
    }
    window_ = seconds;
    refreshNow();
}

void LivePlotsPanel::onTick() {
    if (!source_ || isPaused()) return;
    // Nothing new: no work at all (the plots keep what they show).
    if (shownAny_ && source_->revision() == shownRevision_) return;
    refreshNow();
}

void LivePlotsPanel::refreshNow() {
    if (frozen_) {
        showFrame(frozen_->frame());
    } else if (source_) {
        shownRevision_ = source_->revision();
        shownAny_ = true;
        showFrame(source_->frame());
    } else {
        return;
    }
    ++refreshCount_;
}

void LivePlotsPanel::showFrame(const op::LiveFrame& frame) {
    const double window = std::min(window_, frame.window_s > 0 ? frame.window_s : window_);
    // A fixed [0, window] until the window has filled, then scrolling with the latest sample
    // in steps: the newest data is always in the last step of the plot.
    const double step = kScrollStep * window;
    const double xMax = std::max(std::ceil(frame.latest_s / step) * step, window);
    const double xMin = xMax - window;
    showSeries(Plot::GyroRate, frame.gyroRate, xMin, xMax, kRadToDeg);
    showSeries(Plot::TableAngle, frame.tableAngle, xMin, xMax, kRadToDeg);
    showSeries(Plot::TableRate, frame.tableRate, xMin, xMax, kRadToDeg);
    showSeries(Plot::Residual, frame.residual, xMin, xMax, kRadPerSecToDegPerHour);
    showConvergence(frame.convergence);
}

void LivePlotsPanel::showSeries(Plot which, const op::SeriesView& view, double xMin, double xMax, double scale) {
    TimePlot* p = plot(which);
    p->setXRange(xMin, xMax);
    p->setPoints(0, decimateMinMax(view.t.data(), view.y.data(), view.size(), p->visibleXMin(), p->visibleXMax(),
                                   p->plotWidth() / kPixelsPerColumn, scale));
}

void LivePlotsPanel::showConvergence(const op::ConvergenceView& view) {
    TimePlot* p = plot(Plot::Convergence);
    if (view.empty()) {
        p->setPoints(0, {});
        p->setBand(0, {}, {});
        return;
    }
    // The whole session so far, the axis extended in nice steps (not every second).
    const double last = std::max(view.t.back(), 1.0);
    const double step = niceCeiling(last / 5.0);
    p->setXRange(0.0, std::ceil(last / step) * step);
    const std::vector<std::size_t> keep =
        decimateMinMaxIndices(view.t.data(), view.azimuth.data(), view.size(), p->visibleXMin(), p->visibleXMax(),
                              p->plotWidth() / kPixelsPerColumn);
    const double f = convergenceScale();
    QList<QPointF> line, lower, upper;
    line.reserve(static_cast<qsizetype>(keep.size()));
    lower.reserve(line.capacity());
    upper.reserve(line.capacity());
    for (std::size_t i : keep) {
        const double t = view.t[i], az = view.azimuth[i] * f, s = view.sigma[i] * f;
        line.append({t, az});
        lower.append({t, az - s});
        upper.append({t, az + s});
    }
    p->setPoints(0, line);
    p->setBand(0, lower, upper);
    // Centred on the latest estimate, a few sigma high: the early, far-off estimates run in
    // from the edge as the band closes in. Moved only when the estimate leaves the middle
    // half or sigma changes by a quarter, so the axis is not re-laid out each second.
    const double latest = view.azimuth.back() * f;
    const double half = std::max(4.0 * view.sigma.back() * f, kMinConvergenceHalf_deg / kRadToDeg * f);
    const double shownHalf = 0.5 * (convYMax_ - convYMin_);
    const double shownMid = 0.5 * (convYMax_ + convYMin_);
    if (!(shownHalf > 0.0) || std::abs(latest - shownMid) > 0.5 * shownHalf ||
        std::abs(half / shownHalf - 1.0) > 0.25) {
        convYMin_ = latest - half;
        convYMax_ = latest + half;
        p->setYRange(convYMin_, convYMax_);
    }
}

}  // namespace nf::ui
