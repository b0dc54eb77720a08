#include "survey/procedure.h"

#include <array>

#include "core/strict_number.h"
#include "survey/job.h"
#include "survey/name_table.h"

namespace nf::survey {
namespace {
constexpr int kMaxRuns = 20;
constexpr std::array<NamedValue<RunGroup>, 3> kGroupNames = {
    {{RunGroup::Before, "before"}, {RunGroup::Middle, "middle"}, {RunGroup::After, "after"}}};

int usableRuns(const Job& job, const std::string& line, RunGroup group) {
    int n = 0;
    for (const Run& r : job.runs)
        if (r.line == line && r.group == group && isUsable(r)) ++n;
    return n;
}
}  // namespace

std::string_view runGroupName(RunGroup group) { return nameIn<RunGroup>(kGroupNames, group); }

bool parseRunGroup(std::string_view name, RunGroup& group) {
    const auto g = valueIn<RunGroup>(kGroupNames, name);
    if (g) group = *g;
    return g.has_value();
}

std::string validate(const Procedure& p) {
    if (p.before < 1 || p.before > kMaxRuns) return "procedure: the runs before must be from 1 to 20";
    if (p.middle < 1 || p.middle > kMaxRuns) return "procedure: the orientations must be from 1 to 20";
    if (p.after < 0 || p.after > kMaxRuns) return "procedure: the runs after must be from 0 to 20";
    return {};
}

std::string parseProcedure(std::string_view text, Procedure& procedure) {
    const std::string bad = "procedure: expected three counts such as \"3-2-3\" (found \"" +
                            std::string(text.substr(0, 20)) + (text.size() > 20 ? "...\")" : "\")");
    std::array<int, 3> counts{};
    std::size_t start = 0;
    for (std::size_t i = 0; i < counts.size(); ++i) {
        const std::size_t dash = i + 1 < counts.size() ? text.find('-', start) : text.size();
        if (dash == std::string_view::npos) return bad;
        const std::string_view field = text.substr(start, dash - start);
        const StrictNumber n = parseStrictNumber(field);
        if (!n.ok() || field.find_first_not_of("0123456789") != std::string_view::npos) return bad;
        if (n.value > kMaxRuns) return bad;
        counts[i] = static_cast<int>(n.value);
        start = dash + 1;
    }
    const Procedure parsed{counts[0], counts[1], counts[2]};
    if (std::string e = validate(parsed); !e.empty()) return e;
    procedure = parsed;
    return {};
}

std::string procedureText(const Procedure& p) {
    return std::to_string(p.before) + "-" + std::to_string(p.middle) + "-" + std::to_string(p.after);
}

NextStep nextStep(const Job& job) {
    NextStep step;
    const Line* known = nullptr;
    bool anyToOrient = false;
    for (const Line& l : job.lines) {
        if (l.knownEdge && !known) known = &l;
        anyToOrient = anyToOrient || !l.knownEdge;
    }
    if (!known || !anyToOrient) {
        step.lineMissing = true;
        step.knownEdge = !known;
        step.group = known ? RunGroup::Middle : RunGroup::Before;
        return step;
    }
    auto ask = [&](const Line& line, RunGroup group, int wanted) {
        const int have = usableRuns(job, line.name, group);
        if (have >= wanted) return false;
        step = NextStep{.group = group, .line = line.name, .knownEdge = line.knownEdge, .run = have + 1, .of = wanted};
        return true;
    };
    if (ask(*known, RunGroup::Before, job.procedure.before)) return step;
    for (const Line& l : job.lines)
        if (!l.knownEdge && ask(l, RunGroup::Middle, job.procedure.middle)) return step;
    if (ask(*known, RunGroup::After, job.procedure.after)) return step;
    step.complete = true;
    return step;
}

std::string describe(const NextStep& step) {
    if (step.complete) return "complete";
    if (step.lineMissing) return step.knownEdge ? "add a known edge" : "add an edge to orient";
    const std::string where = step.knownEdge
                                  ? "known edge " + step.line + " (" + std::string(runGroupName(step.group)) + ")"
                                  : "edge to orient " + step.line;
    return where + ": run " + std::to_string(step.run) + " of " + std::to_string(step.of);
}

}  // namespace nf::survey
