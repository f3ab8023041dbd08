#include "solver/Solver.h"

#include <stdexcept>

namespace mpct {

const char* toString(HessianMode h)
{
    switch (h) {
    case HessianMode::GaussNewton: return "gauss-newton";
    case HessianMode::Exact: return "exact";
    case HessianMode::LimitedMemory: return "limited-memory";
    }
    return "?";
}

HessianMode hessianModeFromString(const std::string& s)
{
    if (s == "gauss-newton")
        return HessianMode::GaussNewton;
    if (s == "limited-memory")
        return HessianMode::LimitedMemory;
    if (s == "exact")
        return HessianMode::Exact;
    throw std::invalid_argument("unknown Hessian option '" + s + "' (gauss-newton, exact or limited-memory)");
}

double evaluateWithHessian(const Ocp& ocp, HessianMode mode, const double* z, const OcpContext& ctx,
                           OcpWorkspace& ws, double* grad, double* hess)
{
    return mode == HessianMode::Exact ? ocp.exactHessian(z, ctx, ws, grad, hess)
                                      : ocp.gaussNewton(z, ctx, ws, grad, hess);
}

const char* toString(SolveStatus s)
{
    switch (s) {
    case SolveStatus::Converged: return "converged";
    case SolveStatus::MaxIterations: return "max-iterations";
    case SolveStatus::TimeBudgetExceeded: return "time-budget-exceeded";
    case SolveStatus::EvaluationError: return "evaluation-error";
    case SolveStatus::Failed: return "failed";
    }
    return "?";
}

} // namespace mpct
