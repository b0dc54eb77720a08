// One simulated instrument: the turntable controller model and the acquisition board, sharing
// one table (the board's gyro and encoder see the motion the controller commands) and one
// clock. The in-process simulated backend and the pty emulator both drive a world.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/simulator.h"
#include "devices/sim/board_engine.h"
#include "devices/sim/turntable_model.h"

namespace nf::devicesim {

/// The turntable model as the simulator's TableMotion.
class ModelMotion : public TableMotion {
public:
    explicit ModelMotion(TurntableModel& model) : model_(model) {}
    Step advance(double h) override;
    double angle() const override { return model_.unwrappedAngle(); }
    double rate() const override { return model_.trueRate(); }

private:
    TurntableModel& model_;
};

class SimulatedWorld {
public:
    /// config: site, instrument and gyro/encoder errors of the simulated instrument; its
    /// azimuth is the truth. The table starts at rest at config.start_angle_rad.
    explicit SimulatedWorld(const SimulationConfig& config);

    TurntableModel& turntable() { return turntable_; }
    BoardEngine& board() { return *board_; }
    const SimulationConfig& config() const { return config_; }

    /// Advance the whole instrument by dt of simulated time; board frames are appended.
    void advance(double dt, std::vector<std::uint8_t>& boardOut);
    /// Longest wall-clock step advanceWall() takes: a stalled event loop (debugger, suspended
    /// laptop) must not make the simulation leap.
    static constexpr double kMaxWallStep_s = 0.25;
    /// Longest simulated step advanceWall() takes. In accelerated time a stall of the event loop
    /// would otherwise leap past what the controller waits for in simulated time (a 0.25 s stall
    /// at 300× was 75 s, beyond the 60 s a table has to settle, so loaded test machines saw
    /// "did not settle"). Under load the simulation runs slower than its scale instead.
    static constexpr double kMaxSimulatedStep_s = 2.0;
    /// Advance by wall_s of wall-clock time (cut to kMaxWallStep_s) at timeScale simulated
    /// seconds per second (the step cut to kMaxSimulatedStep_s); the controller's watchdog
    /// counts the wall time, not the simulated.
    void advanceWall(double wall_s, double timeScale, std::vector<std::uint8_t>& boardOut);
    double time() const { return time_; }

private:
    SimulationConfig config_;
    TurntableModel turntable_;
    ModelMotion motion_;
    std::unique_ptr<BoardEngine> board_;
    double time_ = 0.0;
};

}  // namespace nf::devicesim
