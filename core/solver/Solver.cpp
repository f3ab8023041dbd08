#include "solver/Solver.h"

#include <stdexcept>

namespace mpct {

const char* toString(HessianMode h)
{
    switch (h) {
    case HessianMode::GaussNewton: return "gauss-newton";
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
    throw std::invalid_argument("unknown Hessian option '" + s + "' (gauss-newton or limited-memory)");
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
