#include "store/StudyRecord.h"

#include "design/StudyOptions.h"
#include "problem/ProblemReader.h"
#include "sim/ClosedLoop.h"

#include <cmath>
#include <set>
#include <string>

namespace mpct {

namespace {

/// Refusals that name the file, the table and the row.
class Checker {
public:
    Checker(const ProjectStore& store, long studyId) : m_path(store.path()), m_study(std::to_string(studyId)) {}

    [[noreturn]] void fail(const std::string& table, const std::string& row, const std::string& what) const
    {
        throw StoreError(m_path + ": table " + table + ", " + row + ": " + what + " (the file is damaged)");
    }
    void need(bool ok, const std::string& table, const std::string& row, const std::string& what) const
    {
        if (!ok)
            fail(table, row, what);
    }
    std::string studyRow(const std::string& rest = {}) const
    {
        return "study " + m_study + (rest.empty() ? "" : ", " + rest);
    }

private:
    std::string m_path, m_study;
};

std::string count(size_t n, const char* what) { return std::to_string(n) + " " + what; }

/// A stored t_settle: -1 (did not settle, or the window, which does not ask) or a time within the
/// longest certified loop `bound`; a settled long-run outcome (`settled`) has a time.
void checkSettleTime(const Checker& c, double t, bool settled, double bound, const char* table, const std::string& row)
{
    const bool time = t >= 0.0 && t <= bound * (1 + 1e-9);
    c.need(settled ? time : t == -1.0 || time, table, row,
           "t_settle " + std::to_string(t) + (settled ? " for a loop that settled" : "") + ": not -1 nor within [0, " +
               std::to_string(bound) + "]");
}

void checkVector(const Checker& c, const std::vector<double>& v, size_t expected, const char* table,
                 const std::string& row, const std::string& what, const std::string& dimension)
{
    c.need(v.size() == expected, table, row,
           what + " has " + std::to_string(v.size()) + " values, the problem has " + std::to_string(expected) + " " +
               dimension);
}

} // namespace

StudyRecord loadStudy(const ProjectStore& store, long studyId)
{
    const Checker c(store, studyId);
    StudyRecord r;
    r.study = store.study(studyId);
    r.stored = store.problem(r.study.problemId);
    const std::string problemRow = "id " + std::to_string(r.stored.id);
    c.need(ProjectStore::hashText(r.stored.text) == r.stored.hash, "problems", problemRow,
           "the text does not match its hash " + r.stored.hash + " (it was edited)");
    ReadResult rr = readProblem(r.stored.text, r.stored.file);
    if (!rr.problem)
        c.fail("problems", problemRow, "the stored problem does not validate: " + rr.errors.at(0).str());
    r.problem = std::move(*rr.problem);

    const StudyOptions& o = r.study.options;
    const std::string studyRow = "id " + std::to_string(studyId);
    c.need(o.eval.sim.T / r.problem.tau <= kMaxUpdates, "studies", studyRow,
           "T / tau = " + std::to_string(o.eval.sim.T / r.problem.tau) +
               " plant steps, more than a closed loop can hold");
    // What a study must be to run on its problem, as resume checks it: every reader refuses what
    // resume would (a problem edited with its hash cannot make list or an export believe it).
    try {
        checkStudyForProblem(r.problem, o);
    } catch (const std::invalid_argument& e) {
        c.fail("studies", studyRow, std::string("the study cannot run on its problem: ") + e.what());
    }

    r.batches = store.scenarios(studyId);
    c.need(r.batches.size() == static_cast<size_t>(o.nBatches), "scenarios", c.studyRow(),
           count(r.batches.size(), "batches") + " stored, the study's options say " + std::to_string(o.nBatches));
    for (size_t b = 0; b < r.batches.size(); ++b) {
        c.need(r.batches[b].size() == static_cast<size_t>(o.batchSize), "scenarios",
               c.studyRow("batch " + std::to_string(b)),
               count(r.batches[b].size(), "scenarios") + ", the study's options say " + std::to_string(o.batchSize));
        for (size_t i = 0; i < r.batches[b].size(); ++i) {
            Scenario& s = r.batches[b][i];
            // its signals' seed is its place in the study's stream, as drawBatches drew it
            s.seed = scenarioSeed(o.scenarioSeed, static_cast<int>(b) * o.batchSize + static_cast<int>(i));
            const std::string row = c.studyRow("batch " + std::to_string(b) + ", idx " + std::to_string(i));
            checkVector(c, s.x0, r.problem.x.size(), "scenarios", row, "x0", "states");
            checkVector(c, s.p, r.problem.p.size(), "scenarios", row, "p", "model parameters");
            checkVector(c, s.q, r.problem.q.size(), "scenarios", row, "q", "task parameters");
        }
    }

    r.candidates = store.candidates(studyId);
    const long long maxCandidates = o.maxCandidates(); // one per sigma; the front search can certify more
    const std::string most = std::to_string(maxCandidates);
    c.need(static_cast<long long>(r.candidates.size()) <= maxCandidates, "candidates", c.studyRow(),
           count(r.candidates.size(), "candidates") + " stored, the study can have at most " + most);
    const long scenarios = static_cast<long>(o.nBatches) * o.batchSize;
    std::set<int> seen;
    for (const Candidate& k : r.candidates) {
        const std::string row = c.studyRow("idx " + std::to_string(k.index));
        c.need(k.index >= 0 && k.index < maxCandidates && seen.insert(k.index).second, "candidates", row,
               "index out of range or repeated (the study can have at most " + most + " candidates)");
        for (int s : k.sigma)
            c.need(s != 0 && s >= -o.bounds.sigmaMax && s <= o.bounds.sigmaMax, "candidates", row,
                   "sigma " + std::to_string(s) + " is outside {-sigma_max..-1, 1..sigma_max}");
        c.need(k.scenariosPassed <= scenarios && k.batchesPassed <= o.nBatches, "candidates", row,
               "more scenarios or batches passed than the study has");
        c.need(k.exclusion.batch < o.nBatches && k.exclusion.scenario < o.batchSize, "candidates", row,
               "excluded in a batch or scenario the study does not have");
        c.need(o.sampleSolver || k.solver == o.eval.solverKind, "candidates", row,
               std::string("solver ") + toString(k.solver) + " in a study of " + toString(o.eval.solverKind));
    }

    r.excludedAfterBatch = store.excludedAfterBatch(studyId);
    c.need(r.excludedAfterBatch.size() <= static_cast<size_t>(o.nBatches), "exclusions", c.studyRow(),
           count(r.excludedAfterBatch.size(), "batches") + " recorded, the study has " + std::to_string(o.nBatches));
    for (size_t b = 0; b < r.excludedAfterBatch.size(); ++b)
        c.need(r.excludedAfterBatch[b] >= 0 && r.excludedAfterBatch[b] <= maxCandidates, "exclusions",
               c.studyRow("batch " + std::to_string(b)),
               std::to_string(r.excludedAfterBatch[b]) + " excluded of at most " + most + " candidates");
    return r;
}

EvaluationCache loadEvaluations(const ProjectStore& store, const StudyRecord& record)
{
    const Checker c(store, record.study.id);
    const StudyOptions& o = record.study.options;
    const double bound = longRunBound(record.problem);
    EvaluationCache cache;
    store.forEachEvaluation(record.study.id, [&](long seq, const EvalRequest& req, const BatchEvaluation& e) {
        const std::string row = c.studyRow("seq " + std::to_string(seq));
        c.need(req.batch >= 0 && req.batch < o.nBatches, "evaluations", row,
               "batch " + std::to_string(req.batch) + " of " + std::to_string(o.nBatches));
        c.need(!e.scenarios.empty() && e.scenarios.size() <= static_cast<size_t>(o.batchSize), "evaluations", row,
               count(e.scenarios.size(), "outcomes") + " for a batch of " + std::to_string(o.batchSize));
        c.need(o.sampleSolver || req.solver == o.eval.solverKind, "evaluations", row,
               std::string("solver ") + toString(req.solver) + " in a study of " + toString(o.eval.solverKind));
        for (const ScenarioOutcome& s : e.scenarios)
            checkSettleTime(c, s.tSettle, s.success() && o.eval.sim.horizon == Horizon::LongRun, bound, "evaluations",
                            row);
        cache.insert(req, e);
    });
    return cache;
}

std::vector<StoredTrajectory> loadTrajectories(const ProjectStore& store, const StudyRecord& record, int candidate)
{
    const Checker c(store, record.study.id);
    std::vector<StoredTrajectory> out = store.trajectories(record.study.id, candidate);
    const size_t nx = record.problem.x.size(), nu = record.problem.u.size();
    for (const StoredTrajectory& t : out) {
        const std::string row = c.studyRow("candidate " + std::to_string(candidate) + ", batch " +
                                           std::to_string(t.batch) + ", scenario " + std::to_string(t.scenario));
        const ClosedLoopResult& r = t.result;
        c.need(t.batch >= 0 && t.batch < record.study.options.nBatches && t.scenario >= 0 &&
                   t.scenario < record.study.options.batchSize,
               "trajectories", row, "a batch or scenario the study does not have");
        c.need(r.x.size() == r.t.size() && r.u.size() == r.t.size() && r.violation.size() == r.t.size(), "trajectories",
               row, "t, x, u and violation differ in length");
        c.need(r.Jol.size() == r.tSolver.size() && r.iterations.size() == r.tSolver.size() &&
                   r.status.size() == r.tSolver.size(),
               "trajectories", row, "t_solver, J_ol, iterations and status differ in length");
        c.need(r.tSolverMeasured.empty() || r.tSolverMeasured.size() == r.tSolver.size(), "trajectories", row,
               "t_solver_measured and t_solver differ in length");
        for (const auto& x : r.x)
            c.need(x.size() == nx, "trajectories", row,
                   "a state has " + std::to_string(x.size()) + " values, not " + std::to_string(nx));
        for (const auto& u : r.u)
            c.need(u.size() == nu, "trajectories", row,
                   "a control has " + std::to_string(u.size()) + " values, not " + std::to_string(nu));
        // the signals the loop met, per plant sample and per update, as wide as the problem says
        auto rows = [&](const std::vector<std::vector<double>>& v, size_t samples, size_t width, const char* what) {
            c.need(v.empty() || v.size() == samples, "trajectories", row,
                   std::string(what) + " has " + std::to_string(v.size()) + " rows, not " + std::to_string(samples));
            for (const auto& x : v)
                c.need(x.size() == width, "trajectories", row,
                       std::string(what) + " has a row of " + std::to_string(x.size()) + " values, not " +
                           std::to_string(width));
        };
        rows(r.d, r.t.size(), record.problem.d.size(), "d");
        rows(r.q, r.t.size(), record.problem.q.size(), "q");
        rows(r.xMeasured, r.tSolver.size(), nx, "x_measured");
        // the times and the budget a chart draws: within the loop, a budget that is one
        const double end = r.t.empty() ? 0.0 : r.t.back();
        c.need(r.tCertified >= 0.0 && r.tCertified <= end * (1 + 1e-9), "trajectories", row,
               "t_certified " + std::to_string(r.tCertified) + " outside the loop's [0, " + std::to_string(end) + "]");
        c.need(std::isfinite(r.budget) && r.budget > 0.0, "trajectories", row,
               "budget " + std::to_string(r.budget) + " is not a duration");
        checkSettleTime(c, r.tSettle, false, longRunBound(record.problem), "trajectories", row);
        for (size_t i = 1; i < r.t.size(); ++i)
            c.need(r.t[i] >= r.t[i - 1], "trajectories", row, "its times go back");
    }
    return out;
}

const StudyRecord& requireFinished(const ProjectStore& store, const StudyRecord& record, long sid)
{
    if (record.study.status != StudyStatus::Finished)
        throw StoreError(store.path() + ": study " + std::to_string(sid) + " is not finished (resume it first)");
    return record;
}

const Candidate& chooseCandidate(const StudyRecord& record, long sid, int candidate)
{
    if (candidate >= 0) {
        for (const auto& c : record.candidates)
            if (c.index == candidate)
                return c;
        throw StoreError("study " + std::to_string(sid) + " has no candidate " + std::to_string(candidate));
    }
    const auto adm = admissibleByCost(record.candidates);
    if (adm.empty())
        throw StoreError("study " + std::to_string(sid) + " has no admissible setting (choose one with --candidate K)");
    return *adm.front();
}

} // namespace mpct
