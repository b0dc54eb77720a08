#include "turntable_monitor.h"

#include <QCoreApplication>
#include <QTimer>

#include <cstdio>

#include "cli_common.h"
#include "core/units.h"
#include "devices/client/protocol_turntable.h"
#include "devices/link/serial_link.h"
#include "devices/modbus/modbus_turntable.h"

namespace nf::cli {

void addTurntableMonitorOptions(QCommandLineParser& p) {
    p.addOption(
        QCommandLineOption("turntable", "Also the turntable controller on this port: its status each second.", "port"));
    p.addOption(QCommandLineOption("turntable-baud", "Turntable baud rate (default 115200).", "N"));
    p.addOption(QCommandLineOption("turntable-profile",
                                   "The turntable is a Modbus RTU drive with this register map (turntable profile).",
                                   "file"));
}

std::unique_ptr<devices::Turntable> startTurntableMonitor(const QCommandLineParser& p, int& exitCode) {
    if (!p.isSet("turntable")) {
        if (p.isSet("turntable-profile") || p.isSet("turntable-baud"))
            throw UsageError{"--turntable-profile and --turntable-baud need --turntable PORT"};
        return nullptr;
    }
    std::unique_ptr<devices::Turntable> table;
    if (const QString file = readTurntableProfileOption(p); !file.isEmpty()) {
        devices::TurntableProfile profile;
        if (QString e = devices::loadTurntableProfile(file, profile); !e.isEmpty())
            throw UsageError{"turntable profile " + e};
        table = std::make_unique<devices::ModbusTurntable>(p.value("turntable"), profile);
    } else {
        table = std::make_unique<devices::ProtocolTurntable>(
            new devices::SerialLink(p.value("turntable"), readBaud(p, "turntable-baud", 115200)));
    }
    devices::Turntable* t = table.get();
    QObject::connect(t, &devices::Turntable::errorOccurred, [t, &exitCode](const QString& m) {
        std::fprintf(stderr, "northfinder-cli monitor: %s\n", m.toUtf8().constData());
        if (!t->isConnected()) {
            exitCode = 1;
            QCoreApplication::quit();
        }
    });
    QObject::connect(t, &devices::Turntable::connected,
                     [](const QString& identity) { std::printf("turntable: %s\n", identity.toUtf8().constData()); });
    auto* poll = new QTimer(t);
    QObject::connect(poll, &QTimer::timeout, t, [t] {
        if (!t->isConnected()) return;
        const devices::TurntableStatus s = t->status();
        std::printf("turntable: %s  rate %9.3f deg/s  angle %8.3f deg  faults %x\n",
                    devices::stateName(s.state).toUtf8().constData(), units::radToDeg(s.rate_rad_s),
                    units::radToDeg(s.angle_rad), s.faults);
        std::fflush(stdout);
        t->queryStatus();
    });
    poll->start(1000);
    QTimer::singleShot(0, t, [t] { t->connectDevice(); });
    return table;
}

}  // namespace nf::cli
