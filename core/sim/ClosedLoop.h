#pragma once
/// \file ClosedLoop.h
/// Closed-loop simulation of one setting on one scenario (method.md §5): the plant integrated by RK4
/// at tau, the controller updated every kappa plant steps, and the paper's three success
/// conditions with their indicators.

#include "sim/Controller.h"
#include "sim/Scenario.h"

#include <string>
#include <vector>

namespace mpct {

/// Updating instants a closed loop may have (T / tau_u): its trajectories are kept in memory.
constexpr double kMaxUpdates = 1e7;

struct SimOptions {
    double T = 0.5;            ///< s, scenario duration; m = round(T / tau_u) updates
    double devAcc = 1.0;       ///< target is this much faster than this machine
    double gamma = 0.98;       ///< contraction: J_ol(m) <= gamma J_ol(1)
    double cMax = 0.1;         ///< constraint verdict: max violation <= c_max
    bool nominalModel = false; ///< controller uses the nominal p, the plant the scenario's p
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
    // ---- per update (m samples) ----
    std::vector<double> tSolver;         ///< s, as charged by the clock
    std::vector<double> tSolverMeasured; ///< s, thread CPU time (SimOptions::measureCpu), else empty
    std::vector<SolveWork> work;         ///< what each solve did (calibrations; not stored)
    std::vector<double> Jol;             ///< open-loop optimal cost J_ol(k)
    std::vector<int> iterations;
    std::vector<SolveStatus> status;
    // ---- totals over all solves (benchmarks: where the time goes) ----
    double evalSeconds = 0.0;   ///< wall time inside our evaluations
    double solverSeconds = 0.0; ///< wall time of the solves
    long evaluations = 0;       ///< cost + gradient + Hessian evaluations

    int m = 0;           ///< planned number of updates
    double budget = 0.0; ///< dev_acc * tau_u [s]
    bool realTime = true, constraints = true, contraction = true;
    double cRT = 0.0;                   ///< max_k t_solver / budget - 1   (<= 0: real time)
    double cGamma = 0.0;                ///< J_ol(m) / J_ol(1) - gamma     (<= 0: contracts)
    double cCstr = 0.0;                 ///< max violation                 (<= c_max: ok)
    double cost = 0.0;                  ///< time average of l along the plant trajectory
    double penalty = 0.0;               ///< time average of sum_i max(0, c_i)^2
    bool failed = false;                ///< non-finite state or cost, or a solver error
    std::string failure;                ///< why, when failed
    bool truncated = false;             ///< stopped early at the first failed condition
    ClockKind clock = ClockKind::Model; ///< which clock measured tSolver

    bool success() const { return !failed && realTime && constraints && contraction; }
    /// "real-time", "constraints", "contraction", "failure: ..." or "" when successful.
    std::string failedCondition() const;
};

/// "failure: <why>", "real-time", "constraints", "contraction" (the first that failed) or "".
std::string describeFailedCondition(bool failed, const std::string& failure, bool realTime, bool constraints,
                                    bool contraction);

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
