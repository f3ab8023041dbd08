#pragma once
/// \file Study.h
/// The design algorithm (method.md §6, the paper's tractable version). Phase 1: for each sampled
/// sigma, a dichotomy on alpha for real-time feasibility on A0, then constraints and contraction
/// at alpha_hat. Phase 2: the survivors at their frozen alpha_hat, batch by batch, any failure
/// excludes. The algorithm emits evaluation requests and consumes their outcomes; an executor
/// runs them (in process or in worker processes), a cache makes identical settings (and
/// everything already stored, when resuming) free.

#include "design/Candidate.h"
#include "design/EvaluationCache.h"
#include "design/Executor.h"
#include "design/StudyOptions.h"

#include <string>
#include <vector>

namespace mpct {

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
    /// Seconds the study has been held paused so far (inside cancelRequested): not work, so not
    /// part of the time the project file records. Thread-safe, as cancelRequested.
    virtual double pausedSeconds() const { return 0.0; }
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

/// True when the paper's search froze the candidates at alpha = 1 and that setting failed: on a
/// fast device every candidate then tries the same most expensive setting. No candidate is
/// admissible and at least half were excluded at alpha = 1. The admissible search is the remedy;
/// the command line and the workbench say so.
bool collapsedAtAlphaOne(const StudyOptions& o, const std::vector<Candidate>& candidates);

/// Runs the study over `sigmas`. `cache` may hold earlier outcomes (resume); new outcomes are
/// added to it.
StudyResult runStudy(const StudyOptions& options, const std::vector<Sigma>& sigmas, Executor& executor,
                     EvaluationCache& cache, StudyObserver* observer = nullptr);

} // namespace mpct
