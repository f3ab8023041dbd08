#include "sim/Clock.h"

#include <chrono>
#include <ctime>
#include <stdexcept>

namespace mpct {

double WallClock::now()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

SolveTimer::SolveTimer(const Clock& clock) : m_clock(clock), m_mark(clock.mark()), m_wallMark(WallClock::now()) {}

bool SolveTimer::exceeds(double budget, const SolveWork& work) const
{
    if (m_clock.boundedByWallTime() && WallClock::now() - m_wallMark <= budget)
        return false;
    return elapsed(work) > budget;
}

double ThreadCpuClock::mark() const
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double ThreadCpuClock::elapsed(double mark, const SolveWork&) const { return this->mark() - mark; }

double ModelClock::elapsed(double, const SolveWork& w) const
{
    const double values = w.costEvaluations + w.gradientEvaluations + w.hessianEvaluations;
    const double derivatives = m_costs.perSubStepGradient * (w.gradientEvaluations + w.hessianEvaluations) +
                               m_costs.perSubStepHessian * w.hessianEvaluations;
    return m_costs.perSolve + m_costs.perIteration * w.iterations + w.subSteps * (m_costs.perSubStep * values + derivatives);
}

ModelClock::Costs ModelClock::calibratedFor(const std::string& solver)
{
    Costs c;
    if (solver == "fast") {
        // No linear-solver set-up: what remains is the dense factorisation per iteration.
        c.perSolve = 5e-6;
        c.perIteration = 3e-6;
    }
    return c;
}

std::unique_ptr<Clock> makeClock(const std::string& name, const std::string& solver)
{
    if (name == "wall")
        return std::make_unique<WallClock>();
    if (name == "cpu")
        return std::make_unique<ThreadCpuClock>();
    if (name == "model")
        return std::make_unique<ModelClock>(ModelClock::calibratedFor(solver));
    throw std::invalid_argument("unknown clock '" + name + "' (wall, cpu or model)");
}

} // namespace mpct
