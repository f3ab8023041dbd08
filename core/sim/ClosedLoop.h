#pragma once
/// \file ClosedLoop.h
/// Closed-loop simulation of one setting on one scenario (method.md §5): the plant integrated by RK4
/// at tau, the controller updated every kappa plant steps, and the success conditions with their
/// indicators: the paper's three over one window T, or, in the long run, until the loop settles.

#include "sim/Condition.h"
#include "sim/Conditions.h"
#include "sim/Controller.h"
#include "sim/Scenario.h"

#include <string>
#include <vector>

namespace mpct {

/// Updating instants a closed loop may have (T / tau_u): its trajectories are kept in memory.
constexpr double kMaxUpdates = 1e7;

/// How long a closed loop runs and what its contraction condition is (method.md §5).
enum class Horizon {
    /// The paper's: m = round(T / tau_u) updates, J_ol(m) <= gamma J_ol(1), the cost over [0, T].
    Window,
    /// Beyond the paper: until the loop settles (the problem's [settle]) or T_max, with
    /// contraction on every window of length T until then, and the cost over [0, T_max].
    LongRun,
};
template <>
struct EnumNames<Horizon> {
    static constexpr const char* what = "horizon";
    static constexpr std::pair<Horizon, const char*> names[] = {{Horizon::Window, "window"},
                                                                {Horizon::LongRun, "long-run"}};
};

struct SimOptions {
    /// s: the paper's scenario duration, m = round(T / tau_u) updates; in the long run, the
    /// contraction window.
    double T = 0.5;
    /// The struct's default is the paper's, which is also what a study stored before the long
    /// run existed reads as; recommendedStudyOptions() and the command line choose LongRun.
    Horizon horizon = Horizon::Window;
    /// s: when beyond what the verdicts cover, the loop goes on to round(duration / tau_u) updates
    /// for its trajectories (charts); the verdicts and indicators stay those of the certified part.
    double duration = 0.0;
    double devAcc = 1.0;       ///< target is this much faster than this machine
    double gamma = 0.98;       ///< contraction: J_ol(m) <= gamma J_ol(1)
    double cMax = 0.1;         ///< constraint verdict: max violation <= c_max
    bool nominalModel = false; ///< controller uses the nominal p, the plant the scenario's p
    /// When a solve's control applies (method.md §5): the struct's default is the paper's, which a
    /// study stored before the option reads as; recommendedStudyOptions() chooses Delay::Update.
    Delay delay = Delay::None;
    /// The document's measurement noise, disturbance signals and set-point steps (sim/Signals.h);
    /// off, the paper's loop: the exact state, the disturbances at their nominal values, q
    /// constant. The struct's default is the paper's, as with `delay`.
    bool scenarioSignals = false;
    /// Abort a solve once it exceeds dev_acc * tau_u (its verdict is known; the rest of its
    /// iterations would only cost time).
    bool abortOnBudget = false;
    /// End the scenario at the first real-time failure / constraint violation beyond c_max (the
    /// design algorithm only needs the verdicts). Off: full trajectories.
    bool stopOnRealTimeFailure = false;
    bool stopOnConstraintFailure = false;
    /// All three of the above.
    bool stopAtFirstFailure = false;
    /// Also time each solve on the thread CPU clock (ClosedLoopResult::tSolverMeasured), beside
    /// what the clock charges: the charts set a device's modelled times against this machine's.
    bool measureCpu = false;
};

struct ClosedLoopResult {
    // ---- per plant step (m * kappa + 1 samples) ----
    std::vector<double> t;              ///< s
    std::vector<std::vector<double>> x; ///< [nx] each
    std::vector<std::vector<double>> u; ///< [nu] each, the control applied from t on
    std::vector<double> violation;      ///< max_i max(0, c_i) at each plant sample
    std::vector<std::vector<double>> d; ///< [nd] the disturbances at each plant sample (empty without)
    std::vector<std::vector<double>> q; ///< [nq] the task parameters at each plant sample (empty without steps)
    /// The updating period kappa tau, in the document's time unit (0: a loop stored before it was
    /// kept, whose candidate's setting says it).
    double tauU = 0.0;
    // ---- per update (m samples) ----
    std::vector<std::vector<double>> xMeasured; ///< [nx] the state the controller was given (empty without noise)
    std::vector<double> tSolver;                ///< s, as charged by the clock
    std::vector<double> tSolverMeasured;        ///< s, thread CPU time (SimOptions::measureCpu), else empty
    std::vector<SolveWork> work;                ///< what each solve did (calibrations; not stored)
    std::vector<double> Jol;                    ///< open-loop optimal cost J_ol(k)
    std::vector<int> iterations;
    std::vector<SolveStatus> status;
    // ---- totals over all solves (benchmarks: where the time goes) ----
    double evalSeconds = 0.0;   ///< wall time inside our evaluations
    double solverSeconds = 0.0; ///< wall time of the solves
    long evaluations = 0;       ///< cost + gradient + Hessian evaluations

    Horizon horizon = Horizon::Window;
    int m = 0;           ///< updates the verdicts cover: planned (window) or run (long run)
    double budget = 0.0; ///< dev_acc * tau_u [s]
    bool realTime = true, constraints = true, contraction = true;
    bool settles = true;     ///< long run: settled by T_max (the window does not ask)
    double tSettle = -1.0;   ///< s, long run: when it had settled (-1: it did not)
    double tCertified = 0.0; ///< s, the end of what the verdicts cover (the trajectories may go on)
    double cRT = 0.0;        ///< max_k t_solver / budget - 1   (<= 0: real time)
    /// window: J_ol(m) / J_ol(1) - gamma; long run: the worst window's excess ratio - gamma
    double cGamma = 0.0; ///< (<= 0: contracts)
    double cCstr = 0.0;  ///< max violation                 (<= c_max: ok)
    /// window: time average of l over [0, T]; long run: over [0, T_max], the settled loop's last
    /// dwell standing for the rest
    double cost = 0.0;
    double penalty = 0.0;               ///< time average of sum_i max(0, c_i)^2
    bool failed = false;                ///< non-finite state or cost, or a solver error
    std::string failure;                ///< why, when failed
    std::string detail;                 ///< long run: where contraction or settling failed
    bool truncated = false;             ///< stopped early at the first failed condition
    ClockKind clock = ClockKind::Model; ///< which clock measured tSolver

    bool success() const { return failedCondition() == Condition::None; }
    Condition failedCondition() const { return firstFailed(failed, realTime, constraints, contraction, settles); }
    /// What is known of the failed condition beyond its name (the failure, or where the long run failed).
    std::string why() const { return failed ? failure : detail; }
};

/// The longest a long run of `problem` can be certified for: T_max after the latest step (a
/// set-point's or a disturbance's) its scenarios can draw. What a stored t_settle lies within.
double longRunBound(const Problem& problem);

/// Throws std::invalid_argument when a long run of `problem` could never settle under `options`
/// (a dwell longer than T_max).
void checkHorizon(const Problem& problem, const SimOptions& options);

/// Runs the closed loop; `mem` is memory of `solver`. Never throws for numerical trouble: it is
/// recorded in the result. Throws std::invalid_argument for a scenario of other dimensions than
/// the model's or more than kMaxUpdates updates.
ClosedLoopResult simulate(std::shared_ptr<const OcpModel> model, const DesignVector& pi, const Scenario& scenario,
                          const SimOptions& options, const Solver& solver, SolverMemory& mem, const Clock& clock,
                          const SolverOptions& solverOptions = {});
/// The same with a memory of its own for this closed loop.
ClosedLoopResult simulate(std::shared_ptr<const OcpModel> model, const DesignVector& pi, const Scenario& scenario,
                          const SimOptions& options, const Solver& solver, const Clock& clock,
                          const SolverOptions& solverOptions = {});

} // namespace mpct
