#include "sim/ClosedLoop.h"

#include "ocp/Rk4.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mpct {

std::string describeFailedCondition(bool failed, const std::string& failure, bool realTime, bool constraints,
                                    bool contraction)
{
    if (failed)
        return "failure: " + failure;
    if (!realTime)
        return "real-time";
    if (!constraints)
        return "constraints";
    if (!contraction)
        return "contraction";
    return {};
}

std::string ClosedLoopResult::failedCondition() const
{
    return describeFailedCondition(failed, failure, realTime, constraints, contraction);
}

namespace {
bool finite(const std::vector<double>& v)
{
    return std::all_of(v.begin(), v.end(), [](double d) { return std::isfinite(d); });
}
std::string at(double t)
{
    std::ostringstream os;
    os << " at t = " << t << " s";
    return os.str();
}
} // namespace

ClosedLoopResult simulate(std::shared_ptr<const OcpModel> model, const DesignVector& pi, const Scenario& sc,
                          const SimOptions& options, const Solver& solver, const Clock& clock,
                          const SolverOptions& solverOptions)
{
    const std::unique_ptr<SolverMemory> mem = solver.makeMemory();
    return simulate(std::move(model), pi, sc, options, solver, *mem, clock, solverOptions);
}

ClosedLoopResult simulate(std::shared_ptr<const OcpModel> model, const DesignVector& pi, const Scenario& sc,
                          const SimOptions& opt, const Solver& solver, SolverMemory& mem, const Clock& clock,
                          const SolverOptions& solverOptions)
{
    const Model& m = model->model();
    const Problem& prob = m.problem();
    const int nx = m.nx(), nu = m.nu(), nc = m.nc();
    const double tau = prob.tau;
    const double tauU = pi.tauU(tau);

    // A scenario or options that do not fit the model are a caller's error (a damaged project
    // file is refused before it gets here): refused, not read past their end.
    if (sc.x0.size() != static_cast<size_t>(nx) || sc.p.size() != static_cast<size_t>(m.np()) ||
        sc.q.size() != static_cast<size_t>(m.nq()))
        throw std::invalid_argument("simulate: the scenario has " + std::to_string(sc.x0.size()) + ", " +
                                    std::to_string(sc.p.size()) + " and " + std::to_string(sc.q.size()) +
                                    " values of x0, p and q; the model has " + std::to_string(nx) + ", " +
                                    std::to_string(m.np()) + " and " + std::to_string(m.nq()));
    if (!(opt.T / tauU <= kMaxUpdates))
        throw std::invalid_argument("simulate: T / tau_u = " + std::to_string(opt.T / tauU) + " updates, at most " +
                                    std::to_string(kMaxUpdates));

    ClosedLoopResult r;
    r.clock = clock.kind();
    r.m = std::max(1, static_cast<int>(std::lround(opt.T / tauU)));
    r.budget = opt.devAcc * tauU;

    SolverOptions so = solverOptions;
    so.maxIter = pi.max_iter;
    const bool abortOnBudget = opt.abortOnBudget || opt.stopAtFirstFailure;
    const bool stopOnRT = opt.stopOnRealTimeFailure || opt.stopAtFirstFailure;
    const bool stopOnCstr = opt.stopOnConstraintFailure || opt.stopAtFirstFailure;
    if (abortOnBudget)
        so.timeBudget = r.budget;
    Controller ctrl(model, pi, solver, mem, clock, so);
    const std::vector<double> pCtrl = opt.nominalModel ? prob.nominalP() : sc.p;

    std::vector<double> x = sc.x0;
    std::vector<double> in(static_cast<size_t>(m.numInputs()), 0.0), cval(static_cast<size_t>(nc)), lval(1),
        work(static_cast<size_t>(m.workSize()));
    Rk4Workspace rk(m);
    std::copy(sc.p.begin(), sc.p.end(), in.begin() + nx + nu);
    std::copy(sc.q.begin(), sc.q.end(), in.begin() + nx + nu + m.np());

    // Violation and stage cost of the plant at (x, u).
    auto measure = [&](const std::vector<double>& xs, const std::vector<double>& us, double& viol, double& l,
                       double& pen) {
        std::copy(xs.begin(), xs.end(), in.begin());
        std::copy(us.begin(), us.end(), in.begin() + nx);
        viol = 0.0;
        pen = 0.0;
        if (nc) {
            m.constraints().eval(in.data(), cval.data(), work.data());
            for (double c : cval) {
                viol = std::isfinite(c) ? std::max(viol, std::max(0.0, c)) : NAN; // NaN stays NaN: a failure
                if (!std::isfinite(viol))
                    break;
                pen += c > 0 ? c * c : 0.0;
            }
        }
        m.stageCost().eval(in.data(), lval.data(), work.data());
        l = lval[0];
    };

    const ThreadCpuClock cpuClock;
    double sumL = 0.0, sumPen = 0.0;
    int samples = 0;
    double t = 0.0;
    for (int k = 0; k < r.m; ++k) {
        if (!finite(x)) {
            r.failed = true;
            r.failure = "non-finite state" + at(t);
            break;
        }
        const double cpu0 = opt.measureCpu ? cpuClock.mark() : 0.0;
        Feedback fb = ctrl.feedback(x.data(), pCtrl.data(), sc.q.data());
        if (opt.measureCpu)
            r.tSolverMeasured.push_back(cpuClock.mark() - cpu0);
        r.tSolver.push_back(fb.solve.stats.clockSeconds);
        r.work.push_back(fb.solve.stats.work);
        r.Jol.push_back(fb.solve.cost);
        r.iterations.push_back(fb.solve.stats.work.iterations);
        r.status.push_back(fb.solve.status);
        const SolveWork& w = fb.solve.stats.work;
        r.evalSeconds += fb.solve.stats.evalSeconds;
        r.solverSeconds += fb.solve.stats.totalSeconds;
        r.evaluations += w.costEvaluations + w.gradientEvaluations + w.hessianEvaluations;
        if (fb.solve.stats.clockSeconds > r.budget)
            r.realTime = false;
        if (fb.solve.status == SolveStatus::EvaluationError || fb.solve.status == SolveStatus::Failed ||
            !std::isfinite(fb.solve.cost) || !finite(fb.u)) {
            r.failed = true;
            r.failure = (fb.solve.message.empty() ? std::string("solver failure") : fb.solve.message) + at(t);
            break;
        }
        for (int s = 0; s < pi.kappa; ++s) {
            double viol, l, pen;
            measure(x, fb.u, viol, l, pen);
            r.t.push_back(t);
            r.x.push_back(x);
            r.u.push_back(fb.u);
            r.violation.push_back(viol);
            sumL += l;
            sumPen += pen;
            ++samples;
            if (!std::isfinite(l) || !std::isfinite(viol)) {
                r.failed = true;
                r.failure =
                    std::string(std::isfinite(l) ? "non-finite constraint value" : "non-finite stage cost") + at(t);
                break;
            }
            rk4Step(m, x.data(), fb.u.data(), sc.p.data(), tau, rk);
            t += tau;
        }
        if (r.failed)
            break;
        r.cCstr = *std::max_element(r.violation.begin(), r.violation.end());
        if (r.cCstr > opt.cMax)
            r.constraints = false;
        if (((stopOnRT && !r.realTime) || (stopOnCstr && !r.constraints)) && k + 1 < r.m) {
            r.truncated = true;
            break;
        }
    }
    if (!r.failed && !r.truncated) {
        // Final plant sample (state reached after the last period, last control held).
        if (!finite(x)) {
            r.failed = true;
            r.failure = "non-finite state" + at(t);
        } else {
            double viol, l, pen;
            const std::vector<double> uLast =
                r.u.empty() ? std::vector<double>(static_cast<size_t>(nu), 0.0) : r.u.back();
            measure(x, uLast, viol, l, pen);
            r.t.push_back(t);
            r.x.push_back(x);
            r.u.push_back(uLast);
            r.violation.push_back(viol);
            if (!std::isfinite(viol)) {
                r.failed = true;
                r.failure = "non-finite constraint value" + at(t);
            }
        }
    }

    if (!r.violation.empty())
        r.cCstr = *std::max_element(r.violation.begin(), r.violation.end());
    r.constraints = r.cCstr <= opt.cMax;
    if (!r.tSolver.empty())
        r.cRT = *std::max_element(r.tSolver.begin(), r.tSolver.end()) / r.budget - 1.0;
    r.realTime = r.cRT <= 0.0;
    if (r.Jol.size() == static_cast<size_t>(r.m)) {
        r.contraction = r.Jol.back() <= opt.gamma * r.Jol.front();
        r.cGamma = r.Jol.front() > 0.0 ? r.Jol.back() / r.Jol.front() - opt.gamma : (r.contraction ? 0.0 : 1.0);
    } else {
        // The loop did not reach J_ol(m): contraction is not established.
        r.contraction = false;
        r.cGamma = (!r.Jol.empty() && r.Jol.front() > 0.0) ? r.Jol.back() / r.Jol.front() - opt.gamma : 0.0;
    }
    r.cost = samples ? sumL / samples : 0.0;
    r.penalty = samples ? sumPen / samples : 0.0;
    return r;
}

} // namespace mpct
