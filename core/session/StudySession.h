#pragma once
/// \file StudySession.h
/// One study from its problem text to its stored results: creates (or resumes) it in a project
/// file, runs the design algorithm with the chosen executor, writes every evaluation as it
/// finishes and the candidates, exclusion sequence and trajectories at the end. The command
/// line and the workbench both drive studies through this class.

#include "codec/Codec.h"
#include "design/Study.h"
#include "ocp/OcpModel.h"
#include "store/ProjectStore.h"
#include "store/StudyRecord.h"

#include <functional>
#include <memory>
#include <string>

namespace mpct {

/// Makes the executor of a study elsewhere (an MPI job's other ranks) from what a worker needs.
using RemoteExecutors = std::function<std::unique_ptr<Executor>(const WorkerSetup&)>;

struct SessionOptions {
    int jobs = 1;          ///< > 1: worker processes
    std::string workerExe; ///< the mpctuner binary (for jobs > 1)
    /// Admissible settings whose closed loops are re-run with full trajectories on A0's
    /// scenarios and stored for the charts (best first).
    int trajectoriesFor = 10;
    /// Offered every closed loop the study simulates in this process (a live view); the
    /// worker processes of an Ipopt study with jobs > 1 offer none.
    ClosedLoopTap* tap = nullptr;
    /// Set: evaluations go to the executor it makes (`jobs` and `tap` are not used).
    RemoteExecutors remote;
};

/// Full closed loops of candidate `c` on `scenarios` (A0's), stored in `store` as study
/// `studyId`'s trajectories for the charts. Stops between two closed loops when `cancelled`
/// says so; returns the closed loops run (all stored).
std::vector<ClosedLoopResult> storeClosedLoops(ProjectStore& store, long studyId, std::shared_ptr<const OcpModel> model,
                                               const Candidate& c, const EvalOptions& options,
                                               const std::vector<Scenario>& scenarios,
                                               const std::function<bool()>& cancelled = {});

/// Where the study of `record` stands by its stored evaluations `cache` alone: the algorithm
/// replayed over them up to the first evaluation it lacks; nothing is run, compiled or written.
/// For a study that did not finish (result.cancelled), what `resume` continues from: phase 1's
/// outcomes, the survivors' partial costs, the exclusions and the batches done; for a finished
/// one, its result again.
StudyResult storedProgress(const StudyRecord& record, EvaluationCache cache);

/// Study `studyId` of `store`, checked (loadStudy). One that did not finish has no candidates
/// stored yet (they are written at the end): they are as its stored evaluations leave them
/// (storedProgress), which is what a view of it shows.
StudyRecord loadStudyAsItStands(const ProjectStore& store, long studyId);

class StudySession {
public:
    /// A new study of `problemText` in `store` (store may be null: nothing is recorded), its
    /// sweeps run by `backend` (in worker processes and ranks too).
    static std::unique_ptr<StudySession> create(ProjectStore* store, const std::string& problemText,
                                                const std::string& problemFile, const StudyOptions& options,
                                                OcpBackend backend = OcpBackend::Native);
    /// A new study of `store` that certifies candidate `candidate` (< 0: the best admissible) of
    /// finished study `studyId` again with `solver` (StudyOptions::recertified): the same problem,
    /// scenarios and conditions; `devices` replace the stored profiles of their solvers. Throws
    /// naming what is missing (the study, the candidate, a profile for `solver` when the study
    /// modelled its device).
    static std::unique_ptr<StudySession> recertify(ProjectStore& store, long studyId, int candidate, SolverKind solver,
                                                   const std::vector<DeviceProfile>& devices = {},
                                                   OcpBackend backend = OcpBackend::Native);
    /// Continues study `studyId` of `store` with its stored options, scenarios and evaluations.
    static std::unique_ptr<StudySession> resume(ProjectStore& store, long studyId,
                                                OcpBackend backend = OcpBackend::Native);

    /// Hands the session the connection it was made with (create, recertify or resume on
    /// `*store`), so that a job thread writes through a connection of its own while the views
    /// read through theirs (WAL). Throws std::invalid_argument for another store.
    void ownStore(std::unique_ptr<ProjectStore> store);

    /// Runs (or finishes) the study. `observer` may be null.
    StudyResult run(const SessionOptions& options, StudyObserver* observer);

    long studyId() const { return m_studyId; }
    const Problem& problem() const { return m_problem; }
    const StudyOptions& options() const { return m_options; }
    /// Evaluations already known when the session started (resumed work).
    int storedEvaluations() const { return m_storedEvaluations; }

private:
    StudySession() = default;
    /// What a worker process or rank needs to evaluate this study's requests.
    WorkerSetup workerSetup() const
    {
        return WorkerSetup{m_text, m_file, m_batches, m_options.eval, m_model->backend()};
    }
    ProjectStore* m_store = nullptr;
    std::unique_ptr<ProjectStore> m_ownedStore; ///< m_store, when the session owns its connection
    long m_studyId = 0;
    std::string m_text, m_file;
    Problem m_problem;
    std::shared_ptr<const OcpModel> m_model;
    StudyOptions m_options;
    std::vector<std::vector<Scenario>> m_batches;
    EvaluationCache m_cache;
    int m_storedEvaluations = 0;
};

} // namespace mpct
