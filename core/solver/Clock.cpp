#include "solver/Clock.h"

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
    return m_costs.perSolve + m_costs.perIteration * w.iterations +
           w.subSteps * (m_costs.perSubStep * values + derivatives);
}

std::unique_ptr<Clock> makeClock(ClockKind kind, const ModelClock::Costs& modelCosts)
{
    switch (kind) {
    case ClockKind::Wall: return std::make_unique<WallClock>();
    case ClockKind::Cpu: return std::make_unique<ThreadCpuClock>();
    case ClockKind::Model: return std::make_unique<ModelClock>(modelCosts);
    }
    throw std::invalid_argument("makeClock: no such clock");
}

} // namespace mpct
