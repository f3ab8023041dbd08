#include "sim/ClosedLoop.h"

#include "ocp/mpct_moves.h"

#include "ocp/Rk4.h"
#include "problem/NonFinite.h"
#include "sim/Settle.h"
#include "sim/Signals.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace mpct {

namespace {
bool finite(const std::vector<double>& v)
{
    return std::all_of(v.begin(), v.end(), [](double d) { return std::isfinite(d); });
}
std::string at(double t, const Problem& problem)
{
    std::ostringstream os;
    os << " at t = " << t << problem.unitSuffix();
    return os.str();
}
/// The latest time a step (a set-point's or a disturbance's) can come: 0 without.
double lastStepBound(const Problem& problem)
{
    auto highest = [](const Distribution& d) { return d.kind == Distribution::Kind::Uniform ? d.b : d.a; };
    double t = problem.steps.count * highest(problem.steps.at);
    for (const Disturbance& d : problem.disturbances)
        if (d.kind == Disturbance::Kind::Step)
            t = std::max(t, highest(d.at));
    return t;
}
/// The paper's m = round(T / tau_u), at least one update.
int windowUpdates(double T, double tauU) { return std::max(1, static_cast<int>(std::lround(T / tauU))); }
} // namespace

namespace {
std::string num(double v) { return shortNumber(v); }

} // namespace

double longRunBound(const Problem& problem) { return lastStepBound(problem) + problem.settleTMax(); }

void checkHorizon(const Problem& problem, const SimOptions& opt)
{
    if (opt.horizon != Horizon::LongRun) {
        if (opt.scenarioSignals && problem.steps.count > 0)
            throw std::invalid_argument("the problem's set-points step ([scenario.q_steps]): the loop must settle "
                                        "after each step, which only the long run asks (--horizon long-run)");
        return;
    }
    const double dwell = problem.settle.dwell.value_or(opt.T);
    if (!(dwell <= problem.settleTMax()))
        throw std::invalid_argument("the loop could never settle: its dwell (" + num(dwell) + problem.unitSuffix() +
                                    (problem.settle.dwell ? "" : ", the window T by default") +
                                    ") is longer than T_max (" + num(problem.settleTMax()) + problem.unitSuffix() +
                                    "); set [settle] dwell or T_max, or a shorter --T");
}

namespace {

/// One closed loop in progress: the plant, the controller and what the verdicts need.
class Run {
public:
    Run(std::shared_ptr<const OcpModel> model, const DesignVector& pi, const Scenario& sc, const SimOptions& opt,
        const Solver& solver, SolverMemory& mem, const Clock& clock, const SolverOptions& so)
        : m_m(model->model()), m_prob(m_m.problem()), m_pi(pi), m_sc(sc), m_opt(opt),
          m_ctrl(model, pi, solver, mem, clock, so, opt.delay), m_delayed(opt.delay != Delay::None),
          m_signals(m_prob, sc, opt.scenarioSignals), m_pCtrl(parameters(opt.nominalModel ? m_prob.nominalP() : sc.p)),
          m_pPlant(parameters(sc.p)), m_q(sc.q), m_x(sc.x0), m_xMeasured(sc.x0), m_noise(sc.x0.size()),
          m_in(static_cast<size_t>(m_m.numInputs()), 0.0), m_cval(static_cast<size_t>(m_m.nc())), m_lval(1),
          m_work(static_cast<size_t>(m_m.workSize())), m_rk(m_m)
    {
        const int nx = m_m.nx(), nu = m_m.nu();
        std::copy(m_pPlant.begin(), m_pPlant.end(), m_in.begin() + nx + nu);
        std::copy(sc.q.begin(), sc.q.end(), m_in.begin() + nx + nu + m_m.np());
        loadDisturbances();
    }

    /// True when a set-point step is due at this instant (steps apply at updating instants).
    bool stepDue() const
    {
        const auto& steps = m_signals.steps();
        return m_nextStep < steps.size() && steps[m_nextStep].sample <= m_sample;
    }
    /// Applies the step that is due: q from here on, for the controller and the stage cost. True
    /// for a set-point step, false for a disturbance's (the plant meets it from its own sample).
    bool applyStep()
    {
        const ScenarioSignals::Step& s = m_signals.steps()[m_nextStep++];
        m_q = s.q;
        std::copy(m_q.begin(), m_q.end(), m_in.begin() + m_m.nx() + m_m.nu() + m_m.np());
        return s.setpoint;
    }
    const std::vector<double>& q() const { return m_q; }
    /// True while set-point steps are to come.
    bool stepsLeft() const { return m_nextStep < m_signals.steps().size(); }
    long sample() const { return m_sample; }

    enum class Step { Ok, Failed, Stop };

    /// Update k: solve at the current state, then kappa plant steps under the control that applies
    /// in this period: the solve's, or with a delay the one committed at the last instant. `certify`: the step counts
    /// for the verdicts (not when the loop only goes on for its trajectories).
    Step update(int k, ClosedLoopResult& r, SettleMonitor* monitor, bool certify)
    {
        // Past the certified part a failure only ends the trajectory.
        // "<why> at t = ...", then what the document's expressions say of it
        auto fail = [&](const std::string& why, const std::string& explained = {}) {
            if (certify) {
                r.failed = true;
                r.failure = why + at(m_t, m_prob) + explained;
            }
            return Step::Failed;
        };
        if (!finite(m_x))
            return fail("non-finite state");
        // One solve per instant, whatever the verdict: when the certified part ended at this
        // instant's solve (a failed window), the loop goes on with that solve's control, as the
        // deployed controller does.
        Feedback fb;
        if (m_pending) {
            fb = std::move(*m_pending);
            m_pending.reset();
        } else {
            if (m_delayed)
                m_uNow = m_ctrl.committed(); // applied while this solve runs
            if (m_signals.noisy()) {
                m_signals.noise(m_sample, m_noise.data());
                for (size_t i = 0; i < m_x.size(); ++i) // a noise of 0 leaves the state as it is (-0 stays -0)
                    m_xMeasured[i] = m_noise[i] != 0.0 ? m_x[i] + m_noise[i] : m_x[i];
                r.xMeasured.push_back(m_xMeasured);
            }
            fb = solve(r, certify);
            if (fb.solve.status == SolveStatus::EvaluationError || fb.solve.status == SolveStatus::Failed ||
                !std::isfinite(fb.solve.cost) || !finite(fb.u))
                return fail(fb.solve.message.empty() ? std::string("solver failure") : fb.solve.message,
                            explain(m_ctrl.committed()));
            // The window ending here fails already: the loop has failed, its certified part ends here.
            if (certify && monitor && !monitor->cost(k, fb.solve.cost)) {
                m_pending = std::move(fb);
                return Step::Stop;
            }
        }
        if (!m_delayed)
            m_uNow = fb.u;
        // The move applied now: its cost is added to l over the period it starts (as the OCP
        // weighs it, tau_u w du^2), its rate-limit violation to each of the period's plant
        // steps (method.md §5).
        double moveCost = 0.0, moveViol = 0.0;
        int moveWhich = -1;
        const Ocp& ocp = m_ctrl.ocp();
        if (ocp.hasMoves()) {
            moveCost = mpct_move_measure(m_uNow.data(), m_uApplied.data(), m_m.nu(), ocp.moveWeight().data(),
                                         ocp.moveLimit().data(), &moveViol, &moveWhich);
            m_uApplied = m_uNow;
        }
        const size_t first = r.violation.size();
        for (int s = 0; s < m_pi.kappa; ++s) {
            double viol, l, pen;
            int which = measure(m_x, m_uNow, viol, l, pen);
            if (ocp.hasMoves()) {
                l += moveCost;
                pen += moveViol * moveViol;
                if (moveViol > viol)
                    which = m_m.nc() + moveWhich;
                viol = std::max(viol, moveViol);
            }
            record(r, viol);
            if (certify && viol > m_worst.value) // where the largest violation is: named if it fails the loop
                m_worst = {viol, which, m_t};
            if (certify) {
                m_certifiedFrom = r.violation.size();
                m_sumL += l;
                m_sumPen += pen;
                ++m_samples;
                if (monitor) {
                    m_recentL.push_back(l);
                    if (m_recentL.size() > static_cast<size_t>(monitor->rule().dwellSteps))
                        m_recentL.pop_front();
                }
            }
            if (!std::isfinite(l) || !std::isfinite(viol))
                return fail(std::isfinite(l) ? "non-finite constraint value" : "non-finite stage cost",
                            explain(m_uNow));
            rk4Step(m_m, m_x.data(), m_uNow.data(), m_pPlant.data(), m_prob.tau, m_rk);
            ++m_sample;
            m_t = static_cast<double>(m_sample) * m_prob.tau; // counted, not summed: no rounding builds up
            loadDisturbances();
            if (certify && monitor)
                monitor->sample(m_x.data());
        }
        ++m_periods;
        if (certify) {
            r.cCstr = std::max(r.cCstr, *std::max_element(r.violation.begin() + first, r.violation.end()));
            if (r.cCstr > m_opt.cMax)
                r.constraints = false;
        }
        return Step::Ok;
    }

    /// The solve at the current state, its statistics recorded in `r`.
    Feedback solve(ClosedLoopResult& r, bool certify)
    {
        const double cpu0 = m_opt.measureCpu ? m_cpuClock.mark() : 0.0;
        Feedback fb = m_ctrl.feedback(m_signals.noisy() ? m_xMeasured.data() : m_x.data(), m_pCtrl.data(), m_q.data());
        if (m_opt.measureCpu)
            r.tSolverMeasured.push_back(m_cpuClock.mark() - cpu0);
        r.tSolver.push_back(fb.solve.stats.clockSeconds);
        r.work.push_back(fb.solve.stats.work);
        r.Jol.push_back(fb.solve.cost);
        r.iterations.push_back(fb.solve.stats.work.iterations);
        r.status.push_back(fb.solve.status);
        const SolveWork& w = fb.solve.stats.work;
        r.evalSeconds += fb.solve.stats.evalSeconds;
        r.solverSeconds += fb.solve.stats.totalSeconds;
        r.evaluations += w.costEvaluations + w.gradientEvaluations + w.hessianEvaluations;
        if (certify && fb.solve.stats.clockSeconds > r.budget)
            r.realTime = false;
        return fb;
    }

    /// The plant sample at the end (the state reached, the last control held).
    void finalSample(ClosedLoopResult& r, bool certify)
    {
        if (!finite(m_x)) {
            if (certify) {
                r.failed = true;
                r.failure = "non-finite state" + at(m_t, m_prob);
            }
            return;
        }
        double viol, l, pen;
        const std::vector<double> uLast =
            r.u.empty() ? std::vector<double>(static_cast<size_t>(m_m.nu()), 0.0) : r.u.back();
        if (m_uNow.empty())
            m_uNow = uLast;
        measure(m_x, m_uNow, viol, l, pen);
        record(r, viol);
        if (certify && !std::isfinite(viol)) {
            r.failed = true;
            r.failure = "non-finite constraint value" + at(m_t, m_prob);
        }
        if (certify)
            m_certifiedFrom = r.violation.size();
    }

    double t() const { return m_t; }
    /// Updating periods the plant has run.
    long periods() const { return m_periods; }
    const std::vector<double>& x() const { return m_x; }
    size_t certifiedSamples() const { return m_certifiedFrom; }
    double meanL() const { return m_samples ? m_sumL / m_samples : 0.0; }
    double meanPenalty() const { return m_samples ? m_sumPen / m_samples : 0.0; }
    /// The time average of l over `total` plant steps, the last dwell's mean standing for those not run.
    double meanLOver(long total) const
    {
        if (m_recentL.empty() || total <= m_samples)
            return meanL();
        const double tail = std::accumulate(m_recentL.begin(), m_recentL.end(), 0.0) / m_recentL.size();
        return (m_sumL + tail * static_cast<double>(total - m_samples)) / static_cast<double>(total);
    }

    /// Takes the final sample back, before the loop goes on past it.
    static void dropFinalSample(ClosedLoopResult& r)
    {
        r.t.pop_back(), r.x.pop_back(), r.u.pop_back(), r.violation.pop_back();
        if (!r.d.empty())
            r.d.pop_back();
        if (!r.q.empty())
            r.q.pop_back();
    }

    /// "theta_upper violated by 12.3 % at t = 0.41 s": the largest violation of the certified
    /// part (c_max is a share of 100 %, method.md §1); empty without one.
    std::string worstViolation() const
    {
        if (m_worst.which < 0)
            return {};
        const int nc = m_m.nc();
        const std::string name = m_worst.which < nc ? m_prob.constraints[static_cast<size_t>(m_worst.which)].name
                                                    : m_prob.u[static_cast<size_t>(m_worst.which - nc)] + ".rate";
        std::ostringstream os;
        os.precision(3);
        os << name << " violated by " << 100 * m_worst.value << " %" << at(m_worst.t, m_prob)
           << " (c_max = " << 100 * m_opt.cMax << " %)";
        return os.str();
    }

private:
    /// Why the problem's functions are not finite at the current state with control u, in the
    /// document's words ("; cost.stage: sqrt(h) at 0: ..."), or nothing when they all are.
    std::string explain(const std::vector<double>& u) const
    {
        const size_t np = m_sc.p.size();
        const std::string why = explainNonFinite(
            m_prob, m_x, u, std::vector<double>(m_pCtrl.begin(), m_pCtrl.begin() + static_cast<long>(np)),
            std::vector<double>(m_pPlant.begin() + static_cast<long>(np), m_pPlant.end()), m_q);
        return why.empty() ? std::string() : "; " + why;
    }

    /// [np + nd]: `p`, then the disturbances' nominal values (the model's parameter block).
    std::vector<double> parameters(std::vector<double> p) const
    {
        const std::vector<double> d = m_prob.nominalD();
        p.insert(p.end(), d.begin(), d.end());
        return p;
    }
    /// The disturbances of the plant step that starts at the current sample.
    void loadDisturbances()
    {
        if (m_prob.d.empty())
            return;
        const size_t np = m_sc.p.size();
        m_signals.disturbances(m_sample, m_pPlant.data() + np);
        std::copy(m_pPlant.begin() + static_cast<long>(np), m_pPlant.end(),
                  m_in.begin() + m_m.nx() + m_m.nu() + static_cast<long>(np));
    }
    /// The plant sample now: time, state, applied control, violation, and the signals.
    void record(ClosedLoopResult& r, double viol) const
    {
        r.t.push_back(m_t);
        r.x.push_back(m_x);
        r.u.push_back(m_uNow);
        r.violation.push_back(viol);
        if (!m_prob.d.empty())
            r.d.emplace_back(m_pPlant.begin() + static_cast<long>(m_sc.p.size()), m_pPlant.end());
        if (m_prob.steps.count > 0 && m_signals.active())
            r.q.push_back(m_q);
    }

    // Violation and stage cost of the plant at (x, u); returns the constraint of the largest
    // violation (-1: none violated).
    int measure(const std::vector<double>& xs, const std::vector<double>& us, double& viol, double& l, double& pen)
    {
        int which = -1;
        const int nx = m_m.nx();
        std::copy(xs.begin(), xs.end(), m_in.begin());
        std::copy(us.begin(), us.end(), m_in.begin() + nx);
        viol = 0.0;
        pen = 0.0;
        if (m_m.nc()) {
            m_m.constraints().eval(m_in.data(), m_cval.data(), m_work.data());
            for (size_t i = 0; i < m_cval.size(); ++i) {
                const double c = m_cval[i];
                if (std::isfinite(c) && c > viol)
                    which = static_cast<int>(i);
                viol = std::isfinite(c) ? std::max(viol, std::max(0.0, c)) : NAN; // NaN stays NaN: a failure
                if (!std::isfinite(viol))
                    break;
                pen += c > 0 ? c * c : 0.0;
            }
        }
        m_m.stageCost().eval(m_in.data(), m_lval.data(), m_work.data());
        l = m_lval[0];
        return which;
    }

    const Model& m_m;
    const Problem& m_prob;
    const DesignVector& m_pi;
    const Scenario& m_sc;
    const SimOptions& m_opt;
    Controller m_ctrl;
    const bool m_delayed; ///< a solve's control applies at the next instant
    const ScenarioSignals m_signals;
    const std::vector<double> m_pCtrl; ///< [np + nd] the controller's parameters: p, then the nominal d
    std::vector<double> m_pPlant;      ///< [np + nd] the plant's: the scenario's p, then d now
    std::vector<double> m_q;           ///< [nq] the task parameters now
    size_t m_nextStep = 0;             ///< the next set-point step
    long m_sample = 0;                 ///< the plant sample now
    std::vector<double> m_x, m_xMeasured, m_noise, m_in, m_cval, m_lval, m_work;
    std::vector<double> m_uApplied = m_prob.firstUPrev(); ///< the last control applied (the moves' u_prev)
    std::vector<double> m_uNow;                           ///< the control applied in the current period
    Rk4Workspace m_rk;
    const ThreadCpuClock m_cpuClock;
    double m_sumL = 0.0, m_sumPen = 0.0;
    long m_samples = 0;
    std::deque<double> m_recentL;      ///< l over the last dwell (long run)
    size_t m_certifiedFrom = 0;        ///< plant samples the verdicts cover
    std::optional<Feedback> m_pending; ///< the solve whose window failed: the next update applies it
    double m_t = 0.0;
    long m_periods = 0;
    struct {
        double value = 0.0;
        int which = -1; ///< a constraint, or nc + a control's rate limit
        double t = 0.0;
    } m_worst; ///< the largest violation of the certified part
};

} // namespace

ClosedLoopResult simulate(std::shared_ptr<const OcpModel> model, const DesignVector& pi, const Scenario& sc,
                          const SimOptions& options, const Solver& solver, const Clock& clock,
                          const SolverOptions& solverOptions)
{
    const std::unique_ptr<SolverMemory> mem = solver.makeMemory();
    return simulate(std::move(model), pi, sc, options, solver, *mem, clock, solverOptions);
}

namespace {

/// Refuses a scenario or options that do not fit the model (a caller's error: a damaged project
/// file is refused before it gets here), not read past their end, and a loop beyond kMaxUpdates.
void checkLoop(const Problem& prob, const Scenario& sc, const SimOptions& opt, double tauU)
{
    if (sc.x0.size() != static_cast<size_t>(prob.nx()) || sc.p.size() != static_cast<size_t>(prob.np()) ||
        sc.q.size() != static_cast<size_t>(prob.nq()))
        throw std::invalid_argument("simulate: the scenario has " + std::to_string(sc.x0.size()) + ", " +
                                    std::to_string(sc.p.size()) + " and " + std::to_string(sc.q.size()) +
                                    " values of x0, p and q; the model has " + std::to_string(prob.nx()) + ", " +
                                    std::to_string(prob.np()) + " and " + std::to_string(prob.nq()));
    // In the long run with set-point steps, T_max after the last one at most.
    const double stepsEnd = opt.scenarioSignals ? lastStepBound(prob) : 0.0;
    const double updates =
        std::max(opt.horizon == Horizon::LongRun ? stepsEnd + prob.settleTMax() : opt.T, opt.duration) / tauU;
    if (!(updates <= kMaxUpdates))
        throw std::invalid_argument("simulate: " + std::to_string(updates) + " updates, at most " +
                                    std::to_string(kMaxUpdates));
    checkHorizon(prob, opt);
}

/// Where the certified part ended: the next update's index, and whether the long run settled.
struct CertifiedEnd {
    int k = 0;
    bool settled = false;
};

/// The certified part: m updates, or in the long run until settled, a failed window or T_max.
CertifiedEnd runCertifiedPart(Run& run, SettleSegments& segments, ClosedLoopResult& r, const SimOptions& opt,
                              double tauU)
{
    const bool longRun = opt.horizon == Horizon::LongRun;
    const bool stopOnRT = opt.stopOnRealTimeFailure || opt.stopAtFirstFailure;
    const bool stopOnCstr = opt.stopOnConstraintFailure || opt.stopAtFirstFailure;
    CertifiedEnd end;
    for (int& k = end.k;; ++k) {
        if (!longRun && k == r.m)
            break;
        if (longRun) {
            bool settledNow = segments.settledAt(k, run.x());
            if (segments.left())
                break; // it left the criterion while waiting for a step: the verdict is known
            bool open = true;
            while (open && run.stepDue()) {
                const bool setpoint = run.applyStep();
                open = segments.close(run.x(), k * tauU, setpoint);
                segments.start(k, run.sample(), run.q(), run.x(), setpoint);
                settledNow = false;
            }
            if (!open)
                break; // not settled before a set-point step: the verdict is known
            if (settledNow && !run.stepsLeft()) {
                end.settled = true;
                break;
            }
            if (segments.pastTMax(k))
                break;
        }
        const Run::Step step = run.update(k - segments.first(), r, longRun ? segments.monitor() : nullptr, true);
        if (step == Run::Step::Failed)
            break;
        if (step == Run::Step::Stop)
            break; // the verdict finds that window again, measured from the settled level
        if (((stopOnRT && !r.realTime) || (stopOnCstr && !r.constraints)) && (longRun || k + 1 < r.m)) {
            r.truncated = true;
            break;
        }
    }
    return end;
}

/// The verdicts and indicators of the certified part.
void judge(ClosedLoopResult& r, Run& run, SettleSegments& segments, bool settled, const Problem& prob,
           const SimOptions& opt)
{
    if (!r.violation.empty())
        r.cCstr = *std::max_element(r.violation.begin(), r.violation.begin() + run.certifiedSamples());
    r.constraints = r.cCstr <= opt.cMax;
    if (!r.constraints && !r.failed && r.detail.empty())
        r.detail = run.worstViolation();
    if (!r.tSolver.empty())
        r.cRT = *std::max_element(r.tSolver.begin(), r.tSolver.end()) / r.budget - 1.0;
    r.realTime = r.cRT <= 0.0;
    if (opt.horizon == Horizon::LongRun) {
        r.m = static_cast<int>(r.Jol.size());
        const SettleVerdict v = segments.finish(settled, run.x());
        r.contraction = v.contraction;
        r.settles = v.settles && !r.failed && !r.truncated;
        r.tSettle = r.settles ? v.tSettle : -1.0;
        r.cGamma = v.cGamma;
        const Condition failed = r.failedCondition();
        if (failed == Condition::Contraction || failed == Condition::Settle)
            r.detail = v.detail;
        // over the last set-point's T_max, from where it started
        const long total = segments.startSample() + std::lround(prob.settleTMax() / prob.tau);
        r.cost = settled ? run.meanLOver(total) : run.meanL();
    } else {
        if (r.Jol.size() == static_cast<size_t>(r.m)) {
            r.contraction = r.Jol.back() <= opt.gamma * r.Jol.front();
            r.cGamma = r.Jol.front() > 0.0 ? r.Jol.back() / r.Jol.front() - opt.gamma : (r.contraction ? 0.0 : 1.0);
        } else {
            // The loop did not reach J_ol(m): contraction is not established.
            r.contraction = false;
            r.cGamma = (!r.Jol.empty() && r.Jol.front() > 0.0) ? r.Jol.back() / r.Jol.front() - opt.gamma : 0.0;
        }
        r.cost = run.meanL();
    }
    r.penalty = run.meanPenalty();
}

} // namespace

ClosedLoopResult simulate(std::shared_ptr<const OcpModel> model, const DesignVector& pi, const Scenario& sc,
                          const SimOptions& opt, const Solver& solver, SolverMemory& mem, const Clock& clock,
                          const SolverOptions& solverOptions)
{
    const Problem& prob = model->model().problem();
    const double tauU = pi.tauU(prob.tau);
    checkLoop(prob, sc, opt, tauU);

    ClosedLoopResult r;
    r.clock = clock.kind();
    r.horizon = opt.horizon;
    r.m = windowUpdates(opt.T, tauU);
    r.tauU = tauU;
    // The one conversion of the document's time into seconds of computation (method.md §2).
    r.budget = opt.devAcc * tauU * prob.secondsPerTimeUnit();

    SolverOptions so = solverOptions;
    so.maxIter = pi.max_iter;
    if (opt.abortOnBudget || opt.stopAtFirstFailure)
        so.timeBudget = r.budget;

    Run run(model, pi, sc, opt, solver, mem, clock, so);
    // The long run holds each set-point to the settle rule from where it starts: a set-point step
    // ends one segment (which must have settled by then) and starts the next (method.md §5).
    SettleSegments segments(prob, sc.p, pi.kappa, std::max(1, r.m - 1), opt.gamma, opt.T, opt.scenarioSignals);
    if (opt.horizon == Horizon::LongRun)
        segments.start(0, 0, run.q(), run.x());

    const CertifiedEnd end = runCertifiedPart(run, segments, r, opt, tauU);
    if (!r.failed && !r.truncated)
        run.finalSample(r, true);
    r.tCertified = run.t();
    judge(r, run, segments, end.settled, prob, opt);

    // Beyond the certified part, for the trajectories only: round(duration / tau_u) updates in
    // all, as the exported controller's replay counts them for its --T.
    const long wanted = std::lround(opt.duration / tauU);
    if (!r.failed && !r.truncated && wanted > static_cast<long>(r.Jol.size())) {
        Run::dropFinalSample(r); // the final sample comes again
        for (int j = end.k; run.periods() < wanted; ++j)
            if (run.update(j, r, nullptr, false) != Run::Step::Ok)
                break;
        run.finalSample(r, false);
    }
    return r;
}

} // namespace mpct
