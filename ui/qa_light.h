// The round traffic light of a quality level (green, amber, red, grey), one style for the
// result panel's QA checks and the job dock's tolerance checks.
#pragma once

#include <QString>

#include "app/presentation/quality.h"

namespace nf::ui {

/// A QLabel style sheet drawing a 14 px disc in the level's colour.
QString lightStyle(op::QaLevel level);

}  // namespace nf::ui
