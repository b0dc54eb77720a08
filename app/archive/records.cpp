#include "app/archive/records.h"

#include <array>
#include <utility>

namespace nf::archive {
namespace {

// The database stores these exact words (docs/archive.md): never translate or rename them.
constexpr std::array<std::pair<SessionState, const char*>, 5> kStateNames = {{
    {SessionState::Running, "Running"},
    {SessionState::Done, "Done"},
    {SessionState::Failed, "Failed"},
    {SessionState::Aborted, "Aborted"},
    {SessionState::Interrupted, "Interrupted"},
}};

}  // namespace

QString stateName(SessionState state) {
    for (const auto& [s, name] : kStateNames)
        if (s == state) return QString::fromLatin1(name);
    return QStringLiteral("Unknown");
}

std::optional<SessionState> stateFromName(const QString& name) {
    for (const auto& [s, text] : kStateNames)
        if (name == QLatin1String(text)) return s;
    return std::nullopt;
}

}  // namespace nf::archive
