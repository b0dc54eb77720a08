// The live plots of a session: gyro rate, table angle, table rate, residual (scrolling window)
// and the azimuth convergence with its +-1 sigma band (whole session). Reads an
// op::LiveSignals (SI) on a 25 Hz timer, only when it has changed, converts to display units
// and decimates to each plot's width. Pausing freezes a copy of the data, so zooming a paused
// plot still works while the session goes on.
#pragma once

#include <QTimer>
#include <QWidget>

#include <array>
#include <cstdint>
#include <memory>

#include "app/presentation/live_signals.h"
#include "core/units.h"
#include "ui/plot/time_plot.h"

class QToolButton;

namespace nf::ui {

class LivePlotsPanel : public QWidget {
    Q_OBJECT
public:
    enum class Plot { GyroRate, TableAngle, TableRate, Residual, Convergence };
    static constexpr int kPlotCount = 5;
    static constexpr int kRefreshHz = 25;

    explicit LivePlotsPanel(QWidget* parent = nullptr);
    ~LivePlotsPanel() override;

    /// The signals to show (not owned; must outlive the panel or be replaced first). nullptr
    /// shows nothing.
    void setSource(const nf::op::LiveSignals* source);
    /// Refresh at kRefreshHz while there is new data / stop refreshing.
    void start();
    void stop();
    bool isRunning() const { return timer_.isActive(); }
    void setPaused(bool paused);
    bool isPaused() const { return frozen_ != nullptr; }
    /// Shown time span of the scrolling plots, s (at most what the source keeps). A
    /// non-positive or non-finite value is refused (a warning; nothing changes).
    void setWindow(double seconds);
    /// The azimuth unit of the convergence plot (deg, DMS shown as deg, mil, gon).
    void setAngleUnit(nf::units::AngleUnit unit);
    nf::units::AngleUnit angleUnit() const { return unit_; }
    double window() const { return window_; }
    /// Redraw now from the source (or from the frozen copy while paused).
    void refreshNow();
    int refreshCount() const { return refreshCount_; }
    TimePlot* plot(Plot which) const { return plots_[static_cast<int>(which)]; }

signals:
    void pausedChanged(bool paused);

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    void onTick();
    void showFrame(const nf::op::LiveFrame& frame);
    void showSeries(Plot which, const nf::op::SeriesView& view, double xMin, double xMax, double scale);
    void showConvergence(const nf::op::ConvergenceView& view);
    double convergenceScale() const;
    QString convergenceUnitText() const;

    std::array<TimePlot*, kPlotCount> plots_{};
    QToolButton* pauseButton_ = nullptr;
    QToolButton* resetZoomButton_ = nullptr;
    QTimer timer_;
    const nf::op::LiveSignals* source_ = nullptr;
    std::uint64_t shownRevision_ = 0;
    bool shownAny_ = false;
    std::unique_ptr<nf::op::LiveSnapshot> frozen_;
    double window_ = 60.0;
    double convYMin_ = 0.0, convYMax_ = 0.0;  // the convergence plot's y range, deg
    int refreshCount_ = 0;
    nf::units::AngleUnit unit_ = nf::units::AngleUnit::Degrees;
};

}  // namespace nf::ui
