#pragma once
/// \file WorkerPool.h
/// Evaluations in worker processes: Ipopt (MUMPS) crashes when two threads of one process
/// solve, so parallelism comes from N copies of `mpctuner worker`, each with its own solver,
/// fed one request at a time over pipes (JSON lines, see Protocol.h). The same protocol is what
/// a cluster back end would carry.

#include "design/Study.h"
#include "exec/Protocol.h"

#include <memory>
#include <string>
#include <vector>

namespace mpct {

class WorkerPool final : public Executor {
public:
    /// Starts `jobs` workers running `workerExe worker` and sends them `setup`.
    /// Throws std::runtime_error if a worker cannot be started.
    WorkerPool(const std::string& workerExe, int jobs, const WorkerSetup& setup);
    ~WorkerPool() override;
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;

    void run(const std::vector<EvalRequest>& requests, const std::function<void(size_t, const BatchEvaluation&)>& done,
             const std::function<bool()>& cancelled) override;

    int size() const { return static_cast<int>(m_workers.size()); }
    int workers() const override { return size(); }

private:
    struct Worker {
        int pid = -1;
        int toChild = -1;
        int fromChild = -1;
        std::string buffer;
        long busyWith = -1; ///< request index being evaluated, -1 if idle
    };
    void stopAll();
    std::vector<Worker> m_workers;
};

/// The evaluating side of the protocol, whatever carries its lines (pipes, MPI): made from a
/// set-up line, it compiles the problem itself and answers each request line with a result line.
class RemoteEvaluator {
public:
    /// Null, with `error` saying why, when the set-up does not decode or its problem does not
    /// compile.
    static std::unique_ptr<RemoteEvaluator> fromSetup(const std::string& setupLine, std::string& error);
    /// The result line of a request line; an error line (naming the request when its id could
    /// be read) when it cannot be evaluated. No newline.
    std::string answer(const std::string& requestLine);

    /// Any evaluator behind the protocol (fromSetup's closed loops; a benchmark's canned outcomes).
    explicit RemoteEvaluator(std::unique_ptr<Evaluator> e) : m_eval(std::move(e)) {}

private:
    std::unique_ptr<Evaluator> m_eval;
};

/// Makes the evaluator of a set-up line, or null with the reason (RemoteEvaluator::fromSetup).
using RemoteEvaluatorFactory = std::function<std::unique_ptr<RemoteEvaluator>(const std::string&, std::string&)>;

/// The worker side: reads the set-up line, then answers request lines until end of input.
/// Returns the process exit code.
int runWorker(std::FILE* in, std::FILE* out);

} // namespace mpct
