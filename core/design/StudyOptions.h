#pragma once
/// \file StudyOptions.h
/// What a study is asked to do: its sizes, bounds, conditions, searches and work order
/// (method.md §6), their limits and validation, and what it samples from them.

#include "design/Candidate.h"
#include "design/Certification.h"
#include "design/DesignSpace.h"
#include "design/Evaluation.h"

#include <cstdint>
#include <vector>

namespace mpct {

/// What the phase-1 dichotomy looks for on A0.
enum class AlphaSearch {
    /// The paper: the largest real-time-feasible alpha; constraints and contraction are then
    /// checked there, and a failure excludes the candidate.
    RealTime,
    /// Beyond the paper: when A0 fails at the real-time alpha, scan down from it in steps of eps
    /// (to 0 included) for the first alpha at which A0 passes every condition. On a fast device
    /// the paper's search stops every candidate at alpha = 1, the same most expensive setting
    /// for all, and if that one fails the constraints nothing is admissible; this search backs
    /// off to a cheaper alpha instead. A scan, not a bisection: in PVTOL both ends fail (too
    /// crude at alpha = 0, rho_f too high at alpha = 1) and the admissible band is in between.
    Admissible,
    /// Beyond the paper: a cost / computation front instead of one setting per sigma. After
    /// the real-time dichotomy, A0 is evaluated with every condition on the eps grid inside the
    /// real-time interval (alpha_hat, alpha_hat - eps, ..., 0), and every setting that passes and
    /// is not dominated in (mean cost on A0, load on A0) goes on to phase 2. On a fast device,
    /// where alpha = 1 is real-time for everything, this keeps the cheaper settings that leave
    /// the target's CPU to the rest of its software.
    Front,
};
template <>
struct EnumNames<AlphaSearch> {
    static constexpr const char* what = "alpha search";
    static constexpr std::pair<AlphaSearch, const char*> names[] = {
        {AlphaSearch::RealTime, "realtime"}, {AlphaSearch::Admissible, "admissible"}, {AlphaSearch::Front, "front"}};
};

/// How phase 2 orders its work. The certified set and every admissible setting's indicators do
/// not depend on it; only how much work the excluded settings cost, and where they are said to fail.
enum class WorkOrder {
    /// The paper: every survivor on batch 1, then every survivor on batch 2, and so on.
    Batches,
    /// Beyond the paper (its future work): the survivors in waves of kLearnedWave, the ones a
    /// classifier of the verdicts so far (FailureClassifier) finds likeliest to be excluded first;
    /// each wave runs first the batches at which the waves before it lost the most settings (then
    /// those whose scenarios came closest to failing). A setting is still certified only by
    /// passing every batch, and excluded only by a failure.
    Learned,
};
template <>
struct EnumNames<WorkOrder> {
    static constexpr const char* what = "work order";
    static constexpr std::pair<WorkOrder, const char*> names[] = {{WorkOrder::Batches, "batches"},
                                                                  {WorkOrder::Learned, "learned"}};
};
/// Settings per wave of the learned order, at least: a wave is what runs at once, so it bounds the
/// parallelism, and the smaller it is, the more later waves learn. An executor with more workers
/// gets waves of one setting per worker (Executor::workers), so none idles; its decisions then
/// differ from a smaller one's, its answer does not.
constexpr int kLearnedWave = 8;

/// How large a study may be: far beyond what runs in a day, small enough to fit in memory.
constexpr int kMaxTrials = 1000000;
constexpr int kMaxBatches = 100000;           ///< batches, and scenarios per batch
constexpr long long kMaxScenarios = 10000000; ///< batches x scenarios per batch
/// The finest alpha precision: the admissible scan and the front's grid evaluate A0 at up to
/// 1 / eps + 2 alphas of each sigma.
constexpr double kMinEps = 1e-3;

struct StudyOptions {
    int nTrials = 100;              ///< sigma candidates
    int nBatches = 30;              ///< nb, A[1] = A0 included
    int batchSize = 10;             ///< nsb
    double eps = 0.15;              ///< alpha precision of the dichotomy
    std::uint64_t seed = 1;         ///< sigma sampling
    std::uint64_t scenarioSeed = 1; ///< scenario batches
    DesignBounds bounds;
    EvalOptions eval;
    /// Beyond the paper: draw the solver of each candidate (Ipopt or the fast solver) as an extra
    /// categorical component, to see which solver makes which settings feasible.
    bool sampleSolver = false;
    AlphaSearch alphaSearch = AlphaSearch::RealTime;
    WorkOrder workOrder = WorkOrder::Batches;
    int admittedFailures = 0; ///< r of the certificate the study states (it admits none)
    CertificationBound certification = CertificationBound::Conservative;
    double delta = 1e-3; ///< confidence parameter of the stated certificate
    /// Beyond the paper: when it holds a candidate, the study re-certifies that one setting
    /// (`mpctuner recertify`): its pi evaluated with eval.solverKind on every batch, A0 included,
    /// with all conditions, as phase 2 does, instead of sampling candidates. The candidate is as
    /// it was in the study it comes from (index, sigma, alpha_hat, pi); N_trials stays that
    /// study's, whose selection the certificate still accounts for.
    std::vector<Candidate> recertified;
    void validate() const;
    /// The solvers the candidates run: eval.solverKind, or both with sampleSolver.
    std::vector<SolverKind> solvers() const;
    /// How many settings the study may certify: one per sigma, or with the front search one per
    /// point of the eps grid per sigma. A stored study with more is damaged.
    long long maxCandidates() const;
    /// The most closed loops the study may run: phase 1's dichotomy and scan on A0 for every
    /// sigma, then every setting it may certify through every other batch. What a client asks
    /// before a study that may take days.
    double maxClosedLoops() const;
};

/// Throws std::invalid_argument when `options` cannot mean what they say for `problem`: a long
/// run that could never settle (checkHorizon), or the paper's window T so short that settings of
/// the search space get one update in it (J_ol(m) <= gamma J_ol(1) with m = 1 never holds).
void checkStudyForProblem(const Problem& problem, const StudyOptions& options);

/// The window T when none is given: 25 tau, the paper's 0.5 s on PVTOL (tau = 0.02 s) in every
/// problem's own time scale (tau is set by its fastest dynamics), and at least 2.5 updating periods
/// of the slowest setting the bounds allow, at most half the problem's T_max.
double defaultWindow(const Problem& problem, const DesignBounds& bounds);

/// The N_trials of the certificate a study states: every setting that entered phase 2 counts
/// (with the front search a sigma can give several), and never fewer than the sigma sampled.
int certificateTrials(const StudyOptions& options, const std::vector<Candidate>& candidates);

/// The defaults of the command line, `make run` and the workbench: the fast solver, the cost /
/// load front and the long run (on PVTOL, with this machine's profile, about 70 s with 2 jobs for
/// the paper-scale study, 66 distinct settings certified). The sizes and conditions are the paper's.
StudyOptions recommendedStudyOptions();
/// The paper's configuration (Sec. V): Ipopt and the largest real-time-feasible alpha.
StudyOptions paperStudyOptions();

/// Draws the sigma candidates of a study.
std::vector<Sigma> sampleCandidates(const StudyOptions& o);
/// The solver of each candidate: the study's, or drawn per candidate with sampleSolver (from a
/// stream of its own, so the sigmas do not change).
std::vector<SolverKind> candidateSolvers(const StudyOptions& o);
/// Draws the scenario batches of a study: [nb][nsb].
std::vector<std::vector<Scenario>> drawBatches(const Problem& p, const StudyOptions& o);

} // namespace mpct
