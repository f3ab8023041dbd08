#include "session/StudySession.h"

#include "exec/ThreadExecutor.h"
#include "exec/WorkerPool.h"
#include "ocp/OcpModel.h"
#include "problem/ProblemReader.h"
#include "solver/SolverRegistry.h"
#include "store/EvaluationWriter.h"
#include "store/StudyRecord.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace mpct {

namespace {

Problem parseOrThrow(const std::string& text, const std::string& file)
{
    ReadResult r = readProblem(text, file);
    if (!r.problem)
        throw std::invalid_argument(joinDiagnostics(r.errors));
    return *r.problem;
}

/// Forwards to the user's observer and records into the project file.
class Recorder final : public StudyObserver {
public:
    Recorder(ProjectStore* store, long study, StudyObserver* user)
        : m_store(store), m_study(study), m_user(user),
          m_writer(store ? std::make_unique<EvaluationWriter>(*store, study) : nullptr),
          m_t0(std::chrono::steady_clock::now())
    {
    }
    void progress(const StudyProgress& p) override
    {
        if (m_user)
            m_user->progress(p);
    }
    void evaluated(const EvalRequest& r, const BatchEvaluation& e) override
    {
        if (m_writer)
            m_writer->add(r, e);
        if (m_user)
            m_user->evaluated(r, e);
    }
    void batchFinished(int batch, int excluded) override
    {
        if (m_store) {
            flush();
            m_store->setExcludedAfterBatch(m_study, batch, excluded);
            m_store->addStudySeconds(m_study, unrecordedSeconds());
        }
        if (m_user)
            m_user->batchFinished(batch, excluded);
    }
    void candidatesUpdated(const std::vector<Candidate>& c) override
    {
        flush(); // a round is over: readers of the file see all of it
        if (m_store)
            m_store->addStudySeconds(m_study, unrecordedSeconds());
        if (m_user)
            m_user->candidatesUpdated(c);
    }
    bool cancelRequested() override { return m_user && m_user->cancelRequested(); }
    /// The session's work time (paused time left out) not yet added to the study's record.
    double unrecordedSeconds()
    {
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_t0).count();
        const double worked = std::max(0.0, elapsed - (m_user ? m_user->pausedSeconds() : 0.0));
        const double add = std::max(0.0, worked - m_recorded);
        m_recorded += add;
        return add;
    }
    /// Every evaluation so far committed (before the session's own writes).
    void flush()
    {
        if (m_writer)
            m_writer->flush();
    }

private:
    ProjectStore* m_store;
    long m_study;
    StudyObserver* m_user;
    std::unique_ptr<EvaluationWriter> m_writer;
    std::chrono::steady_clock::time_point m_t0;
    double m_recorded = 0.0; ///< work seconds already added to the study's record
};

} // namespace

std::vector<ClosedLoopResult> storeClosedLoops(ProjectStore& store, long studyId, std::shared_ptr<const OcpModel> model,
                                               const Candidate& c, const EvalOptions& options,
                                               const std::vector<Scenario>& scenarios,
                                               const std::function<bool()>& cancelled)
{
    const auto loops = closedLoops(std::move(model), c.pi, c.solver, options, scenarios, cancelled);
    for (size_t i = 0; i < loops.size(); ++i)
        store.saveTrajectory(studyId, StoredTrajectory{c.index, 0, static_cast<int>(i), loops[i]});
    return loops;
}

std::unique_ptr<StudySession> StudySession::create(ProjectStore* store, const std::string& text,
                                                   const std::string& file, const StudyOptions& options,
                                                   OcpBackend backend)
{
    options.validate();
    std::unique_ptr<StudySession> s(new StudySession());
    s->m_store = store;
    s->m_text = text;
    s->m_file = file;
    s->m_problem = parseOrThrow(text, file);
    checkStudyForProblem(s->m_problem, options);
    s->m_model = OcpModel::compile(s->m_problem, file, backend);
    options.eval.checkDevices(s->m_model->model().hash()); // before anything is stored
    s->m_options = options;
    s->m_batches = drawBatches(s->m_problem, options);
    if (store) {
        const long pid = store->addProblem(text, file, s->m_problem.name);
        s->m_studyId = store->addStudy(pid, options, s->m_batches);
    }
    return s;
}

std::unique_ptr<StudySession> StudySession::resume(ProjectStore& store, long studyId, OcpBackend backend)
{
    // Everything is read and checked before anything is written: a damaged file is refused as
    // it is.
    StudyRecord record = loadStudy(store, studyId);
    EvaluationCache cache = loadEvaluations(store, record);
    std::unique_ptr<StudySession> s(new StudySession());
    s->m_store = &store;
    s->m_studyId = studyId;
    s->m_text = record.stored.text;
    s->m_file = record.stored.file;
    s->m_problem = std::move(record.problem);
    s->m_model = OcpModel::compile(s->m_problem, s->m_file, backend);
    s->m_options = record.study.options;
    s->m_options.eval.checkDevices(s->m_model->model().hash());
    s->m_batches = std::move(record.batches);
    s->m_cache = std::move(cache);
    s->m_storedEvaluations = static_cast<int>(s->m_cache.size());
    return s;
}

std::unique_ptr<StudySession> StudySession::recertify(ProjectStore& store, long studyId, int candidate,
                                                      SolverKind solver, const std::vector<DeviceProfile>& devices,
                                                      OcpBackend backend)
{
    const StudyRecord record = loadStudy(store, studyId);
    requireFinished(store, record, studyId);
    const Candidate& c = chooseCandidate(record, studyId, candidate);
    StudyOptions o = record.study.options;
    o.eval.solverKind = solver;
    o.sampleSolver = false;
    o.recertified = {c};
    // The certificate still accounts for the source study's selection: its N_trials, which for a
    // front study counts every setting that entered phase 2 (no sigma are drawn here).
    o.nTrials = certificateTrials(record.study.options, record.candidates);
    for (const DeviceProfile& d : devices) {
        std::erase_if(o.eval.devices, [&](const DeviceProfile& s) { return s.solver == d.solver; });
        o.eval.devices.push_back(d);
    }
    return create(&store, record.stored.text, record.stored.file, o, backend);
}

namespace {
/// Runs nothing: every request the cache cannot answer stays unanswered, which ends the replay
/// where the stored evaluations end.
class StoredOnly final : public Executor {
public:
    void run(const std::vector<EvalRequest>&, const std::function<void(size_t, const BatchEvaluation&)>&,
             const std::function<bool()>&) override
    {
    }
};
} // namespace

StudyResult storedProgress(const StudyRecord& record, EvaluationCache cache)
{
    StoredOnly none;
    return runStudy(record.study.options, sampleCandidates(record.study.options), none, cache, nullptr);
}

StudyRecord loadStudyAsItStands(const ProjectStore& store, long studyId)
{
    StudyRecord record = loadStudy(store, studyId);
    if (record.study.status != StudyStatus::Finished && record.candidates.empty())
        record.candidates = storedProgress(record, loadEvaluations(store, record)).candidates;
    return record;
}

void StudySession::ownStore(std::unique_ptr<ProjectStore> store)
{
    if (!store || store.get() != m_store)
        throw std::invalid_argument("StudySession::ownStore: not the store the session records into");
    m_ownedStore = std::move(store);
}

StudyResult StudySession::run(const SessionOptions& so, StudyObserver* observer)
{
    const auto sigmas = sampleCandidates(m_options);
    Recorder rec(m_store, m_studyId, observer);
    StudyResult res;
    if (so.remote) {
        const auto remote = so.remote(workerSetup());
        res = runStudy(m_options, sigmas, *remote, m_cache, &rec);
    } else if (so.jobs <= 1) {
        ClosedLoopEvaluator eval(m_model, m_batches, m_options.eval, so.tap);
        SerialExecutor ex(eval);
        res = runStudy(m_options, sigmas, ex, m_cache, &rec);
    } else if (solverInfo(m_options.eval.solverKind).threadSafe && !m_options.sampleSolver) {
        // Thread-safe solver: threads of this process, no start-up or protocol cost.
        ThreadExecutor threads(
            so.jobs, [&] { return std::make_unique<ClosedLoopEvaluator>(m_model, m_batches, m_options.eval, so.tap); });
        res = runStudy(m_options, sigmas, threads, m_cache, &rec);
    } else {
        WorkerPool pool(so.workerExe, so.jobs, workerSetup());
        res = runStudy(m_options, sigmas, pool, m_cache, &rec);
    }
    rec.flush();
    if (!m_store)
        return res;
    if (res.cancelled) {
        m_store->setStudyStatus(m_studyId, StudyStatus::Interrupted, rec.unrecordedSeconds());
        return res;
    }
    m_store->saveCandidates(m_studyId, res.candidates);
    for (size_t b = 0; b < res.excludedAfterBatch.size(); ++b)
        m_store->setExcludedAfterBatch(m_studyId, static_cast<int>(b), res.excludedAfterBatch[b]);
    // Full closed loops of the best admissible settings on A0, for the workbench's charts.
    const auto best = admissibleByCost(res.candidates);
    for (size_t k = 0; k < best.size() && static_cast<int>(k) < so.trajectoriesFor; ++k)
        storeClosedLoops(*m_store, m_studyId, m_model, *best[k], m_options.eval, m_batches[0],
                         [observer] { return observer && observer->cancelRequested(); });
    m_store->setStudyStatus(m_studyId, StudyStatus::Finished, rec.unrecordedSeconds());
    return res;
}

} // namespace mpct
