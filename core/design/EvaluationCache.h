#pragma once
/// \file EvaluationCache.h
/// What makes identical settings, and everything already stored when resuming, free.

#include "design/Evaluation.h"

#include <map>

namespace mpct {

/// Reusable outcomes keyed by the effective setting (mu_d enters only through n_steps), batch
/// and mode. Pre-filled from a project file, it makes a resumed study skip finished work.
class EvaluationCache {
public:
    struct Key {
        int kappa, nSteps, N_pred, n_ctr, max_iter;
        double rho_f, rho_cstr;
        int batch;
        EvalMode mode;
        SolverKind solver;
        auto operator<=>(const Key&) const = default;
    };
    static Key keyOf(const EvalRequest& r);
    /// The key of a setting as such (its A0 evaluation with every condition): two settings with
    /// the same key are one setting (distinctSettings, the front's grid, the workbench's table).
    static Key settingKey(const DesignVector& pi, SolverKind solver);
    const BatchEvaluation* find(const EvalRequest& r) const;
    void insert(const EvalRequest& r, const BatchEvaluation& e);
    size_t size() const { return m_map.size(); }

private:
    std::map<Key, BatchEvaluation> m_map;
};

} // namespace mpct
