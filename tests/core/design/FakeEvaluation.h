#pragma once
// What the design tests' fake evaluators share: a scenario that passes everything, and a batch
// run as a real evaluator runs it (stopping by stopsAfter).
#include "design/Evaluation.h"

#include <functional>

namespace mpct::test {

inline ScenarioOutcome ok(double cost = 1.0)
{
    ScenarioOutcome o;
    o.realTime = o.constraints = o.contraction = true;
    o.cost = cost;
    o.cRT = -0.5;
    o.cGamma = -0.1;
    return o;
}

/// Scenarios 0, 1, ... of a batch of `size` as `scenario(s)` decides them, until an evaluation
/// in `mode` stops.
inline BatchEvaluation runBatch(EvalMode mode, int size, const std::function<ScenarioOutcome(int)>& scenario)
{
    BatchEvaluation e;
    for (int s = 0; s < size; ++s) {
        e.scenarios.push_back(scenario(s));
        if (stopsAfter(mode, e.scenarios.back()))
            break;
    }
    return e;
}

} // namespace mpct::test
