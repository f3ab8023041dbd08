#include "design/Evaluation.h"

#include "solver/SolverRegistry.h"

#include <map>
#include <stdexcept>

namespace mpct {

std::string ScenarioOutcome::failedCondition() const
{
    return describeFailedCondition(failed, failure, realTime, constraints, contraction);
}

ScenarioOutcome ScenarioOutcome::from(const ClosedLoopResult& r)
{
    ScenarioOutcome o;
    o.realTime = r.realTime;
    o.constraints = r.constraints;
    o.contraction = r.contraction;
    o.failed = r.failed;
    o.cRT = r.cRT;
    o.cGamma = r.cGamma;
    o.cCstr = r.cCstr;
    o.cost = r.cost;
    o.failure = r.failure;
    return o;
}

bool BatchEvaluation::allRealTime() const
{
    for (const auto& s : scenarios)
        if (!s.realTime || s.failed)
            return false;
    return !scenarios.empty();
}

bool BatchEvaluation::allSuccess() const
{
    for (const auto& s : scenarios)
        if (!s.success())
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

std::vector<ClosedLoopResult> closedLoops(std::shared_ptr<const OcpModel> model, const DesignVector& pi,
                                          SolverKind solver, const EvalOptions& options,
                                          const std::vector<Scenario>& scenarios,
                                          const std::function<bool()>& cancelled)
{
    const std::unique_ptr<Solver> s = makeSolver(solver);
    const std::unique_ptr<SolverMemory> mem = s->makeMemory();
    const std::unique_ptr<Clock> clock = makeClock(options.clock, solver);
    std::vector<ClosedLoopResult> out;
    for (const Scenario& sc : scenarios) {
        if (cancelled && cancelled())
            break;
        out.push_back(simulate(model, pi, sc, options.sim, *s, *mem, *clock, options.solver));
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

struct ClosedLoopEvaluator::Impl {
    std::shared_ptr<const OcpModel> model;
    std::vector<std::vector<Scenario>> batches;
    EvalOptions options;
    std::map<SolverKind, SolverSlot> solvers;
};

ClosedLoopEvaluator::ClosedLoopEvaluator(std::shared_ptr<const OcpModel> model,
                                         std::vector<std::vector<Scenario>> batches, EvalOptions options)
    : m_impl(std::make_unique<Impl>())
{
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
        slot.clock = makeClock(m_impl->options.clock, req.solver);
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
        const ScenarioOutcome& o = out.scenarios.back();
        if (req.mode == EvalMode::RealTime ? (!o.realTime || o.failed) : !o.success())
            break;
    }
    out.seconds = wall.elapsed(t0, {});
    return out;
}

} // namespace mpct
