#pragma once
/// \file Study.h
/// The design algorithm (method.md §6, the paper's tractable version). Phase 1: for each sampled
/// sigma, a dichotomy on alpha for real-time feasibility on A0, then constraints and contraction
/// at alpha_hat. Phase 2: the survivors at their frozen alpha_hat, batch by batch, any failure
/// excludes. The algorithm emits evaluation requests and consumes their outcomes; an executor
/// runs them (in process or in worker processes), a cache makes identical settings (and
/// everything already stored, when resuming) free.

#include "design/Certification.h"
#include "design/DesignSpace.h"
#include "design/Evaluation.h"

#include <cstdint>
#include <functional>
#include <map>
#include <string>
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

/// Why and where a candidate was excluded.
struct Exclusion {
    int batch = -1;    ///< 0-based; 0 is A0 (phase 1)
    int scenario = -1; ///< 0-based within the batch
    Condition condition = Condition::None;
    std::string detail; ///< the failure, or where the long run failed ("" when nothing more is known)
    double alpha = 0.0; ///< the alpha evaluated
    /// "constraints", "does not settle: not settled by T_max = 10 s: ...", "numerical failure: ...".
    std::string describe() const;
    bool operator==(const Exclusion&) const = default;
};

struct Candidate {
    enum class Status { Pending, Admissible, Excluded };
    int index = 0;
    Sigma sigma{};
    SolverKind solver = SolverKind::Ipopt; ///< the candidate's solver (the study's, or drawn with sampleSolver)
    Status status = Status::Pending;
    double alphaHat = 0.0;
    DesignVector pi;            ///< pi(alpha_hat)
    double cumulatedCost = 0.0; ///< sum of closed-loop costs over the scenarios passed
    int scenariosPassed = 0;
    int batchesPassed = 0;
    double worstCRT = -1e300, worstCGamma = -1e300, worstCCstr = 0.0;
    Exclusion exclusion;          ///< when excluded
    int dichotomyEvaluations = 0; ///< phase-1 evaluations requested (cache hits included)

    double meanCost() const { return scenariosPassed ? cumulatedCost / scenariosPassed : 0.0; }
    /// Computational load: the worst solve time over its budget (C_RT + 1) on the scenarios passed.
    double load() const { return worstCRT + 1.0; }
    bool operator==(const Candidate&) const = default;
};

template <>
struct EnumNames<Candidate::Status> {
    static constexpr const char* what = "candidate status";
    static constexpr std::pair<Candidate::Status, const char*> names[] = {{Candidate::Status::Pending, "pending"},
                                                                          {Candidate::Status::Admissible, "admissible"},
                                                                          {Candidate::Status::Excluded, "excluded"}};
};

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
};

/// Throws std::invalid_argument when `options` cannot mean what they say for `problem`: a long
/// run that could never settle (checkHorizon), or the paper's window T so short that settings of
/// the search space get one update in it (J_ol(m) <= gamma J_ol(1) with m = 1 never holds).
void checkStudyForProblem(const Problem& problem, const StudyOptions& options);

/// The N_trials of the certificate a study states: every setting that entered phase 2 counts
/// (with the front search a sigma can give several), and never fewer than the sigma sampled.
int certificateTrials(const StudyOptions& options, const std::vector<Candidate>& candidates);

/// The defaults of the command line, `make run` and the workbench: the fast solver, the cost /
/// load front and the long run (on PVTOL, with this machine's profile, about 70 s with 2 jobs for
/// the paper-scale study, 66 distinct settings certified). The sizes and conditions are the paper's.
StudyOptions recommendedStudyOptions();
/// The paper's configuration (Sec. V): Ipopt and the largest real-time-feasible alpha.
StudyOptions paperStudyOptions();

/// Reusable outcomes keyed by the effective setting (mu_d enters only through n_steps), batch
/// and mode. Pre-filled from a project file, it makes a resumed study skip finished work.
class EvaluationCache {
public:
    struct Key {
        int kappa, nSteps, N_pred, n_ctr, max_iter;
        double rho_f, rho_cstr;
        int batch;
        EvalMode mode;
        SolverKind solver;
        auto operator<=>(const Key&) const = default;
    };
    static Key keyOf(const EvalRequest& r);
    const BatchEvaluation* find(const EvalRequest& r) const;
    void insert(const EvalRequest& r, const BatchEvaluation& e);
    size_t size() const { return m_map.size(); }

private:
    std::map<Key, BatchEvaluation> m_map;
};

/// Runs a list of requests; calls `done(i, result)` as each finishes (any order).
class Executor {
public:
    virtual ~Executor() = default;
    virtual void run(const std::vector<EvalRequest>& requests,
                     const std::function<void(size_t, const BatchEvaluation&)>& done,
                     const std::function<bool()>& cancelled) = 0;
    /// How many requests it evaluates at once (the learned order's waves are at least this large).
    virtual int workers() const { return 1; }
};

/// One evaluator, one request after the other.
class SerialExecutor final : public Executor {
public:
    explicit SerialExecutor(Evaluator& e) : m_eval(e) {}
    void run(const std::vector<EvalRequest>& requests, const std::function<void(size_t, const BatchEvaluation&)>& done,
             const std::function<bool()>& cancelled) override;

private:
    Evaluator& m_eval;
};

struct StudyProgress {
    int phase = 1;              ///< 1 or 2
    int batch = 0;              ///< 0-based batch being evaluated
    double phase2Done = 0.0;    ///< share of phase 2's rounds done (the learned order runs several waves)
    int evaluationsDone = 0;    ///< evaluations run (cache hits excluded)
    int evaluationsPlanned = 0; ///< rough total, for a progress bar
    int excluded = 0;
    int admissible = 0; ///< surviving candidates so far
};

/// Progress, results as they are produced, and cancellation. Callbacks come from the thread
/// that runs the study, except cancelRequested, which evaluation threads also poll (between
/// scenarios): it must be thread-safe, and it may block to pause the study.
class StudyObserver {
public:
    virtual ~StudyObserver() = default;
    virtual void progress(const StudyProgress&) {}
    /// Every evaluation actually run (not cache hits): where a project file records it.
    virtual void evaluated(const EvalRequest&, const BatchEvaluation&) {}
    virtual void batchFinished(int batch, int excludedSoFar) {}
    /// The candidates after each round of phase 1 and each batch of phase 2 (live tables).
    virtual void candidatesUpdated(const std::vector<Candidate>&) {}
    virtual bool cancelRequested() { return false; }
};

struct StudyResult {
    std::vector<Candidate> candidates;
    /// [nb] how many settings were excluded at or before each batch (cumulative)
    std::vector<int> excludedAfterBatch;
    int evaluationsRun = 0;  ///< evaluations actually run
    long closedLoopsRun = 0; ///< their scenarios (closed-loop simulations)
    int cacheHits = 0;       ///< requests answered from the cache
    bool cancelled = false;
    long scenariosPerSurvivor = 0; ///< nb * nsb
    double certifiedEta = 1.0;     ///< failure probability bound the study supports at delta
    double delta = 1e-3;
    /// Candidates whose alpha = 0 setting (the same for every sigma) failed numerically on A0 and
    /// that went on from larger alphas, and the first failure's message.
    int alphaZeroFailures = 0;
    std::string alphaZeroFailure;

    /// Indices of the admissible candidates, best (lowest mean cost) first.
    std::vector<int> admissibleByCost() const;
};

/// The admissible candidates of `candidates`, lowest mean cost first (ties in index order).
std::vector<const Candidate*> admissibleByCost(const std::vector<Candidate>& candidates);

/// Indices of the points (cost, load) that no other point dominates (no higher cost and no
/// higher load, one of them lower), in the order given; equal points are all kept.
std::vector<size_t> nonDominated(const std::vector<std::pair<double, double>>& costLoad);

/// The certified front: the admissible candidates no other admissible one dominates in (mean
/// cost, load), lowest load first; for each load level, the cheapest certified setting.
std::vector<const Candidate*> certifiedFront(const std::vector<Candidate>& candidates);

/// Identical settings among `settings` (the same effective pi and solver, as the evaluation
/// cache keys them: several sigma can reach one setting), each once, in order, with how many of
/// `settings` are it.
std::vector<std::pair<const Candidate*, int>> distinctSettings(const std::vector<const Candidate*>& settings);

/// True when the paper's search froze the candidates at alpha = 1 and that setting failed: on a
/// fast device every candidate then tries the same most expensive setting. No candidate is
/// admissible and at least half were excluded at alpha = 1. The admissible search is the remedy;
/// the command line and the workbench say so.
bool collapsedAtAlphaOne(const StudyOptions& o, const std::vector<Candidate>& candidates);

/// Draws the sigma candidates of a study.
std::vector<Sigma> sampleCandidates(const StudyOptions& o);
/// The solver of each candidate: the study's, or drawn per candidate with sampleSolver (from a
/// stream of its own, so the sigmas do not change).
std::vector<SolverKind> candidateSolvers(const StudyOptions& o);
/// Draws the scenario batches of a study: [nb][nsb].
std::vector<std::vector<Scenario>> drawBatches(const Problem& p, const StudyOptions& o);

/// Runs the study over `sigmas`. `cache` may hold earlier outcomes (resume); new outcomes are
/// added to it.
StudyResult runStudy(const StudyOptions& options, const std::vector<Sigma>& sigmas, Executor& executor,
                     EvaluationCache& cache, StudyObserver* observer = nullptr);

} // namespace mpct
