#pragma once
/// \file Clock.h
/// How solve times are measured (method.md §5). Wall time as in the paper; thread CPU time, robust on
/// a loaded machine; and a deterministic model of the solver's work, so that verdicts are
/// reproducible (tests, resumable studies). Every result records which clock produced it.

#include "base/EnumNames.h"

#include <array>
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
    int steps = 0;               ///< prediction steps N_pred (the derivative sweeps work per step)
    int nz = 0;                  ///< decision variables
    int factorisations = 0;      ///< dense Cholesky factorisations (the fast solver); Ipopt: its iterations
    int qpSteps = 0;             ///< the fast solver's projected-Newton steps in its box QPs; Ipopt: 0
    bool operator==(const SolveWork&) const = default;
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

/// Deterministic: the solve time as a function of the solver's work (SolveWork), so that the
/// verdicts are reproducible bit for bit, on any machine and under any load:
///
///   t = margin * ( perSolve + perIteration iterations
///                  + subSteps (perSubStep evaluations + perSubStepGradient (gradient + Hessian
///                              evaluations) + perSubStepHessian Hessian evaluations)
///                  + perIterationNz2 iterations nz^2 + perFactorisationNz3 factorisations nz^3
///                  + perHessianNz2 Hessian evaluations nz^2
///                  + perHessianStepNz Hessian evaluations steps nz
///                  + perDerivativeStep (gradient + Hessian evaluations) steps
///                  + perSolveNz2 nz^2 + perQpStepNz2 QP steps nz^2 ).
///
/// The costs are a device profile's (device/Calibration.h: fitted to measurements of a machine
/// or a target); the defaults of each solver in the registry are the reference machine's, for
/// tests. Terms are added in this order, so a profile whose later costs are zero charges exactly
/// what the first, three-term model did (and one without the last, what the eleven-term one did).
class ModelClock final : public Clock {
public:
    struct Costs {
        double perSolve = 1.5e-3;           ///< s, fixed set-up of one solve
        double perIteration = 4.5e-4;       ///< s, the solver's own work per iteration
        double perSubStep = 5.2e-8;         ///< s, one RK4 sub-step with stage cost, values only
        double perSubStepGradient = 6.8e-8; ///< s, extra per sub-step of a gradient evaluation
        double perSubStepHessian = 6.4e-8;  ///< s, extra per sub-step of a Gauss-Newton evaluation
        double perIterationNz2 = 0.0;       ///< s, dense matrix work of an iteration, per nz^2
        double perFactorisationNz3 = 0.0;   ///< s, one dense factorisation, per nz^3
        double perHessianNz2 = 0.0;         ///< s, condensing and copying one Hessian, per nz^2
        double perHessianStepNz = 0.0;      ///< s, the condensing sweep of a Hessian evaluation, per step and nz
        double perDerivativeStep = 0.0;     ///< s, the backward sweep of a gradient or Hessian evaluation, per step
        double perSolveNz2 = 0.0;           ///< s, a solve's set-up of its nz x nz structures (Ipopt: MUMPS' analysis)
        double perQpStepNz2 = 0.0; ///< s, one step of the fast solver's box QP (products, factor updates), per nz^2
        bool operator==(const Costs&) const = default;
        /// In the order of kTermNames and terms().
        std::array<double, 12> asArray() const;
        static Costs fromArray(const std::array<double, 12>& c);
    };
    static constexpr int kTerms = 12;
    /// The costs' names in profiles (device/ProfileFile.h), in the order of Costs::asArray.
    static constexpr const char* kTermNames[] = {"per_solve",
                                                 "per_iteration",
                                                 "per_sub_step",
                                                 "per_sub_step_gradient",
                                                 "per_sub_step_hessian",
                                                 "per_iteration_nz2",
                                                 "per_factorisation_nz3",
                                                 "per_hessian_nz2",
                                                 "per_hessian_step_nz",
                                                 "per_derivative_step",
                                                 "per_solve_nz2",
                                                 "per_qp_step_nz2"};
    static_assert(std::size(kTermNames) == kTerms);
    /// Profiles, times files and stored studies written before the later terms existed lack
    /// them: the costs from this index on may be absent (then 0), the ones before are required.
    static constexpr int kRequiredTerms = 11;
    /// What each cost multiplies for a solve that did `w`: predict(c, w) is the sum of
    /// c.asArray()[i] * terms(w)[i] (the fit of a calibration is linear in these).
    static std::array<double, kTerms> terms(const SolveWork& w);
    ModelClock() = default;
    explicit ModelClock(const Costs& c, double margin = 1.0) : m_costs(c), m_margin(margin) {}
    ClockKind kind() const override { return ClockKind::Model; }
    double mark() const override { return 0.0; }
    double elapsed(double mark, const SolveWork& w) const override;
    /// The time the costs predict, without the margin.
    static double predict(const Costs& c, const SolveWork& w);
    const Costs& costs() const { return m_costs; }
    double margin() const { return m_margin; }

private:
    Costs m_costs;
    double m_margin = 1.0;
};

/// A clock of `kind`; the model clock charges `modelCosts` times `margin`.
std::unique_ptr<Clock> makeClock(ClockKind kind, const ModelClock::Costs& modelCosts, double margin = 1.0);

} // namespace mpct
