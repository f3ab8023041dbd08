#pragma once
/// \file Solver.h
/// The solver interface: minimise an Ocp's J(z) over its simple bounds, within an iteration
/// limit and a time budget. A failed or aborted solve is a recorded outcome, never an exception.

#include "base/EnumNames.h"
#include "ocp/Ocp.h"
#include "solver/Clock.h"

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace mpct {

/// Which solver runs the OCPs: Ipopt (the paper's) or the fast dense solver (FastSolver.h).
enum class SolverKind { Ipopt, Fast };

template <>
struct EnumNames<SolverKind> {
    static constexpr const char* what = "solver";
    static constexpr std::pair<SolverKind, const char*> names[] = {{SolverKind::Ipopt, "ipopt"},
                                                                   {SolverKind::Fast, "fast"}};
};

enum class HessianMode { GaussNewton, Exact, LimitedMemory };

template <>
struct EnumNames<HessianMode> {
    static constexpr const char* what = "Hessian option";
    static constexpr std::pair<HessianMode, const char*> names[] = {{HessianMode::GaussNewton, "gauss-newton"},
                                                                    {HessianMode::Exact, "exact"},
                                                                    {HessianMode::LimitedMemory, "limited-memory"}};
};

/// J, gradient and the Hessian of `mode` (Gauss-Newton or exact) in one pass.
double evaluateWithHessian(const Ocp& ocp, HessianMode mode, const double* z, const OcpContext& ctx, OcpWorkspace& ws,
                           double* grad, double* hess);

struct SolverOptions {
    int maxIter = 10; ///< iteration limit (pi's max_iter)
    HessianMode hessian = HessianMode::GaussNewton;
    double tol = 1e-8; ///< convergence tolerance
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

template <>
struct EnumNames<SolveStatus> {
    static constexpr const char* what = "solve status";
    static constexpr std::pair<SolveStatus, const char*> names[] = {
        {SolveStatus::Converged, "converged"},
        {SolveStatus::MaxIterations, "max-iterations"},
        {SolveStatus::TimeBudgetExceeded, "time-budget-exceeded"},
        {SolveStatus::EvaluationError, "evaluation-error"},
        {SolveStatus::Failed, "failed"}};
};

/// Where one solve's time went.
struct SolveStats {
    SolveWork work;            ///< iterations and evaluations
    double evalSeconds = 0.0;  ///< wall time inside our J / gradient / Hessian evaluations
    double totalSeconds = 0.0; ///< wall time of the whole solve
    double clockSeconds = 0.0; ///< what the study's clock charged (the real-time verdict uses this)
};

struct SolveResult {
    SolveStatus status = SolveStatus::Failed;
    std::vector<double> z; ///< [nz] the returned point (best known when not converged)
    double cost = 0.0;     ///< J(z)
    SolveStats stats;
    std::string message; ///< solver's own words for non-converged outcomes
};

/// What a solver keeps from one solve to the next (its scratch, Ipopt's application): owned by
/// the caller, one per thread, so that the solver itself is const and can be shared.
class SolverMemory {
public:
    virtual ~SolverMemory() = default;
};

/// Configured once, then const (as CasADi's solvers): every solve works in the caller's memory.
class Solver {
public:
    virtual ~Solver() = default;
    virtual SolverKind kind() const = 0;
    /// Memory for this solver's solves, of any size (it grows on first use).
    virtual std::unique_ptr<SolverMemory> makeMemory() const = 0;
    /// Solves from `z0`; `ws` is the caller's scratch for this Ocp, `mem` memory of this solver
    /// (makeMemory). Must not throw.
    virtual SolveResult solve(const Ocp& ocp, const OcpContext& ctx, OcpWorkspace& ws, SolverMemory& mem,
                              const std::vector<double>& z0, const SolverOptions& opt, const Clock& clock) const = 0;
};

} // namespace mpct
