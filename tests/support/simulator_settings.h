// GUI tests: a settings file for a main window on the simulator with an ideal encoder, a given
// true azimuth and gyro noise (the instrument profile's ARW set to the same), and a session
// duration.
#pragma once

#include <gtest/gtest.h>

#include <QString>

#include "app/settings/app_settings.h"

namespace nf::test {

inline void writeSimulatorSettings(const QString& ini, double azimuth_rad, double arw_rad_sqrt_s, double duration_s) {
    op::AppSettings s(ini);
    op::DeviceChoice d;
    d.simAzimuth_rad = azimuth_rad;
    d.simArw_rad_sqrt_s = arw_rad_sqrt_s;
    d.simEncoderError = false;
    EXPECT_EQ(s.setDevices(d), QString());
    Instrument profile = s.instrument();
    profile.arw_rad_sqrt_s = arw_rad_sqrt_s;
    EXPECT_EQ(s.setInstrument(profile), QString());
    op::SessionDefaults defaults;
    defaults.duration_s = duration_s;
    EXPECT_EQ(s.setSessionDefaults(defaults), QString());
    s.sync();
}

}  // namespace nf::test
