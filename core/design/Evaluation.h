#pragma once
/// \file Evaluation.h
/// The unit of work of a study: one setting pi run in closed loop on one batch of scenarios.
/// The design algorithm only produces requests and consumes outcomes, so the same algorithm
/// runs with the real closed loop, a fake evaluator in tests, or worker processes.

#include "ocp/DesignVector.h"
#include "sim/ClosedLoop.h"
#include "sim/Scenario.h"
#include "solver/DeviceProfile.h"

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace mpct {

/// What an evaluation must establish, which decides how early it may stop.
enum class EvalMode {
    RealTime, ///< phase-1 dichotomy: every condition recorded, stop at the first scenario that is not real-time
    All,      ///< phase 2: stop at the first scenario that fails any condition
};

template <>
struct EnumNames<EvalMode> {
    static constexpr const char* what = "evaluation mode";
    static constexpr std::pair<EvalMode, const char*> names[] = {{EvalMode::RealTime, "rt"}, {EvalMode::All, "all"}};
};

struct EvalRequest {
    DesignVector pi;
    int batch = 0; ///< 0-based index into the study's batches
    EvalMode mode = EvalMode::All;
    SolverKind solver = SolverKind::Ipopt; ///< the candidate's solver
    bool operator==(const EvalRequest&) const = default;
};

/// The verdicts and indicators of one scenario (the closed-loop trajectories are not kept).
struct ScenarioOutcome {
    bool realTime = false, constraints = false, contraction = false, failed = false;
    /// The long run's: settled by T_max (true in the paper's window, which does not ask; and in
    /// outcomes stored before the long run existed).
    bool settles = true;
    double cRT = 0.0, cGamma = 0.0, cCstr = 0.0;
    double cost = 0.0;     ///< closed-loop cost (time average of l)
    double tSettle = -1.0; ///< s, long run: when it had settled (-1: it did not, or the window)
    std::string failure;   ///< why, when failed
    std::string detail;    ///< long run: where contraction or settling failed

    bool success() const { return failedCondition() == Condition::None; }
    Condition failedCondition() const { return firstFailed(failed, realTime, constraints, contraction, settles); }
    /// What is known of the failed condition beyond its name.
    std::string why() const { return failed ? failure : detail; }
    static ScenarioOutcome from(const ClosedLoopResult& r);
    bool operator==(const ScenarioOutcome&) const = default;
};

/// Whether an evaluation in `mode` stops after a scenario with outcome `o`: the dichotomy's at
/// the first scenario that is not real-time (or fails numerically), phase 2's at the first that
/// fails anything. Evaluators, real or fake, stop by this rule.
bool stopsAfter(EvalMode mode, const ScenarioOutcome& o);

/// Outcomes of the scenarios of one batch that were run, in order (fewer than the batch
/// size when the evaluation stopped early).
struct BatchEvaluation {
    std::vector<ScenarioOutcome> scenarios;
    double seconds = 0.0;       ///< wall time of the evaluation (not part of the result)
    double solverSeconds = 0.0; ///< of which inside the solver (not part of the result)
    bool allRealTime() const;
    int firstFailure() const; ///< index of the first failing scenario, -1 if none
    /// Same outcomes (timings are measurements, not results).
    bool operator==(const BatchEvaluation& o) const { return scenarios == o.scenarios; }
};

/// Options shared by every evaluation of a study.
struct EvalOptions {
    SimOptions sim;       ///< T, dev_acc, gamma, c_max, nominal model
    SolverOptions solver; ///< Hessian mode, tolerance
    ClockKind clock = ClockKind::Model;
    SolverKind solverKind = SolverKind::Ipopt; ///< the study's solver: Ipopt as in the paper, or the fast solver
    /// Device profiles (method.md §8), at most one per solver. With a profile for a solver, that
    /// solver's model clock charges the profile's costs times its margin, and dev_acc is relative
    /// to the profiled device. Stored with the study, so it stays reproducible when the file travels.
    std::vector<DeviceProfile> devices;

    /// The profile for `solver`, or null.
    const DeviceProfile* deviceFor(SolverKind solver) const;
    /// The clock that charges `solver`'s solves: the profile's model clock when there is one,
    /// otherwise a clock of kind `clock` (wall, thread CPU, or the model with the reference costs).
    std::unique_ptr<Clock> clockFor(SolverKind solver) const;
    /// Throws std::invalid_argument when the profiles do not fit: two for one solver, one for a
    /// model other than `modelHash` (empty: not checked), a clock other than the model clock.
    void checkDevices(const std::string& modelHash) const;
};

/// Thrown by an evaluator that noticed a cancellation between two scenarios: the partial batch
/// is discarded (never stored), so a resumed study evaluates it again whole.
struct EvaluationCancelled {};

/// Evaluates requests. Implementations need not be thread-safe; parallelism comes from one
/// evaluator per worker.
class Evaluator {
public:
    virtual ~Evaluator() = default;
    /// `cancelled`, if given, is polled between scenarios (it may block while paused).
    virtual BatchEvaluation evaluate(const EvalRequest& request, const std::function<bool()>& cancelled = {}) = 0;
};

/// Full closed loops (trajectories kept) of setting `pi` with `solver` on `scenarios`, for
/// charts. Stops early, returning those done, when `cancelled` says so.
std::vector<ClosedLoopResult> closedLoops(std::shared_ptr<const OcpModel> model, const DesignVector& pi,
                                          SolverKind solver, const EvalOptions& options,
                                          const std::vector<Scenario>& scenarios,
                                          const std::function<bool()>& cancelled = {});

/// A sample of the closed loops a running study simulates, for a live view: evaluators offer
/// every closed loop they finish, and the tap copies one at most every `interval` seconds (the
/// check before the copy is one atomic load and a clock read, so a study with a tap runs as fast
/// as one without). Thread-safe: evaluator threads offer, a viewer takes.
class ClosedLoopTap {
public:
    struct Sample {
        EvalRequest request;
        int scenario = 0; ///< within request.batch
        ClosedLoopResult result;
        long serial = 0; ///< grows with each sample kept
    };
    /// What a poll hands out: immutable and shared, so that a reader on another thread never
    /// sees a sample that is still being filled, and a view that holds one keeps it whole while
    /// the job publishes the next.
    using Snapshot = std::shared_ptr<const Sample>;
    explicit ClosedLoopTap(double intervalSeconds = 0.25) : m_interval(intervalSeconds) {}
    /// Whether a closed loop finished now would be kept.
    bool wants() const;
    void offer(const EvalRequest& request, int scenario, const ClosedLoopResult& result);
    /// The latest sample if it is newer than serial `seen` (0: any), else null; a poll copies
    /// no closed loop, only the pointer.
    Snapshot newerThan(long seen) const;

private:
    const double m_interval;
    std::atomic<double> m_next{0.0}; ///< steady-clock seconds before which nothing is kept
    mutable std::mutex m_mutex;      ///< guards the pointer only: the sample it points to is never written
    Snapshot m_sample;
};

/// The real thing: Ipopt in closed loop on the study's scenario batches.
class ClosedLoopEvaluator final : public Evaluator {
public:
    /// `tap`, if given, is offered every closed loop (it must outlive the evaluator).
    ClosedLoopEvaluator(std::shared_ptr<const OcpModel> model, std::vector<std::vector<Scenario>> batches,
                        EvalOptions options, ClosedLoopTap* tap = nullptr);
    ~ClosedLoopEvaluator() override;
    BatchEvaluation evaluate(const EvalRequest& request, const std::function<bool()>& cancelled = {}) override;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace mpct
