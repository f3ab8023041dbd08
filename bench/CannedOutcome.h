#pragma once
// The outcome the coordinator benchmarks pass around: the paper's batch size (10 scenarios),
// every figure at full precision, as a real evaluation's is on the wire.
#include "design/Evaluation.h"

namespace mpct::bench {

inline BatchEvaluation cannedOutcome()
{
    BatchEvaluation e;
    for (int i = 0; i < 10; ++i) {
        ScenarioOutcome o;
        o.realTime = o.constraints = o.contraction = true;
        o.cRT = -0.9731 - 1e-3 * i;
        o.cGamma = -0.40123456789 + 1e-4 * i;
        o.cCstr = 0.0123456789 * i;
        o.cost = 4206.123456789 + i;
        e.scenarios.push_back(o);
    }
    e.seconds = 0.0251234;
    e.solverSeconds = 0.0231234;
    return e;
}

} // namespace mpct::bench
