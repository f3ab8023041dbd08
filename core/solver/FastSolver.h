#pragma once
/// \file FastSolver.h
/// A dense projected Gauss-Newton / Levenberg-Marquardt solver for min J(z) s.t. zMin <= z <= zMax, built for the small
/// box-constrained OCPs of this tool (a few dozen variables).
///
/// Iteration: evaluate J, its exact gradient and the Gauss-Newton Hessian H at z; minimise the
/// damped model g'd + d'(H + B)d / 2 over the box exactly, B = lambda diag(H) plus what keeps each
/// variable's own Newton step within half its range while lambda is at its start (less as it
/// falls; a small box QP by
/// Bertsekas' projected Newton method, no evaluation of J), so the step is feasible and its
/// predicted decrease is the model's own; a rejected trial is cut back along the same step
/// (backtracking, as Ipopt's line search does: first to where the penalty wall it ran into
/// begins, as its J and slope tell, then by half); a full step accepted with less than a quarter
/// of the predicted decrease is compared with the half step, and the lower one taken; lambda
/// follows the ratio of actual to predicted decrease; if no trial decreases J, a projected
/// gradient step with Armijo backtracking. The first trial of an iteration is evaluated with its
/// gradient and Hessian, which become the next iteration's when it is accepted (most of the
/// time), so an iteration usually costs one evaluation; the last iteration a limit allows
/// evaluates J only. One iteration = one accepted step, as in Ipopt, so max_iter means the same
/// for both. Converged when the projected gradient ||P(z - g) - z||_inf <= tol *
/// max(1, |J|), or when a rejected step's model promised a decrease below what J can resolve.
///
/// Work per iteration is bounded, so a device profile's worst case is too: at most 25 trials
/// (one evaluation of J each, the first with derivatives), one more at the half step when the
/// full one is accepted with a poor decrease, and 40 more in the gradient fallback;
/// the box QP is solved once per iteration (again only after a failed factorisation) in at most
/// 12 projected-Newton steps, each with at most 4 products with H, 60 halvings along the
/// projection arc (O(nz) each, plus O(nz) per component the box cut) and either one
/// factorisation of at most nz x nz or at most nz / 3 updates of the factor (O(nz^2) each).
/// The work counters count the QP's steps and its fresh factorisations (the device profile
/// charges both).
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
