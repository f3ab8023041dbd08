#pragma once
/// \file Simulation.h
/// Closed loops outside a study, as both clients run them: one setting on one scenario
/// (`mpctuner simulate`), a stored candidate on its study's first batch (stored for the charts),
/// and stored candidates on one of the study's scenarios run on past the certified part. Each
/// compiles the model itself, so a client calls it from its job thread, never its GUI thread.

#include "design/Evaluation.h"
#include "ocp/OcpBackend.h"
#include "problem/Problem.h"
#include "store/ProjectStore.h"

#include <functional>
#include <string>
#include <vector>

namespace mpct {

/// One setting in closed loop on one scenario.
struct SimulationRequest {
    Problem problem;
    std::string file; ///< the document's name, for messages
    DesignVector pi;
    SolverKind solver = SolverKind::Fast;
    EvalOptions eval;
    Scenario scenario;
    OcpBackend backend = OcpBackend::Native;
};

struct Simulation {
    ClosedLoopResult loop;
    /// Each soft constraint's violation max(0, c_i) at every plant sample of the loop, then each
    /// rate limit's (the moves' share, held over the period a move starts), as the closed loop
    /// measures them: [samples][nc + the controls with a rate limit].
    std::vector<std::vector<double>> violations;
};

/// Throws CompileError for a problem that does not compile.
Simulation simulate(const SimulationRequest& request);

/// What the plant and the sensor met at each plant sample of `loop` (a loop of `scenario` under
/// `options`), as CSV: t, the disturbances, the task parameters, the noise of each measured state,
/// to 17 digits. The exported replay's --signals reads it to replay the loop bit for bit.
std::string signalsCsv(const Problem& problem, const Scenario& scenario, const SimOptions& options,
                       const ClosedLoopResult& loop);

/// Candidate `candidate` of study `studyId` (as it stands: an interrupted study's candidates too)
/// on the study's first batch, each closed loop stored for the charts. Throws StoreError naming
/// what is not there. Stops between two loops when `cancelled` says so.
std::vector<ClosedLoopResult> simulateStoredCandidate(ProjectStore& store, long studyId, int candidate,
                                                      OcpBackend backend, const std::function<bool()>& cancelled = {});

/// The closed loops of `candidates` of study `studyId` (pending ones left out) on scenario
/// `scenario` of batch `batch`: the certified part as the study ran it, then on to `duration` in
/// the document's time unit, for the charts only (not stored). `progress(done, total)` after each.
std::vector<StoredTrajectory> simulateLonger(const ProjectStore& store, long studyId,
                                             const std::vector<int>& candidates, int batch, int scenario,
                                             double duration, OcpBackend backend,
                                             const std::function<void(int, int)>& progress = {},
                                             const std::function<bool()>& cancelled = {});

} // namespace mpct
