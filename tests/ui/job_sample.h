// The hand-worked 3-2-3 job of the GUI's job tests. Known edge K1-K2, α₀ = 60° ± 3″, γ₀ = 0.4°;
// edge to orient P1-P2, γ = 0.5°. Before and after: T = 20°, β = 40° + 10″, 20″, 30″, σ_T = 3″,
// so Δ_i = α₀ + γ₀ − T − β = 1430″, 1420″, 1410″ and Δ̄ = 1420″ (23′40″). Middle: T = 100°,
// β = 30° and 30° + 20″, so α_t,i = T + Δ̄ + β − γ = 129°53′40″ and 129°54′00″, α_t =
// 129°53′50″, back 309°53′50″.
// σ: a group's mean carries its scatter s/√3 = 10″/√3 (above its propagated 3″/√3) and α₀
// whole, √(100/3 + 9) = 6.5″; the mean applied √((2·100/3)/4 + 9) = 5.1″; the drift, where α₀
// cancels, √(2·100/3) = 8.2″. The edge's scatter s²/n = 14.14²/2 = 100 beats (9 + 9)/4, so
// σ_α_t = √(25.67 + 100) = 11.2″: above the 15″ class's 10″, so that check fails and flags
// P1-P2's runs.
#pragma once

#include "survey_sample_job.h"

namespace nf::test {

inline survey::Job handWorkedJob() {
    survey::Job job = sampleJob(60.0, 3.0, 0.4, 0.5);
    for (survey::RunGroup g : {survey::RunGroup::Before, survey::RunGroup::After})
        for (double b : {10.0, 20.0, 30.0})
            addOrFail(job, sampleRun("K1-K2", g, deg(20.0), sec(3.0), deg(40.0) + sec(b)));
    addOrFail(job, sampleRun("P1-P2", survey::RunGroup::Middle, deg(100.0), sec(3.0), deg(30.0)));
    addOrFail(job, sampleRun("P1-P2", survey::RunGroup::Middle, deg(100.0), sec(3.0), deg(30.0) + sec(20.0)));
    return job;
}

}  // namespace nf::test
