#include "ui/qa_light.h"

namespace nf::ui {

QString lightStyle(op::QaLevel level) {
    const char* color = "#9e9e9e";  // unknown: grey
    if (level == op::QaLevel::Good) color = "#2e7d32";
    if (level == op::QaLevel::Warning) color = "#f9a825";
    if (level == op::QaLevel::Bad) color = "#c62828";
    return QStringLiteral(
               "background-color: %1; border-radius: 7px; min-width: 14px; max-width: 14px; "
               "min-height: 14px; max-height: 14px;")
        .arg(QLatin1String(color));
}

}  // namespace nf::ui
