#include "design/FrontGrid.h"

#include <algorithm>

namespace mpct {

std::pair<double, double> costLoadOnA0(const BatchEvaluation& e)
{
    double cost = 0.0, worst = -1e300;
    for (const auto& s : e.scenarios) {
        cost += s.cost;
        worst = std::max(worst, s.cRT);
    }
    return {e.scenarios.empty() ? 0.0 : cost / static_cast<double>(e.scenarios.size()), worst + 1.0};
}

void FrontGrid::realTimeFound(Candidate& c, AlphaSearchContext& ctx)
{
    // The real-time interval is [0, m_lo]: its eps grid from the top (m_lo's outcome is
    // complete: it was real-time, so nothing stopped it early).
    m_stage = Stage::Further;
    m_realTimeAlpha = m_lo;
    m_atRealTime = m_atLo;
    m_grid.emplace_back(m_lo, m_atLo);
    ctx.learn(c, m_lo, m_atLo);
    m_pending = std::max(0.0, m_lo - ctx.options.eps);
    if (m_lo <= 0.0)
        conclude(c, ctx);
}

void FrontGrid::further(Candidate& c, const BatchEvaluation& e, AlphaSearchContext& ctx)
{
    ctx.learn(c, m_pending, e);
    m_grid.emplace_back(m_pending, e);
    const bool last = m_pending <= 0.0;
    m_pending = std::max(0.0, m_pending - ctx.options.eps);
    if (last)
        conclude(c, ctx);
}

void FrontGrid::conclude(Candidate& c, AlphaSearchContext& ctx)
{
    const DesignBounds& bounds = ctx.options.bounds;
    // The settings that pass A0 and that no other of this sigma dominates; identical settings
    // (the integer components round alike) once, the highest alpha's.
    std::vector<std::pair<double, double>> points;
    std::vector<size_t> passing;
    std::vector<EvaluationCache::Key> keys;
    for (size_t g = 0; g < m_grid.size(); ++g) {
        const auto key = EvaluationCache::settingKey(piOf(c.sigma, m_grid[g].first, bounds), c.solver);
        if (m_grid[g].second.firstFailure() >= 0 || std::find(keys.begin(), keys.end(), key) != keys.end())
            continue;
        keys.push_back(key);
        passing.push_back(g);
        points.push_back(costLoadOnA0(m_grid[g].second));
    }
    m_stage = Stage::Done;
    const std::vector<size_t> kept = nonDominated(points);
    if (kept.empty()) {
        c.alphaHat = m_realTimeAlpha;
        c.pi = piOf(c.sigma, c.alphaHat, bounds);
        c.exclude(0, m_atRealTime, m_atRealTime.firstFailure(), c.alphaHat);
        return;
    }
    for (size_t m = 0; m < passing.size(); ++m)
        if (std::find(kept.begin(), kept.end(), m) == kept.end())
            ctx.reserves.push_back({c.index, m_grid[passing[m]].first, m_grid[passing[m]].second});
    for (size_t m = 0; m < kept.size(); ++m) {
        const auto& [alpha, outcome] = m_grid[passing[kept[m]]];
        if (m == 0) {
            c.alphaHat = alpha;
            c.pi = piOf(c.sigma, alpha, bounds);
            c.status = Candidate::Status::Admissible;
            c.absorb(outcome);
        } else {
            ctx.frontSettings.push_back({c.index, alpha, outcome});
        }
    }
}

} // namespace mpct
