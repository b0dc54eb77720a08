#include "app/presentation/angle_text.h"

namespace nf::op {

using units::AngleUnit;

AngleUnit smallAngleUnit(AngleUnit unit) {
    switch (unit) {
    case AngleUnit::Mil:
    case AngleUnit::Mil6000:
    case AngleUnit::Gon:
    case AngleUnit::Radians: return unit;
    case AngleUnit::Degrees:
    case AngleUnit::Dms:
    case AngleUnit::Arcsec: break;
    }
    return AngleUnit::Arcsec;
}

double inUnit(double rad, AngleUnit unit) {
    switch (unit) {
    case AngleUnit::Degrees:
    case AngleUnit::Dms: return units::radToDeg(rad);
    case AngleUnit::Mil: return units::radToMil(rad);
    case AngleUnit::Mil6000: return units::radToMil6000(rad);
    case AngleUnit::Gon: return units::radToGon(rad);
    case AngleUnit::Arcsec: return units::radToArcsec(rad);
    case AngleUnit::Radians: break;
    }
    return rad;
}

QString unitSymbol(AngleUnit unit) {
    switch (unit) {
    case AngleUnit::Degrees:
    case AngleUnit::Dms: return QStringLiteral("°");
    case AngleUnit::Mil: return QStringLiteral("mil");
    case AngleUnit::Mil6000: return QStringLiteral("mil6000");
    case AngleUnit::Gon: return QStringLiteral("gon");
    case AngleUnit::Arcsec: return QStringLiteral("\"");  // as core/units.h writes it
    case AngleUnit::Radians: break;
    }
    return QStringLiteral("rad");
}

namespace {
// Decimals giving about the same resolution (0.01-0.04") in every unit.
int azimuthDecimals(AngleUnit unit) {
    switch (unit) {
    case AngleUnit::Degrees: return 5;  // 0.036"
    case AngleUnit::Dms: return 2;      // on the seconds
    case AngleUnit::Mil: return 3;      // 0.2"
    case AngleUnit::Mil6000: return 3;  // 0.2"
    case AngleUnit::Gon: return 5;      // 0.03"
    case AngleUnit::Arcsec: return 2;
    case AngleUnit::Radians: break;
    }
    return 7;  // 0.02"
}

int smallDecimals(AngleUnit unit) {
    switch (unit) {
    case AngleUnit::Mil:
    case AngleUnit::Mil6000: return 3;
    case AngleUnit::Gon: return 5;
    case AngleUnit::Radians: return 7;
    default: break;
    }
    return 1;  // arcsec
}
}  // namespace

QString azimuthText(double rad, AngleUnit unit) {
    return QString::fromStdString(units::formatAngle(rad, unit, azimuthDecimals(unit)));
}

QString smallAngleText(double rad, AngleUnit unit) {
    const AngleUnit small = smallAngleUnit(unit);
    return QString::fromStdString(units::formatAngle(rad, small, smallDecimals(small)));
}

}  // namespace nf::op
