#include "design/Evaluation.h"

#include "ocp/OcpModel.h"
#include "solver/SolverRegistry.h"

#include <chrono>
#include <map>
#include <stdexcept>

namespace mpct {

bool stopsAfter(EvalMode mode, const ScenarioOutcome& o)
{
    return mode == EvalMode::RealTime ? !o.realTime || o.failed : !o.success();
}

ScenarioOutcome ScenarioOutcome::from(const ClosedLoopResult& r)
{
    ScenarioOutcome o;
    o.realTime = r.realTime;
    o.constraints = r.constraints;
    o.contraction = r.contraction;
    o.settles = r.settles;
    o.failed = r.failed;
    o.cRT = r.cRT;
    o.cGamma = r.cGamma;
    o.cCstr = r.cCstr;
    o.cost = r.cost;
    o.failure = r.failure;
    o.tSettle = r.tSettle;
    o.detail = r.detail;
    return o;
}

bool BatchEvaluation::allRealTime() const
{
    for (const auto& s : scenarios)
        if (stopsAfter(EvalMode::RealTime, s))
            return false;
    return !scenarios.empty();
}

int BatchEvaluation::firstFailure() const
{
    for (size_t i = 0; i < scenarios.size(); ++i)
        if (!scenarios[i].success())
            return static_cast<int>(i);
    return -1;
}

const DeviceProfile* EvalOptions::deviceFor(SolverKind solver) const
{
    for (const DeviceProfile& d : devices)
        if (d.solver == solver)
            return &d;
    return nullptr;
}

std::unique_ptr<Clock> EvalOptions::clockFor(SolverKind solver) const
{
    if (const DeviceProfile* d = deviceFor(solver))
        return makeClock(ClockKind::Model, d->costs, d->margin);
    return makeClock(clock, solver);
}

void EvalOptions::checkDevices(const std::string& modelHash) const
{
    for (size_t i = 0; i < devices.size(); ++i) {
        const DeviceProfile& d = devices[i];
        const std::string what = "device profile '" + d.name + "'";
        d.validate();
        if (clock != ClockKind::Model)
            throw std::invalid_argument(what + ": a device profile is a model clock; the clock must be 'model', not '" +
                                        toString(clock) + "'");
        for (size_t j = 0; j < i; ++j)
            if (devices[j].solver == d.solver)
                throw std::invalid_argument(what + ": a second profile for the solver " + toString(d.solver));
        if (!modelHash.empty() && d.modelHash != modelHash)
            throw std::invalid_argument(what + " was calibrated for another model (model hash " + d.modelHash +
                                        ", this problem's is " + modelHash +
                                        "): calibrate this problem (mpctuner calibrate)");
    }
}

std::vector<ClosedLoopResult> closedLoops(std::shared_ptr<const OcpModel> model, const DesignVector& pi,
                                          SolverKind solver, const EvalOptions& options,
                                          const std::vector<Scenario>& scenarios,
                                          const std::function<bool()>& cancelled)
{
    options.checkDevices(model->model().hash());
    const std::unique_ptr<Solver> s = makeSolver(solver);
    const std::unique_ptr<SolverMemory> mem = s->makeMemory();
    const std::unique_ptr<Clock> clock = options.clockFor(solver);
    std::vector<ClosedLoopResult> out;
    for (const Scenario& sc : scenarios) {
        if (cancelled && cancelled())
            break;
        SimOptions sim = options.sim;
        sim.measureCpu = clock->kind() == ClockKind::Model; // modelled times: show the measured ones too
        out.push_back(simulate(model, pi, sc, sim, *s, *mem, *clock, options.solver));
    }
    return out;
}

namespace {
/// A solver with its memory and its clock (the model clock charges per solver).
struct SolverSlot {
    std::unique_ptr<Solver> solver;
    std::unique_ptr<SolverMemory> memory;
    std::unique_ptr<Clock> clock;
};
} // namespace

namespace {
double steadySeconds()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
} // namespace

bool ClosedLoopTap::wants() const { return steadySeconds() >= m_next.load(std::memory_order_relaxed); }

void ClosedLoopTap::offer(const EvalRequest& request, int scenario, const ClosedLoopResult& result)
{
    double next = m_next.load(std::memory_order_relaxed);
    const double now = steadySeconds();
    // One thread wins the slot; the others go on at once.
    if (now < next || !m_next.compare_exchange_strong(next, now + m_interval))
        return;
    // Built whole outside the lock, then published: once a reader can see it, nobody writes it.
    auto sample = std::make_shared<Sample>(Sample{request, scenario, result, 0});
    std::lock_guard<std::mutex> lock(m_mutex);
    sample->serial = m_sample ? m_sample->serial + 1 : 1;
    m_sample = std::move(sample);
}

ClosedLoopTap::Snapshot ClosedLoopTap::newerThan(long seen) const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    if (!m_sample || m_sample->serial <= seen)
        return nullptr;
    return m_sample;
}

struct ClosedLoopEvaluator::Impl {
    std::shared_ptr<const OcpModel> model;
    std::vector<std::vector<Scenario>> batches;
    EvalOptions options;
    std::map<SolverKind, SolverSlot> solvers;
    ClosedLoopTap* tap = nullptr;
};

ClosedLoopEvaluator::ClosedLoopEvaluator(std::shared_ptr<const OcpModel> model,
                                         std::vector<std::vector<Scenario>> batches, EvalOptions options,
                                         ClosedLoopTap* tap)
    : m_impl(std::make_unique<Impl>())
{
    m_impl->tap = tap;
    options.checkDevices(model->model().hash());
    m_impl->model = std::move(model);
    m_impl->batches = std::move(batches);
    m_impl->options = options;
}

ClosedLoopEvaluator::~ClosedLoopEvaluator() = default;

BatchEvaluation ClosedLoopEvaluator::evaluate(const EvalRequest& req, const std::function<bool()>& cancelled)
{
    if (req.batch < 0 || req.batch >= static_cast<int>(m_impl->batches.size()))
        throw std::out_of_range("evaluate: no batch " + std::to_string(req.batch));
    SimOptions sim = m_impl->options.sim;
    sim.stopAtFirstFailure = false;
    sim.abortOnBudget = true;
    sim.stopOnRealTimeFailure = true;
    sim.stopOnConstraintFailure = req.mode == EvalMode::All;
    SolverSlot& slot = m_impl->solvers[req.solver];
    if (!slot.solver) {
        slot.solver = makeSolver(req.solver);
        slot.memory = slot.solver->makeMemory();
        slot.clock = m_impl->options.clockFor(req.solver);
    }
    BatchEvaluation out;
    WallClock wall;
    const double t0 = wall.mark();
    for (const Scenario& sc : m_impl->batches[static_cast<size_t>(req.batch)]) {
        if (cancelled && cancelled())
            throw EvaluationCancelled{};
        ClosedLoopResult r =
            simulate(m_impl->model, req.pi, sc, sim, *slot.solver, *slot.memory, *slot.clock, m_impl->options.solver);
        out.scenarios.push_back(ScenarioOutcome::from(r));
        out.solverSeconds += r.solverSeconds;
        if (m_impl->tap && m_impl->tap->wants())
            m_impl->tap->offer(req, static_cast<int>(out.scenarios.size()) - 1, r);
        const ScenarioOutcome& o = out.scenarios.back();
        if (stopsAfter(req.mode, o))
            break;
    }
    out.seconds = wall.elapsed(t0, {});
    return out;
}

} // namespace mpct
