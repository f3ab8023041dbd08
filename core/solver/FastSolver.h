#pragma once
/// \file FastSolver.h
/// A dense projected Gauss-Newton / Levenberg-Marquardt solver for min J(z) s.t. zMin <= z <= zMax, built for the small
/// box-constrained OCPs of this tool (a few dozen variables).
///
/// Iteration: evaluate J, its exact gradient and the Gauss-Newton Hessian at z; fix the
/// variables at a bound whose gradient pushes outward; on the free ones take a projected
/// Levenberg-Marquardt step (H_FF + lambda diag(H_FF)) d = -g_F by Cholesky, lambda adapted to
/// the ratio of actual to predicted decrease (rejected trials raise it and retry); if no trial
/// decreases J, a projected gradient step with Armijo backtracking. The first trial of an
/// iteration is evaluated with its gradient and Hessian, which become the next iteration's when
/// it is accepted (most of the time), so an iteration usually costs one evaluation. One
/// iteration = one accepted step, as in Ipopt, so max_iter means the same for both. Converged when the
/// projected gradient ||P(z - g) - z||_inf <= tol * max(1, |J|), or when a rejected step's model
/// promised a decrease below what J can resolve (the optimum to the precision of J).
///
/// Each instance owns its workspace: no shared state, so one solver per thread runs in
/// parallel, and after the first solve of a given size the iteration loop allocates nothing.

#include "solver/Solver.h"

#include <memory>

namespace mpct {

class FastSolver final : public Solver {
public:
    FastSolver();
    ~FastSolver() override;
    std::string name() const override { return "fast"; }
    SolveResult solve(const Ocp& ocp, const OcpContext& ctx, OcpWorkspace& ws, const std::vector<double>& z0,
                      const SolverOptions& opt, const Clock& clock) override;

private:
    struct Memory;
    std::unique_ptr<Memory> m_mem;
};

/// "ipopt" or "fast"; throws std::invalid_argument otherwise.
std::unique_ptr<Solver> makeSolver(const std::string& name);

} // namespace mpct
