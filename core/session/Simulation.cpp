#include "session/Simulation.h"

#include "session/StudySession.h"

#include "base/Escape.h"
#include "ocp/Ocp.h"
#include "ocp/OcpModel.h"
#include "ocp/mpct_moves.h"
#include "sim/Signals.h"
#include "store/StudyRecord.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace mpct {

namespace {

std::vector<std::vector<double>> violationSeries(const std::shared_ptr<const OcpModel>& om, const DesignVector& pi,
                                                 const Scenario& sc, const ClosedLoopResult& r)
{
    const Model& m = om->model();
    const Problem& p = m.problem();
    const Ocp ocp(om, pi);
    std::vector<double> in(static_cast<size_t>(m.numInputs())), c(static_cast<size_t>(m.nc())),
        work(static_cast<size_t>(m.workSize()));
    std::vector<double> uPrev = p.firstUPrev();
    std::vector<std::vector<double>> out;
    std::vector<double> rates;
    const double* w = ocp.moveWeight().data();
    const double* limit = ocp.moveLimit().data();
    for (size_t i = 0; i < r.t.size(); ++i) {
        std::copy(r.x[i].begin(), r.x[i].end(), in.begin());
        std::copy(r.u[i].begin(), r.u[i].end(), in.begin() + m.nx());
        std::copy(sc.p.begin(), sc.p.end(), in.begin() + m.nx() + m.nu());
        const std::vector<double> d = r.d.empty() ? p.nominalD() : r.d[i];
        std::copy(d.begin(), d.end(), in.begin() + m.nx() + m.nu() + p.np());
        const std::vector<double>& q = r.q.empty() ? sc.q : r.q[i];
        std::copy(q.begin(), q.end(), in.begin() + m.nx() + m.nu() + m.np());
        if (m.nc())
            m.constraints().eval(in.data(), c.data(), work.data());
        std::vector<double> row;
        for (double v : c)
            row.push_back(std::isfinite(v) ? std::max(0.0, v) : v);
        if (ocp.hasMoves()) {
            if (i % static_cast<size_t>(pi.kappa) == 0 && i + 1 < r.t.size()) { // a move starts this period
                rates.clear();
                for (int j = 0; j < m.nu(); ++j) {
                    double v = 0;
                    int which;
                    mpct_move_measure(&r.u[i][static_cast<size_t>(j)], &uPrev[static_cast<size_t>(j)], 1, &w[j],
                                      &limit[j], &v, &which);
                    if (std::isfinite(limit[j]))
                        rates.push_back(v);
                }
                uPrev = r.u[i];
            }
            row.insert(row.end(), rates.begin(), rates.end());
        }
        out.push_back(row);
    }
    return out;
}

const Candidate& candidateOf(const StudyRecord& record, long studyId, int candidate)
{
    const auto it = std::find_if(record.candidates.begin(), record.candidates.end(),
                                 [&](const Candidate& k) { return k.index == candidate; });
    if (it == record.candidates.end())
        throw StoreError("study " + std::to_string(studyId) + " has no candidate " + std::to_string(candidate));
    return *it;
}

} // namespace

Simulation simulate(const SimulationRequest& q)
{
    const auto model = OcpModel::compile(q.problem, q.file, q.backend);
    Simulation s;
    s.loop = closedLoops(model, q.pi, q.solver, q.eval, {q.scenario}).front();
    s.violations = violationSeries(model, q.pi, q.scenario, s.loop);
    return s;
}

std::vector<ClosedLoopResult> simulateStoredCandidate(ProjectStore& store, long studyId, int candidate,
                                                      OcpBackend backend, const std::function<bool()>& cancelled)
{
    const StudyRecord record = loadStudyAsItStands(store, studyId);
    const Candidate c = candidateOf(record, studyId, candidate);
    const auto model = OcpModel::compile(record.problem, record.stored.file, backend);
    return storeClosedLoops(store, studyId, model, c, record.study.options.eval, record.batches.at(0), cancelled);
}

std::vector<StoredTrajectory> simulateLonger(const ProjectStore& store, long studyId,
                                             const std::vector<int>& candidates, int batch, int scenario,
                                             double duration, OcpBackend backend,
                                             const std::function<void(int, int)>& progress,
                                             const std::function<bool()>& cancelled)
{
    const StudyRecord record = loadStudyAsItStands(store, studyId);
    std::vector<Candidate> chosen;
    for (int idx : candidates)
        if (const Candidate& c = candidateOf(record, studyId, idx); c.status != Candidate::Status::Pending)
            chosen.push_back(c);
    if (batch < 0 || batch >= static_cast<int>(record.batches.size()) || scenario < 0 ||
        scenario >= static_cast<int>(record.batches[static_cast<size_t>(batch)].size()))
        throw StoreError("study " + std::to_string(studyId) + " has no scenario " + std::to_string(scenario) +
                         " in batch " + std::to_string(batch));
    const Scenario& sc = record.batches[static_cast<size_t>(batch)][static_cast<size_t>(scenario)];
    const auto model = OcpModel::compile(record.problem, record.stored.file, backend);
    EvalOptions eval = record.study.options.eval;
    eval.sim.duration = duration; // the certified part as the study ran it, then on for the charts
    std::vector<StoredTrajectory> loops;
    for (size_t i = 0; i < chosen.size() && !(cancelled && cancelled()); ++i) {
        const Candidate& c = chosen[i];
        for (ClosedLoopResult& r : closedLoops(model, c.pi, c.solver, eval, {sc}, cancelled))
            loops.push_back(StoredTrajectory{c.index, batch, scenario, std::move(r)});
        if (progress)
            progress(static_cast<int>(i + 1), static_cast<int>(chosen.size()));
    }
    return loops;
}

std::string signalsCsv(const Problem& p, const Scenario& sc, const SimOptions& opt, const ClosedLoopResult& r)
{
    std::ostringstream f;
    auto g17 = [](double v) {
        char b[40];
        std::snprintf(b, sizeof b, "%.17g", v); // as replay reads it back
        return std::string(b);
    };
    f << "t";
    for (const auto& n : p.d)
        f << "," << csvCell(n);
    for (const auto& n : p.q)
        f << "," << csvCell(n);
    for (const auto& n : p.x)
        f << "," << csvCell("noise " + n);
    f << "\n";
    const ScenarioSignals signals(p, sc, opt.scenarioSignals);
    std::vector<double> d(p.d.size()), noise(p.x.size());
    for (size_t i = 0; i < r.t.size(); ++i) {
        signals.disturbances(static_cast<long>(i), d.data());
        signals.noise(static_cast<long>(i), noise.data());
        f << g17(r.t[i]);
        for (double v : d)
            f << "," << g17(v);
        for (double v : r.q.empty() ? sc.q : r.q[i])
            f << "," << g17(v);
        for (double v : noise)
            f << "," << g17(v);
        f << "\n";
    }
    return f.str();
}

} // namespace mpct
