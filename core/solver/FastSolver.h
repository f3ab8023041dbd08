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
/// The iteration itself is C99 (mpct_fast_solver.c), the one copy of its arithmetic: the exported
/// controller carries the same text. This class gives it the Ocp's evaluations, the clock and the
/// time budget. The solver is const; each solve works in the caller's memory (makeMemory):
/// threads with one memory each share a solver, and after the first solve of a given size the
/// iteration loop allocates nothing.

#include "solver/Solver.h"

namespace mpct {

class FastSolver final : public Solver {
public:
    SolverKind kind() const override { return SolverKind::Fast; }
    std::unique_ptr<SolverMemory> makeMemory() const override;
    SolveResult solve(const Ocp& ocp, const OcpContext& ctx, OcpWorkspace& ws, SolverMemory& mem,
                      const std::vector<double>& z0, const SolverOptions& opt, const Clock& clock) const override;
};

} // namespace mpct
