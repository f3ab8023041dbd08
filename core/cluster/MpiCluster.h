#pragma once
/// \file MpiCluster.h
/// A study on the ranks of an MPI job (mpirun, Slurm's srun). Rank 0 runs the study and is the
/// only writer of the project file; ranks 1..N-1 each compile the problem themselves and
/// evaluate requests. What they exchange are the worker protocol's lines (exec/Protocol.h), the
/// same as over WorkerPool's pipes, carried by Open MPI point-to-point messages: no transport of
/// our own. Requests are handed out as ranks free up, kInFlight per rank so that a rank never
/// waits for rank 0 between two requests; outcomes go to the study (and its project file) in the
/// order they arrive, which the study does not depend on.
///
/// Faults are MPI's: a rank that dies makes the launcher end the whole job; every outcome
/// received before is in the project file (one transaction each), so `resume` continues.

#include "design/Study.h"
#include "exec/WorkerPool.h"

#include <memory>
#include <string>
#include <vector>

namespace mpct {

/// The MPI library this binary was built with ("Open MPI v4.1.4, ..."), one line.
std::string mpiLibraryVersion();

/// What rank 0 measured while handing out requests: the inputs of the README's scaling model.
struct MpiTraffic {
    long requests = 0;
    double requestBytes = 0.0; ///< total, request lines sent
    double outcomeBytes = 0.0; ///< total, result lines received
    /// Rank 0's own time per request: encoding and sending it, receiving and decoding its outcome,
    /// and the study's handling of it (the project file's transaction included). Waiting for
    /// outcomes is not counted.
    double coordinatorSeconds = 0.0;
    /// Each round (one Executor::run: the requests the study can issue at once) with the
    /// evaluation wall time of each of its requests on its rank.
    std::vector<std::vector<double>> rounds;
};

class MpiCluster {
public:
    /// Requests handed to one evaluator rank before its first outcome comes back.
    static constexpr int kInFlight = 2;

    /// Joins the job (MPI_Init). `launcherRanks` is the rank count the launcher announced (the
    /// client reads it from the environment; 0: not known): when MPI counts otherwise, another
    /// library's MPI stand-ins answer and every rank would run the study, so it throws
    /// std::runtime_error, as when MPI cannot start.
    MpiCluster(int* argc, char*** argv, int launcherRanks);
    /// Rank 0: tells every evaluator rank that the job is over. Then MPI_Finalize.
    ~MpiCluster();
    MpiCluster(const MpiCluster&) = delete;
    MpiCluster& operator=(const MpiCluster&) = delete;

    int rank() const { return m_rank; }
    int size() const { return m_size; }

    /// Ranks > 0: evaluates what rank 0 sends (set-ups, requests) until rank 0 ends the job,
    /// with the evaluators `make` gives for each set-up. Returns the process's exit code.
    int serve(const RemoteEvaluatorFactory& make = RemoteEvaluator::fromSetup);

    /// Rank 0: an executor on ranks 1..size-1 for one study. Each rank compiles the set-up's
    /// problem; throws std::runtime_error once, with the first rank's reason, when any cannot.
    std::unique_ptr<Executor> executor(const WorkerSetup& setup);

    /// Rank 0: what its executors measured so far.
    const MpiTraffic& traffic() const { return m_traffic; }

private:
    int m_rank = 0;
    int m_size = 1;
    MpiTraffic m_traffic;
};

} // namespace mpct
