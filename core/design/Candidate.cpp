#include "design/Candidate.h"

#include "design/EvaluationCache.h"

#include <algorithm>

namespace mpct {

std::string Exclusion::describe() const
{
    std::string s = conditionWords(condition);
    if (!detail.empty())
        s.append(": ").append(detail);
    return s;
}

std::vector<size_t> nonDominated(const std::vector<std::pair<double, double>>& costLoad)
{
    std::vector<size_t> out;
    for (size_t i = 0; i < costLoad.size(); ++i) {
        const auto [ci, li] = costLoad[i];
        bool dominated = false;
        for (size_t j = 0; j < costLoad.size() && !dominated; ++j) {
            const auto [cj, lj] = costLoad[j];
            dominated = cj <= ci && lj <= li && (cj < ci || lj < li);
        }
        if (!dominated)
            out.push_back(i);
    }
    return out;
}

std::vector<const Candidate*> certifiedFront(const std::vector<Candidate>& candidates)
{
    std::vector<const Candidate*> admissible;
    std::vector<std::pair<double, double>> points;
    for (const Candidate& c : candidates)
        if (c.status == Candidate::Status::Admissible) {
            admissible.push_back(&c);
            points.emplace_back(c.meanCost(), c.load());
        }
    std::vector<const Candidate*> front;
    for (size_t i : nonDominated(points))
        front.push_back(admissible[i]);
    std::stable_sort(front.begin(), front.end(), [](const Candidate* a, const Candidate* b) {
        return a->load() != b->load() ? a->load() < b->load() : a->meanCost() < b->meanCost();
    });
    return front;
}

std::vector<std::pair<const Candidate*, int>> distinctSettings(const std::vector<const Candidate*>& settings)
{
    std::vector<std::pair<const Candidate*, int>> out;
    std::vector<EvaluationCache::Key> keys;
    for (const Candidate* c : settings) {
        const EvaluationCache::Key k = EvaluationCache::settingKey(c->pi, c->solver);
        const auto at = std::find(keys.begin(), keys.end(), k);
        if (at == keys.end()) {
            keys.push_back(k);
            out.emplace_back(c, 1);
        } else {
            ++out[static_cast<size_t>(at - keys.begin())].second;
        }
    }
    return out;
}

std::vector<const Candidate*> admissibleByCost(const std::vector<Candidate>& candidates)
{
    std::vector<const Candidate*> out;
    for (const auto& c : candidates)
        if (c.status == Candidate::Status::Admissible)
            out.push_back(&c);
    std::stable_sort(out.begin(), out.end(),
                     [](const Candidate* a, const Candidate* b) { return a->meanCost() < b->meanCost(); });
    return out;
}

void Candidate::absorb(const BatchEvaluation& e)
{
    for (const auto& s : e.scenarios) {
        cumulatedCost += s.cost;
        worstCRT = std::max(worstCRT, s.cRT);
        worstCGamma = std::max(worstCGamma, s.cGamma);
        worstCCstr = std::max(worstCCstr, s.cCstr);
    }
    scenariosPassed += static_cast<int>(e.scenarios.size());
    ++batchesPassed;
}

void Candidate::exclude(int batch, const BatchEvaluation& e, int scenario, double alpha)
{
    status = Status::Excluded;
    exclusion = Exclusion{batch, scenario, Condition::RealTime, {}, alpha};
    if (scenario >= 0 && scenario < static_cast<int>(e.scenarios.size())) {
        const ScenarioOutcome& o = e.scenarios[static_cast<size_t>(scenario)];
        exclusion.condition = o.failedCondition();
        exclusion.detail = o.why();
    }
}

} // namespace mpct
