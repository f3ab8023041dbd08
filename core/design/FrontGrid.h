#pragma once
/// \file FrontGrid.h
/// The front search (beyond the paper): A0 with every condition on the eps grid of the real-time
/// interval (alpha_hat, alpha_hat - eps, ..., 0); every setting that passes and no other of the
/// sigma dominates in (mean cost, load) on A0 goes on to phase 2, the others passing are held in
/// reserve for their sigma (AlphaSearchContext::reserves).

#include "design/RealTimeDichotomy.h"

#include <utility>
#include <vector>

namespace mpct {

/// The mean closed-loop cost and the load (worst C_RT + 1) of a setting's outcome on A0: what the
/// front's dominance compares.
std::pair<double, double> costLoadOnA0(const BatchEvaluation& e);

class FrontGrid final : public RealTimeDichotomy {
protected:
    void realTimeFound(Candidate& c, AlphaSearchContext& ctx) override;
    void further(Candidate& c, const BatchEvaluation& e, AlphaSearchContext& ctx) override;
    bool passesNumericalFailureAtZero() const override { return true; }

private:
    /// The grid done: the first non-dominated setting is the sigma's candidate, the others
    /// become front settings of the context.
    void conclude(Candidate& c, AlphaSearchContext& ctx);

    double m_realTimeAlpha = 0.0;
    BatchEvaluation m_atRealTime;
    std::vector<std::pair<double, BatchEvaluation>> m_grid; ///< (alpha, outcome on A0)
};

} // namespace mpct
