// The orientation procedure: runs on the known edge before, orientations of the edges to
// orient in the middle, runs on the known edge after ("3-2-3" by default), and the next step
// a job is at.
#pragma once

#include <string>
#include <string_view>

namespace nf::survey {

struct Job;

enum class RunGroup { Before, Middle, After };

std::string_view runGroupName(RunGroup group);  ///< "before", "middle", "after"
bool parseRunGroup(std::string_view name, RunGroup& group);

struct Procedure {
    int before = 3;  ///< usable runs on the known edge before the orientations (1..20)
    int middle = 2;  ///< usable runs on each edge to orient (1..20)
    int after = 3;   ///< usable runs on the known edge after them (0..20: 0 leaves the check of drift out)
};

/// "3-2-3" → {3, 2, 3}. "" or what is wrong; `procedure` is unchanged on error.
[[nodiscard]] std::string parseProcedure(std::string_view text, Procedure& procedure);
std::string procedureText(const Procedure& procedure);
/// "" or the count out of range.
[[nodiscard]] std::string validate(const Procedure& procedure);

struct NextStep {
    bool complete = false;
    bool lineMissing = false;  ///< the job has no known edge (knownEdge) or no edge to orient (!knownEdge) yet
    RunGroup group = RunGroup::Before;
    std::string line;  ///< the line to measure
    bool knownEdge = true;
    int run = 1;  ///< the run's number within its group on that line, from 1
    int of = 1;   ///< runs the procedure asks there
};

/// What the procedure asks next: the first group and line still short of usable runs
/// (accepted, with a valid measurement). The known edge is the job's first known line; the
/// edges to orient follow in the job's order. A job without a known edge, or without an edge
/// to orient, asks for that line first.
NextStep nextStep(const Job& job);

/// "known edge K1-K2 (before): run 2 of 3", "edge to orient P1-P2: run 1 of 2", "complete",
/// "add a known edge", "add an edge to orient".
std::string describe(const NextStep& step);

}  // namespace nf::survey
