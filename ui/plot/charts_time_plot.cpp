#include "ui/plot/charts_time_plot.h"

#include <QAreaSeries>
#include <QChart>
#include <QChartView>
#include <QGuiApplication>
#include <QLegend>
#include <QLineSeries>
#include <QOpenGLContext>
#include <QValueAxis>
#include <QResizeEvent>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <QtDebug>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <utility>

namespace nf::ui {

namespace {

// 1, 2 or 5 times a power of ten, at least `raw`: tick intervals people can read.
double niceStep(double raw) {
    if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    const double m = raw / power;
    return (m <= 1.0 ? 1.0 : m <= 2.0 ? 2.0 : m <= 5.0 ? 5.0 : 10.0) * power;
}

// Decimals that show the step (labels of a 0.05 step need two).
QString labelFormat(double step) {
    const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 9);
    return QStringLiteral("%.%1f").arg(decimals);
}

// Room per tick label: a narrow plot (the job dock open at 1280×720) gets fewer ticks instead
// of labels run together ("5060708090").
constexpr int kPixelsPerXTick = 60;
constexpr int kPixelsPerYTick = 40;

// The wheel zooms the x axis (QChartView's own handling would scroll the scene).
class WheelChartView : public QChartView {
public:
    WheelChartView(QChart* chart, QWidget* parent, std::function<void(double)> zoom)
        : QChartView(chart, parent), zoom_(std::move(zoom)) {}

protected:
    void wheelEvent(QWheelEvent* event) override {
        const double steps = event->angleDelta().y() / 120.0;
        if (steps != 0.0) zoom_(std::pow(1.25, steps));
        event->accept();
    }

private:
    std::function<void(double)> zoom_;
};

}  // namespace

void ChartsTimePlot::Extent::of(const QList<QPointF>& points) {
    valid = false;
    for (const QPointF& p : points) {
        const double y = p.y();
        if (!std::isfinite(y)) continue;
        if (!valid) {
            min = max = y;
            valid = true;
        } else {
            min = std::min(min, y);
            max = std::max(max, y);
        }
    }
}

namespace {
bool openGlWanted = false;  // raster unless the operator asks (see the header)
}  // namespace

void ChartsTimePlot::setOpenGlRequested(bool requested) { openGlWanted = requested; }
bool ChartsTimePlot::openGlRequested() { return openGlWanted; }

bool ChartsTimePlot::openGlAvailable() {
    if (!openGlWanted) return false;
    static const bool platformHasOpenGl = [] {
        const QString platform = QGuiApplication::platformName();
        if (platform.isEmpty() || platform == QLatin1String("offscreen") || platform == QLatin1String("minimal") ||
            platform == QLatin1String("vnc"))
            return false;
        if (qEnvironmentVariableIntValue("NF_NO_OPENGL") != 0) return false;
        QOpenGLContext context;
        return context.create();
    }();
    return platformHasOpenGl;
}

ChartsTimePlot::ChartsTimePlot(QWidget* parent) : TimePlot(parent), openGl_(openGlAvailable()) {
    chart_ = new QChart();
    chart_->setAnimationOptions(QChart::NoAnimation);
    chart_->setBackgroundRoundness(0);
    chart_->setDropShadowEnabled(false);
    chart_->setMargins(QMargins(2, 2, 2, 2));
    QFont small = font();
    small.setPointSizeF(std::max(6.0, small.pointSizeF() * 0.8));
    chart_->legend()->setFont(small);
    chart_->legend()->setAlignment(Qt::AlignTop);
    chart_->legend()->setVisible(false);
    QFont titleFont = small;
    titleFont.setBold(true);
    chart_->setTitleFont(titleFont);

    axisX_ = new QValueAxis(chart_);
    axisY_ = new QValueAxis(chart_);
    for (QValueAxis* axis : {axisX_, axisY_}) {
        axis->setLabelsFont(small);
        axis->setTitleFont(small);
        // Ticks at multiples of an interval: as the window scrolls the labels move with the
        // data instead of changing text (and width) every refresh.
        axis->setTickType(QValueAxis::TicksDynamic);
        axis->setTickAnchor(0.0);
        axis->setMinorTickCount(0);
    }
    chart_->addAxis(axisX_, Qt::AlignBottom);
    chart_->addAxis(axisY_, Qt::AlignLeft);
    applyX(dataXMin_, dataXMax_);
    setAxisY(0.0, 1.0);

    view_ = new WheelChartView(chart_, this, [this](double factor) { zoomX(factor); });
    view_->setRenderHint(QPainter::Antialiasing, false);
    view_->setFrameShape(QFrame::NoFrame);
    // (The default minimal viewport update measured cheaper than full updates: a refresh
    // then repaints the plot area, not the axis labels and the title.)
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(view_);
}

ChartsTimePlot::~ChartsTimePlot() = default;

void ChartsTimePlot::setTitle(const QString& title) { chart_->setTitle(title); }

void ChartsTimePlot::setAxisTitles(const QString& x, const QString& y) {
    axisX_->setTitleText(x);
    axisY_->setTitleText(y);
}

int ChartsTimePlot::addSeries(const QString& name, const QColor& color) {
    auto* series = new QLineSeries(chart_);
    series->setName(name);
    QPen pen(color);
    pen.setWidth(1);
    pen.setCosmetic(true);
    series->setPen(pen);
    series->setUseOpenGL(openGl_);
    chart_->addSeries(series);
    series->attachAxis(axisX_);
    series->attachAxis(axisY_);
    lines_.append(Line{series, {}});
    updateLegend();
    return static_cast<int>(lines_.size()) - 1;
}

int ChartsTimePlot::addBand(const QString& name, const QColor& color) {
    Band band;
    band.area = new QAreaSeries(chart_);
    band.lower = new QLineSeries(band.area);
    band.upper = new QLineSeries(band.area);
    band.area->setLowerSeries(band.lower);
    band.area->setUpperSeries(band.upper);
    band.area->setName(name);
    QColor fill = color;
    fill.setAlpha(60);
    band.area->setBrush(fill);
    band.area->setPen(Qt::NoPen);
    chart_->addSeries(band.area);
    band.area->attachAxis(axisX_);
    band.area->attachAxis(axisY_);
    bands_.append(band);
    updateLegend();
    return static_cast<int>(bands_.size()) - 1;
}

void ChartsTimePlot::setSeriesName(int series, const QString& name) {
    if (series < 0 || series >= lines_.size()) {
        qWarning("TimePlot::setSeriesName: no series %d (this plot has %d)", series, static_cast<int>(lines_.size()));
        return;
    }
    lines_[series].series->setName(name);
}

void ChartsTimePlot::setBandName(int band, const QString& name) {
    if (band < 0 || band >= bands_.size()) {
        qWarning("TimePlot::setBandName: no band %d (this plot has %d)", band, static_cast<int>(bands_.size()));
        return;
    }
    bands_[band].area->setName(name);
}

void ChartsTimePlot::updateLegend() { chart_->legend()->setVisible(lines_.size() + bands_.size() > 1); }

void ChartsTimePlot::setPoints(int series, const QList<QPointF>& points) {
    if (series < 0 || series >= lines_.size()) {
        qWarning("TimePlot::setPoints: no series %d (this plot has %d)", series, static_cast<int>(lines_.size()));
        return;
    }
    Line& line = lines_[series];
    // The same points again (the convergence plot changes once per estimate, not per refresh):
    // a replace would still re-map the series and repaint the whole plot area.
    if (line.series->points() == points) return;
    line.series->replace(points);
    line.extent.of(points);
    autoscaleY();
}

void ChartsTimePlot::setBand(int band, const QList<QPointF>& lower, const QList<QPointF>& upper) {
    if (band < 0 || band >= bands_.size()) {
        qWarning("TimePlot::setBand: no band %d (this plot has %d)", band, static_cast<int>(bands_.size()));
        return;
    }
    if (lower.size() != upper.size()) {
        qWarning("TimePlot::setBand: lower and upper edges differ in length (%d, %d)", static_cast<int>(lower.size()),
                 static_cast<int>(upper.size()));
        return;
    }
    Band& b = bands_[band];
    if (b.lower->points() == lower && b.upper->points() == upper) return;  // as for setPoints
    b.lower->replace(lower);
    b.upper->replace(upper);
    Extent lo, hi;
    lo.of(lower);
    hi.of(upper);
    b.extent = lo;
    if (hi.valid) {
        if (!b.extent.valid) b.extent = hi;
        b.extent.min = std::min(b.extent.min, hi.min);
        b.extent.max = std::max(b.extent.max, hi.max);
    }
    autoscaleY();
}

void ChartsTimePlot::setXRange(double min, double max) {
    if (!(max > min) || !std::isfinite(min) || !std::isfinite(max)) {
        qWarning("TimePlot::setXRange: empty or non-finite range [%g, %g]", min, max);
        return;
    }
    dataXMin_ = min;
    dataXMax_ = max;
    if (!zoomed_) applyX(min, max);
}

void ChartsTimePlot::applyX(double min, double max) {
    if (min == shownXMin_ && max == shownXMax_) return;
    const double step = niceStep((max - min) / xTickTarget());
    if (step != tickInterval_) {
        tickInterval_ = step;
        axisX_->setTickInterval(step);
        axisX_->setLabelFormat(labelFormat(step));
    }
    axisX_->setRange(min, max);
    shownXMin_ = min;
    shownXMax_ = max;
}

void ChartsTimePlot::setYRange(double min, double max) {
    if (!std::isfinite(min) || !std::isfinite(max)) {
        qWarning("TimePlot::setYRange: non-finite range [%g, %g]", min, max);
        return;
    }
    fixedY_ = min < max;
    if (fixedY_) setAxisY(min, max);
    else autoscaleY();
}

void ChartsTimePlot::setAxisY(double min, double max) {
    if (min == shownYMin_ && max == shownYMax_) return;
    const double step = niceStep((max - min) / yTickTarget());
    axisY_->setTickInterval(step);
    axisY_->setLabelFormat(labelFormat(step));
    axisY_->setRange(min, max);
    shownYMin_ = min;
    shownYMax_ = max;
}

void ChartsTimePlot::autoscaleY() {
    if (fixedY_) return;
    Extent all;
    const auto merge = [&all](const Extent& e) {
        if (!e.valid) return;
        if (!all.valid) {
            all = e;
            return;
        }
        all.min = std::min(all.min, e.min);
        all.max = std::max(all.max, e.max);
    };
    for (const Line& l : lines_) merge(l.extent);
    for (const Band& b : bands_) merge(b.extent);
    if (!all.valid) return;
    // Hysteresis: the axis moves only when the data leaves it or has shrunk to under a
    // third of it, so noise does not re-layout the chart on every refresh.
    const double shown = shownYMax_ - shownYMin_;
    if (all.min >= shownYMin_ && all.max <= shownYMax_ && (all.max - all.min) >= 0.3 * shown) return;
    const double span = std::max(all.max - all.min, 1e-9 * std::max(1.0, std::abs(all.max)));
    const double step = niceStep(1.2 * span / 5.0);
    const double lo = std::floor((all.min - 0.1 * span) / step) * step;
    const double hi = std::ceil((all.max + 0.1 * span) / step) * step;
    setAxisY(lo, hi);
}

int ChartsTimePlot::xTickTarget() const { return std::clamp(width() / kPixelsPerXTick, 2, 6); }
int ChartsTimePlot::yTickTarget() const { return std::clamp(height() / kPixelsPerYTick, 2, 5); }

void ChartsTimePlot::resizeEvent(QResizeEvent* event) {
    TimePlot::resizeEvent(event);
    // The tick intervals follow the size: lay both axes out again when the targets change.
    if (xTickTarget() != shownXTicks_) {
        shownXTicks_ = xTickTarget();
        const double min = shownXMin_, max = shownXMax_;
        shownXMin_ = shownXMax_ = std::numeric_limits<double>::quiet_NaN();
        tickInterval_ = 0.0;
        applyX(min, max);
    }
    if (yTickTarget() != shownYTicks_) {
        shownYTicks_ = yTickTarget();
        const double min = shownYMin_, max = shownYMax_;
        shownYMin_ = shownYMax_ = std::numeric_limits<double>::quiet_NaN();
        setAxisY(min, max);
    }
}

int ChartsTimePlot::plotWidth() const {
    const double w = chart_->plotArea().width() * devicePixelRatioF();
    if (w >= 1.0) return static_cast<int>(w);
    // Not laid out yet: the widget's width is the best guess.
    return std::max(100, static_cast<int>(width() * devicePixelRatioF()));
}

void ChartsTimePlot::zoomX(double factor) {
    if (!(factor > 0.0) || !std::isfinite(factor)) {
        qWarning("TimePlot::zoomX: factor must be positive and finite, not %g", factor);
        return;
    }
    const double centre = 0.5 * (visibleXMin() + visibleXMax());
    const double half = 0.5 * (visibleXMax() - visibleXMin()) / factor;
    if (!(half > 0.0) || !std::isfinite(half)) return;
    zoomed_ = true;
    zoomMin_ = centre - half;
    zoomMax_ = centre + half;
    applyX(zoomMin_, zoomMax_);
    emit zoomChanged();
}

void ChartsTimePlot::resetZoom() {
    if (!zoomed_) return;
    zoomed_ = false;
    applyX(dataXMin_, dataXMax_);
    emit zoomChanged();
}

double ChartsTimePlot::visibleXMin() const { return zoomed_ ? zoomMin_ : dataXMin_; }
double ChartsTimePlot::visibleXMax() const { return zoomed_ ? zoomMax_ : dataXMax_; }

QList<QPointF> ChartsTimePlot::points(int series) const {
    if (series < 0 || series >= lines_.size()) return {};
    return lines_[series].series->points();
}

QList<QPointF> ChartsTimePlot::bandLower(int band) const {
    if (band < 0 || band >= bands_.size()) return {};
    return bands_[band].lower->points();
}

QList<QPointF> ChartsTimePlot::bandUpper(int band) const {
    if (band < 0 || band >= bands_.size()) return {};
    return bands_[band].upper->points();
}

double ChartsTimePlot::yMin() const { return axisY_->min(); }
double ChartsTimePlot::yMax() const { return axisY_->max(); }

TimePlot* createTimePlot(QWidget* parent) { return new ChartsTimePlot(parent); }

}  // namespace nf::ui
