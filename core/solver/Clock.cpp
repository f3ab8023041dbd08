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

double ModelClock::predict(const Costs& c, const SolveWork& w)
{
    // The first three terms grouped as the first, three-term model did (the reference costs give
    // the same bits, so stored studies resume identically); terms() is the same sum, regrouped.
    const double values = w.costEvaluations + w.gradientEvaluations + w.hessianEvaluations;
    const double derivatives = c.perSubStepGradient * (w.gradientEvaluations + w.hessianEvaluations) +
                               c.perSubStepHessian * w.hessianEvaluations;
    const double nz = w.nz;
    return c.perSolve + c.perIteration * w.iterations + w.subSteps * (c.perSubStep * values + derivatives) +
           c.perIterationNz2 * w.iterations * nz * nz + c.perFactorisationNz3 * w.factorisations * nz * nz * nz +
           c.perHessianNz2 * w.hessianEvaluations * nz * nz +
           c.perHessianStepNz * w.hessianEvaluations * static_cast<double>(w.steps) * nz +
           c.perDerivativeStep * static_cast<double>(w.gradientEvaluations + w.hessianEvaluations) * w.steps +
           c.perSolveNz2 * nz * nz + c.perQpStepNz2 * w.qpSteps * nz * nz;
}

std::array<double, ModelClock::kTerms> ModelClock::terms(const SolveWork& w)
{
    const double values = w.costEvaluations + w.gradientEvaluations + w.hessianEvaluations;
    const double s = w.subSteps, nz = w.nz;
    return {1.0,
            static_cast<double>(w.iterations),
            s * values,
            s * (w.gradientEvaluations + w.hessianEvaluations),
            s * w.hessianEvaluations,
            w.iterations * nz * nz,
            w.factorisations * nz * nz * nz,
            w.hessianEvaluations * nz * nz,
            w.hessianEvaluations * static_cast<double>(w.steps) * nz,
            static_cast<double>(w.gradientEvaluations + w.hessianEvaluations) * w.steps,
            nz * nz,
            w.qpSteps * nz * nz};
}

std::array<double, ModelClock::kTerms> ModelClock::Costs::asArray() const
{
    return {perSolve,          perIteration,      perSubStep,          perSubStepGradient,
            perSubStepHessian, perIterationNz2,   perFactorisationNz3, perHessianNz2,
            perHessianStepNz,  perDerivativeStep, perSolveNz2,         perQpStepNz2};
}

ModelClock::Costs ModelClock::Costs::fromArray(const std::array<double, kTerms>& c)
{
    return Costs{c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8], c[9], c[10], c[11]};
}

double ModelClock::elapsed(double, const SolveWork& w) const { return m_margin * predict(m_costs, w); }

std::unique_ptr<Clock> makeClock(ClockKind kind, const ModelClock::Costs& modelCosts, double margin)
{
    switch (kind) {
    case ClockKind::Wall: return std::make_unique<WallClock>();
    case ClockKind::Cpu: return std::make_unique<ThreadCpuClock>();
    case ClockKind::Model: return std::make_unique<ModelClock>(modelCosts, margin);
    }
    throw std::invalid_argument("makeClock: no such clock");
}

} // namespace mpct
