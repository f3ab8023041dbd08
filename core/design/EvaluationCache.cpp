#include "design/EvaluationCache.h"

namespace mpct {

EvaluationCache::Key EvaluationCache::keyOf(const EvalRequest& r)
{
    const DesignVector& p = r.pi;
    return Key{p.kappa, p.nSteps(), p.N_pred, p.n_ctr, p.max_iter, p.rho_f, p.rho_cstr, r.batch, r.mode, r.solver};
}

EvaluationCache::Key EvaluationCache::settingKey(const DesignVector& pi, SolverKind solver)
{
    return keyOf(EvalRequest{pi, 0, EvalMode::All, solver});
}

const BatchEvaluation* EvaluationCache::find(const EvalRequest& r) const
{
    auto it = m_map.find(keyOf(r));
    return it == m_map.end() ? nullptr : &it->second;
}

void EvaluationCache::insert(const EvalRequest& r, const BatchEvaluation& e) { m_map[keyOf(r)] = e; }

} // namespace mpct
