// The ui layer's plotting interface: a time-series plot with a few named series and an
// optional shaded band. Widgets that plot talk only to this, so the chart library behind it
// (Qt Charts today, createTimePlot()) can be swapped without touching them.
//
// Callers hand over points already decimated to the plot width (decimateMinMax()), and set
// each series once per refresh: an implementation does one replace() per series, never
// appends point by point, and runs no animations.
#pragma once

#include <QColor>
#include <QList>
#include <QPointF>
#include <QString>
#include <QWidget>

namespace nf::ui {

class TimePlot : public QWidget {
    Q_OBJECT
public:
    using QWidget::QWidget;
    ~TimePlot() override = default;

    virtual void setTitle(const QString& title) = 0;
    virtual void setAxisTitles(const QString& x, const QString& y) = 0;
    /// A line series; returns its id (0, 1, ...).
    virtual int addSeries(const QString& name, const QColor& color) = 0;
    /// A shaded band between two point lists of equal x (e.g. estimate +- sigma); returns its id.
    virtual int addBand(const QString& name, const QColor& color) = 0;
    /// Rename a series / a band (the legend follows): a live language switch.
    virtual void setSeriesName(int series, const QString& name) = 0;
    virtual void setBandName(int band, const QString& name) = 0;
    /// Replace all points of a series (one replace() of the underlying chart series).
    virtual void setPoints(int series, const QList<QPointF>& points) = 0;
    virtual void setBand(int band, const QList<QPointF>& lower, const QList<QPointF>& upper) = 0;
    virtual void setXRange(double min, double max) = 0;
    /// Fixed y range; autoscale (the default) when min >= max.
    virtual void setYRange(double min, double max) = 0;
    /// Width of the plot area in device pixels: the decimation target.
    virtual int plotWidth() const = 0;
    /// Zoom the x axis by a factor about the centre (mouse wheel does the same); resetZoom()
    /// goes back to following the data.
    virtual void zoomX(double factor) = 0;
    virtual void resetZoom() = 0;
    virtual bool isZoomed() const = 0;
    /// The x range on screen: the zoomed one while zoomed, else the last setXRange(). The
    /// range to decimate for.
    virtual double visibleXMin() const = 0;
    virtual double visibleXMax() const = 0;

signals:
    /// The visible x range changed by zooming (wheel, zoomX, resetZoom): re-decimate.
    void zoomChanged();
};

/// The plot implementation of this build (Qt Charts; raster, OpenGL series only on request
/// and where the platform supports it).
TimePlot* createTimePlot(QWidget* parent = nullptr);

}  // namespace nf::ui
