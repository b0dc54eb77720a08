// The Qt Charts implementation of TimePlot, tuned for live data: one replace() per series per
// refresh, no animations, no antialiasing, axes touched only when their range really changes
// (a y autoscale with hysteresis; x ticks at fixed multiples so scrolling does not re-layout),
// raster by default; OpenGL line series only on request (setOpenGlRequested) and where the
// platform has OpenGL (never offscreen/minimal).
#pragma once

#include <QList>
#include <QPointF>
#include <QVector>

#include "ui/plot/time_plot.h"

QT_BEGIN_NAMESPACE
class QChart;
class QChartView;
class QLineSeries;
class QAreaSeries;
class QValueAxis;
QT_END_NAMESPACE

namespace nf::ui {

class ChartsTimePlot : public TimePlot {
    Q_OBJECT
public:
    explicit ChartsTimePlot(QWidget* parent = nullptr);
    ~ChartsTimePlot() override;

    void setTitle(const QString& title) override;
    void setAxisTitles(const QString& x, const QString& y) override;
    int addSeries(const QString& name, const QColor& color) override;
    int addBand(const QString& name, const QColor& color) override;
    void setSeriesName(int series, const QString& name) override;
    void setBandName(int band, const QString& name) override;
    void setPoints(int series, const QList<QPointF>& points) override;
    void setBand(int band, const QList<QPointF>& lower, const QList<QPointF>& upper) override;
    void setXRange(double min, double max) override;
    void setYRange(double min, double max) override;
    int plotWidth() const override;
    void zoomX(double factor) override;
    void resetZoom() override;
    bool isZoomed() const override { return zoomed_; }
    double visibleXMin() const override;
    double visibleXMax() const override;

    // ---- inspection (tests, diagnostics) ----
    int seriesCount() const { return static_cast<int>(lines_.size()); }
    int bandCount() const { return static_cast<int>(bands_.size()); }
    /// Points of a line series / of a band's edges as the chart holds them.
    QList<QPointF> points(int series) const;
    QList<QPointF> bandLower(int band) const;
    QList<QPointF> bandUpper(int band) const;
    double yMin() const;  ///< the y axis range on screen
    double yMax() const;
    bool usesOpenGL() const { return openGl_; }
    QChart* chart() const { return chart_; }
    /// Whether line series here use OpenGL: only when requested (the operator's setting), on
    /// a real windowing platform (not offscreen, minimal or vnc) on which an OpenGL context can
    /// be created; NF_NO_OPENGL=1 says no whatever the setting. Plots made before a change
    /// keep what they were made with.
    static bool openGlAvailable();
    static void setOpenGlRequested(bool requested);
    static bool openGlRequested();

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    int xTickTarget() const;  ///< about how many tick intervals the x axis has room for
    int yTickTarget() const;
    struct Extent {  // y extent of what a series holds
        double min = 0.0, max = 0.0;
        bool valid = false;
        void of(const QList<QPointF>& points);
    };
    struct Line {
        QLineSeries* series = nullptr;
        Extent extent;
    };
    struct Band {
        QAreaSeries* area = nullptr;
        QLineSeries* lower = nullptr;
        QLineSeries* upper = nullptr;
        Extent extent;
    };
    void applyX(double min, double max);
    void autoscaleY();
    void setAxisY(double min, double max);
    void updateLegend();

    QChartView* view_ = nullptr;
    QChart* chart_ = nullptr;
    QValueAxis* axisX_ = nullptr;
    QValueAxis* axisY_ = nullptr;
    QVector<Line> lines_;
    QVector<Band> bands_;
    bool openGl_ = false;
    double dataXMin_ = 0.0, dataXMax_ = 1.0;  // last setXRange
    bool zoomed_ = false;
    double zoomMin_ = 0.0, zoomMax_ = 1.0;
    bool fixedY_ = false;
    double shownXMin_ = 0.0, shownXMax_ = 0.0, shownYMin_ = 0.0, shownYMax_ = 0.0;
    double tickInterval_ = 0.0;
    int shownXTicks_ = 0, shownYTicks_ = 0;  ///< the targets the axes were laid out for
};

}  // namespace nf::ui
