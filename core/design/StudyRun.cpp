#include "design/StudyRun.h"

#include <algorithm>
#include <map>

namespace mpct {

StudyRun::StudyRun(const StudyOptions& o, Executor& executor, EvaluationCache& cache, StudyObserver* observer)
    : options(o), m_executor(executor), m_cache(cache), m_observer(observer)
{
}

bool StudyRun::cancelled() const { return m_observer && m_observer->cancelRequested(); }

std::vector<const BatchEvaluation*> StudyRun::evaluate(const std::vector<EvalRequest>& reqs)
{
    std::vector<const BatchEvaluation*> out(reqs.size(), nullptr);
    std::vector<EvalRequest> todo;
    std::vector<std::vector<size_t>> users; // the requests each of `todo` answers
    std::map<EvaluationCache::Key, size_t> inRound;
    for (size_t i = 0; i < reqs.size(); ++i) {
        if (const BatchEvaluation* hit = m_cache.find(reqs[i])) {
            out[i] = hit;
            ++result.cacheHits;
            continue;
        }
        auto key = EvaluationCache::keyOf(reqs[i]);
        auto it = inRound.find(key);
        if (it != inRound.end()) {
            users[it->second].push_back(i);
            ++result.cacheHits;
            continue;
        }
        inRound[key] = todo.size();
        todo.push_back(reqs[i]);
        users.push_back({i});
    }
    m_executor.run(
        todo,
        [&](size_t k, const BatchEvaluation& e) {
            m_cache.insert(todo[k], e);
            ++result.evaluationsRun;
            result.closedLoopsRun += static_cast<long>(e.scenarios.size());
            ++progress.evaluationsDone;
            if (m_observer) {
                m_observer->evaluated(todo[k], e);
                m_observer->progress(progress);
            }
        },
        [this] { return cancelled(); });
    for (size_t k = 0; k < todo.size(); ++k)
        for (size_t i : users[k])
            out[i] = m_cache.find(todo[k]);
    return out;
}

bool StudyRun::interrupted(const std::vector<const BatchEvaluation*>& outcomes)
{
    result.cancelled = cancelled() || std::find(outcomes.begin(), outcomes.end(), nullptr) != outcomes.end();
    return result.cancelled;
}

int StudyRun::excludedCount() const
{
    return static_cast<int>(std::count_if(result.candidates.begin(), result.candidates.end(),
                                          [](const Candidate& c) { return c.status == Candidate::Status::Excluded; }));
}

void StudyRun::reportProgress()
{
    if (m_observer)
        m_observer->progress(progress);
}

void StudyRun::reportCandidates()
{
    if (m_observer)
        m_observer->candidatesUpdated(result.candidates);
}

void StudyRun::reportBatch(size_t batch)
{
    if (m_observer)
        m_observer->batchFinished(static_cast<int>(batch), result.excludedAfterBatch[batch]);
}

} // namespace mpct
