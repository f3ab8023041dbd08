#pragma once
/// \file Solver.h
/// The solver interface: minimise an Ocp's J(z) over its simple bounds, within an iteration
/// limit and a time budget. A failed or aborted solve is a recorded outcome, never an exception.

#include "ocp/Ocp.h"
#include "sim/Clock.h"

#include <limits>
#include <string>
#include <vector>

namespace mpct {

enum class HessianMode { GaussNewton, Exact, LimitedMemory };

const char* toString(HessianMode h);
HessianMode hessianModeFromString(const std::string& s); ///< "gauss-newton" | "exact" | "limited-memory"

/// J, gradient and the Hessian of `mode` (Gauss-Newton or exact) in one pass.
double evaluateWithHessian(const Ocp& ocp, HessianMode mode, const double* z, const OcpContext& ctx,
                           OcpWorkspace& ws, double* grad, double* hess);

struct SolverOptions {
    int maxIter = 10;                 ///< iteration limit (pi's max_iter)
    HessianMode hessian = HessianMode::GaussNewton;
    double tol = 1e-8;                ///< convergence tolerance
    /// Stop as soon as the clock charges more than this (the solve has failed its real-time
    /// budget anyway). Infinite: never abort.
    double timeBudget = std::numeric_limits<double>::infinity();
};

enum class SolveStatus {
    Converged,          ///< optimal to tolerance (or to Ipopt's acceptable level)
    MaxIterations,      ///< stopped at maxIter; the last iterate is returned
    TimeBudgetExceeded, ///< aborted at timeBudget; the last iterate is returned
    EvaluationError,    ///< J or a derivative was not finite
    Failed,             ///< any other solver failure (message says which)
};

const char* toString(SolveStatus s);

/// Where one solve's time went.
struct SolveStats {
    SolveWork work;             ///< iterations and evaluations
    double evalSeconds = 0.0;   ///< wall time inside our J / gradient / Hessian evaluations
    double totalSeconds = 0.0;  ///< wall time of the whole solve
    double clockSeconds = 0.0;  ///< what the study's clock charged (the real-time verdict uses this)
};

struct SolveResult {
    SolveStatus status = SolveStatus::Failed;
    std::vector<double> z; ///< [nz] the returned point (best known when not converged)
    double cost = 0.0;     ///< J(z)
    SolveStats stats;
    std::string message;   ///< solver's own words for non-converged outcomes
};

class Solver {
public:
    virtual ~Solver() = default;
    virtual std::string name() const = 0;
    /// Solves from `z0`; `ws` is the caller's scratch for this Ocp. Must not throw.
    virtual SolveResult solve(const Ocp& ocp, const OcpContext& ctx, OcpWorkspace& ws,
                              const std::vector<double>& z0, const SolverOptions& opt,
                              const Clock& clock) = 0;
};

} // namespace mpct
