// The turntable half of `northfinder-cli monitor`: with --turntable PORT (and
// --turntable-profile FILE for a Modbus drive) the turntable is connected and its status
// printed once a second beside the board's, the tool a lab uses to bring up its drive.
#pragma once

#include <QCommandLineParser>

#include <memory>

#include "devices/turntable.h"

namespace nf::cli {

/// --turntable, --turntable-baud, --turntable-profile.
void addTurntableMonitorOptions(QCommandLineParser& p);
/// The turntable the options name, connecting, its status polled and printed each second;
/// null without --turntable. A failure to connect sets exitCode to 1 and quits. Throws
/// UsageError for a bad profile.
std::unique_ptr<devices::Turntable> startTurntableMonitor(const QCommandLineParser& p, int& exitCode);

}  // namespace nf::cli
