#include "design/Certificate.h"

#include <cstdio>

namespace mpct {

std::string certificateStatement(const Problem& problem, const StudyOptions& o,
                                 const std::vector<Candidate>& candidates)
{
    if (admissibleByCost(candidates).empty())
        return {};
    const long scenarios = static_cast<long>(o.nBatches) * o.batchSize;
    const int trials = certificateTrials(o, candidates);
    const double eta = certifiedEta(scenarios, trials, o.delta, o.admittedFailures, o.certification);
    char probability[160];
    std::snprintf(probability, sizeof probability, "with confidence %g, its failure probability is <= %.4g",
                  1 - o.delta, eta);
    return "every admissible setting passed all " + std::to_string(scenarios) + " scenarios (" +
           describeConditions(problem, o.eval.sim) + "); " + probability + " (" + toString(o.certification) +
           " bound, N_trials = " + std::to_string(trials) +
           (trials > o.nTrials ? ": every setting that entered phase 2 (the front search certifies several per sigma) "
                                 "and each sigma that gave none"
                               : "") +
           ", r = " + std::to_string(o.admittedFailures) + ")";
}

} // namespace mpct
