#include "devices/sim/simulated_world.h"

#include <algorithm>

namespace nf::devicesim {

TableMotion::Step ModelMotion::advance(double h) {
    Step s;
    model_.advance(0.5 * h);
    s.alphaMid = model_.unwrappedAngle();
    model_.advance(0.5 * h);
    s.alpha1 = model_.unwrappedAngle();
    s.rate1 = model_.trueRate();
    return s;
}

namespace {

TurntableModel::Config modelConfig(const SimulationConfig& c) {
    TurntableModel::Config m;
    m.acceleration = c.table.acceleration_rad_s2;
    m.start_angle = c.start_angle_rad;
    return m;
}

}  // namespace

SimulatedWorld::SimulatedWorld(const SimulationConfig& config)
    : config_(config),
      turntable_(modelConfig(config)),
      motion_(turntable_),
      board_(std::make_unique<BoardEngine>(config, &motion_, "NF-ACQ-1 sn 0001 fw 1.0 sim")) {}

void SimulatedWorld::advance(double dt, std::vector<std::uint8_t>& boardOut) {
    time_ += dt;
    // While the board streams, its simulator moves the table sample by sample (the table
    // then lags the clock by less than one sample interval); otherwise it moves on its own.
    if (board_->advance(dt, boardOut)) return;
    turntable_.advance(dt);
}

void SimulatedWorld::advanceWall(double wall_s, double timeScale, std::vector<std::uint8_t>& boardOut) {
    const double dt = std::min(kMaxWallStep_s, wall_s);
    advance(std::min(dt * timeScale, kMaxSimulatedStep_s), boardOut);
    turntable_.hearNothingFor(dt);
}

}  // namespace nf::devicesim
