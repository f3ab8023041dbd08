#pragma once
/// \file Executor.h
/// Who runs a round of evaluation requests: in this process (SerialExecutor, ThreadExecutor), in
/// worker processes (WorkerPool) or on a cluster (MpiCluster).

#include "design/Evaluation.h"

#include <functional>
#include <vector>

namespace mpct {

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

} // namespace mpct
