#pragma once
/// \file StudyRun.h
/// What the pieces of one runStudy call share (method.md §6): the options, the result being
/// built, the progress reported, and the evaluation of a round of requests, deduplicated and
/// answered from the cache where it can be.

#include "design/Study.h"

#include <vector>

namespace mpct {

class StudyRun {
public:
    StudyRun(const StudyOptions& options, Executor& executor, EvaluationCache& cache, StudyObserver* observer);

    const StudyOptions& options;
    StudyResult result;
    StudyProgress progress;

    /// One outcome per request: identical requests of the round run once, requests the cache
    /// holds do not run; every evaluation run is added to the cache and told to the observer.
    /// Null entries: the study was cancelled before they ran.
    std::vector<const BatchEvaluation*> evaluate(const std::vector<EvalRequest>& requests);
    /// Whether the study was cancelled during the round that gave `outcomes` (then
    /// result.cancelled is set and the study returns what it has).
    bool interrupted(const std::vector<const BatchEvaluation*>& outcomes);
    const EvaluationCache& cache() const { return m_cache; }
    /// How many requests the executor evaluates at once.
    int workers() const { return m_executor.workers(); }

    int excludedCount() const;
    void reportProgress();
    void reportCandidates();
    /// result.excludedAfterBatch[batch], set or changed.
    void reportBatch(size_t batch);

private:
    bool cancelled() const;

    Executor& m_executor;
    EvaluationCache& m_cache;
    StudyObserver* m_observer;
};

} // namespace mpct
