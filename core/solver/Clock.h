#pragma once
/// \file Clock.h
/// How solve times are measured (method.md §5). Wall time as in the paper; thread CPU time, robust on
/// a loaded machine; and a deterministic model of the solver's work, so that verdicts are
/// reproducible (tests, resumable studies). Every result records which clock produced it.

#include "base/EnumNames.h"

#include <memory>
#include <string>

namespace mpct {

/// Which clock charges solve times: wall time (the paper), the thread's CPU time, or the
/// deterministic model of the solver's work.
enum class ClockKind { Wall, Cpu, Model };

template <>
struct EnumNames<ClockKind> {
    static constexpr const char* what = "clock";
    static constexpr std::pair<ClockKind, const char*> names[] = {
        {ClockKind::Wall, "wall"}, {ClockKind::Cpu, "cpu"}, {ClockKind::Model, "model"}};
};

/// The work a solve has done so far: what the model clock charges for.
struct SolveWork {
    int iterations = 0;
    int costEvaluations = 0;     ///< J only
    int gradientEvaluations = 0; ///< J and gradient
    int hessianEvaluations = 0;  ///< J, gradient and Gauss-Newton Hessian
    int subSteps = 0;            ///< RK4 sub-steps of one prediction (N_pred * n_steps)
    int nz = 0;                  ///< decision variables
};

class Clock {
public:
    virtual ~Clock() = default;
    virtual ClockKind kind() const = 0;
    /// An opaque reading taken when a solve starts.
    virtual double mark() const = 0;
    /// Seconds charged to a solve that started at `mark` and has done `work` so far.
    virtual double elapsed(double mark, const SolveWork& work) const = 0;
    /// True if elapsed time never runs ahead of wall time (wall and thread CPU time).
    virtual bool boundedByWallTime() const { return false; }
};

/// One solve timed on a clock, from construction. `exceeds` runs every iteration, so it must be
/// cheap: reading the thread CPU clock is a system call (about 1.3 us on this virtual machine,
/// several per cent of a fast-solver iteration), and while the wall time since the start is
/// within the budget, a clock bounded by wall time cannot have exceeded it either.
class SolveTimer {
public:
    explicit SolveTimer(const Clock& clock);
    double elapsed(const SolveWork& work) const { return m_clock.elapsed(m_mark, work); }
    bool exceeds(double budget, const SolveWork& work) const;

private:
    const Clock& m_clock;
    double m_mark, m_wallMark;
};

/// steady_clock seconds.
class WallClock final : public Clock {
public:
    ClockKind kind() const override { return ClockKind::Wall; }
    double mark() const override { return now(); }
    double elapsed(double mark, const SolveWork&) const override { return now() - mark; }
    bool boundedByWallTime() const override { return true; }
    /// steady_clock seconds (a vDSO read, tens of nanoseconds).
    static double now();
};

/// CPU time of the calling thread (CLOCK_THREAD_CPUTIME_ID).
class ThreadCpuClock final : public Clock {
public:
    ClockKind kind() const override { return ClockKind::Cpu; }
    double mark() const override;
    double elapsed(double mark, const SolveWork&) const override;
    bool boundedByWallTime() const override { return true; }
};

/// Deterministic: a fixed cost per solver iteration plus a cost per evaluated RK4 sub-step, more
/// for an evaluation with derivatives (the stage-wise condensing makes that cost independent of
/// nz, to first order). The costs of each solver, calibrated on this project's reference machine
/// for the native sweeps (ocp/OcpNative.h; README, Benchmarks), are in the solver registry
/// (SolverRegistry.h). They are constants, not measurements, so the verdicts are the same on
/// every machine, with or without a C compiler.
class ModelClock final : public Clock {
public:
    struct Costs {
        double perSolve = 1.5e-3;           ///< s, fixed set-up of one solve (Ipopt + MUMPS)
        double perIteration = 4.5e-4;       ///< s, the solver's own work per iteration
        double perSubStep = 5.2e-8;         ///< s, one RK4 sub-step with stage cost, values only
        double perSubStepGradient = 6.8e-8; ///< s, extra per sub-step of a gradient evaluation
        double perSubStepHessian = 6.4e-8;  ///< s, extra per sub-step of a Gauss-Newton evaluation
    };
    ModelClock() = default;
    explicit ModelClock(const Costs& c) : m_costs(c) {}
    ClockKind kind() const override { return ClockKind::Model; }
    double mark() const override { return 0.0; }
    double elapsed(double mark, const SolveWork& w) const override;
    const Costs& costs() const { return m_costs; }

private:
    Costs m_costs;
};

/// A clock of `kind`; the model clock charges `modelCosts`.
std::unique_ptr<Clock> makeClock(ClockKind kind, const ModelClock::Costs& modelCosts);

} // namespace mpct
