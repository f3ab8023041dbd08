#pragma once
/// \file ThreadExecutor.h
/// Evaluations on N threads of this process, one evaluator (and solver) per thread. Only for
/// thread-safe solvers (the fast solver); Ipopt goes through WorkerPool. Results are handed to
/// `done` on the calling thread, so observers (the project file) need no locking.

#include "design/Study.h"

#include <memory>
#include <vector>

namespace mpct {

class ThreadExecutor final : public Executor {
public:
    /// One evaluator per thread, made by `make` on the calling thread.
    ThreadExecutor(int threads, const std::function<std::unique_ptr<Evaluator>()>& make);
    void run(const std::vector<EvalRequest>& requests, const std::function<void(size_t, const BatchEvaluation&)>& done,
             const std::function<bool()>& cancelled) override;
    int workers() const override { return static_cast<int>(m_evaluators.size()); }

private:
    std::vector<std::unique_ptr<Evaluator>> m_evaluators;
};

} // namespace mpct
