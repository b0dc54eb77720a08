#include "ui/entry_text.h"

#include <cmath>

namespace nf::ui {

bool parseNumber(const QString& text, double& v) {
    bool ok = false;
    // QString::toDouble is C locale and, unlike QLocale::toDouble, takes no group separator:
    // "0,466" must be refused, not read as 466.
    v = text.trimmed().toDouble(&ok);
    return ok && std::isfinite(v);
}

namespace {
QString taken(const units::ParseResult& r, double& rad) {
    if (!r.ok()) return QString::fromStdString(r.error);
    rad = r.value;
    return {};
}
}  // namespace

QString parseAngleText(const QString& text, double& rad, units::ParseResult (*parse)(std::string_view)) {
    return taken(parse(text.trimmed().toStdString()), rad);
}

QString parseAngleText(const QString& text, units::AngleUnit unit, double& rad) {
    return taken(units::parseAngle(text.trimmed().toStdString(), unit), rad);
}

}  // namespace nf::ui
