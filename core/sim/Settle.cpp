#include "sim/Settle.h"
#include "base/Phrase.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mpct {

namespace {
std::string num(double v) { return shortNumber(v); }
} // namespace

SettleRule settleRule(const Problem& problem, const std::vector<double>& p, const std::vector<double>& q, int kappa,
                      int windowUpdates, double gamma, double windowSeconds)
{
    SettleRule r;
    r.tau = problem.tau;
    r.unit = problem.unitSuffix();
    r.kappa = std::max(1, kappa);
    r.window = std::max(1, windowUpdates);
    r.gamma = gamma;
    const double tauU = r.tauU();
    const double tMax = problem.settleTMax();
    const double dwell = std::min(problem.settle.dwell.value_or(windowSeconds), tMax); // checkHorizon refuses more
    // Counted in plant samples, so that 0.5 s at tau = 0.02 s is 25 steps whatever the rounding.
    r.dwellSteps = std::max(1, static_cast<int>(std::lround(dwell / r.tau)));
    r.tMax = tMax;
    r.maxUpdates = std::max(1, static_cast<int>(std::floor(tMax / tauU + 1e-9)));
    r.rest = problem.settle.rest;
    const auto targets = problem.setpointValues(p, q);
    for (const SettleSpec::Tolerance& t : problem.settle.tolerances) {
        const int i = static_cast<int>(std::find(problem.x.begin(), problem.x.end(), t.state) - problem.x.begin());
        const auto at = std::find_if(targets.begin(), targets.end(), [&](const auto& sp) { return sp.first == i; });
        if (at == targets.end())
            throw std::invalid_argument("settle.tolerance." + t.state + ": the state has no set-point");
        r.states.push_back(i);
        r.target.push_back(at->second);
        r.tolerance.push_back(t.value);
    }
    for (const Distribution& d : problem.x0)
        r.scale.push_back(d.spread());
    return r;
}

SettleMonitor::SettleMonitor(SettleRule rule, int nx)
    : m_rule(std::move(rule)), m_nx(nx), m_lo(static_cast<size_t>(nx), INFINITY),
      m_hi(static_cast<size_t>(nx), -INFINITY)
{
    m_rule.scale.resize(static_cast<size_t>(nx), 0.0);
}

bool SettleMonitor::inBand(const double* x) const
{
    for (size_t j = 0; j < m_rule.states.size(); ++j)
        if (!(std::abs(x[m_rule.states[j]] - m_rule.target[j]) <= m_rule.tolerance[j]))
            return false;
    return true;
}

void SettleMonitor::sample(const double* x)
{
    ++m_samples;
    for (int i = 0; i < m_nx; ++i) {
        m_lo[static_cast<size_t>(i)] = std::min(m_lo[static_cast<size_t>(i)], x[i]);
        m_hi[static_cast<size_t>(i)] = std::max(m_hi[static_cast<size_t>(i)], x[i]);
    }
    if (m_rule.banded()) {
        m_bandRun = inBand(x) ? m_bandRun + 1 : 0;
        return;
    }
    m_recent.emplace_back(x, x + m_nx);
    if (m_recent.size() > static_cast<size_t>(m_rule.dwellSteps) + 1)
        m_recent.pop_front();
}

bool SettleMonitor::settledAt(int k)
{
    bool settled;
    if (m_rule.banded()) {
        settled = m_bandRun > m_rule.dwellSteps;
    } else {
        settled = m_recent.size() > static_cast<size_t>(m_rule.dwellSteps);
        for (int i = 0; i < m_nx && settled; ++i) {
            double lo = INFINITY, hi = -INFINITY;
            for (const auto& x : m_recent) {
                lo = std::min(lo, x[static_cast<size_t>(i)]);
                hi = std::max(hi, x[static_cast<size_t>(i)]);
            }
            const size_t u = static_cast<size_t>(i);
            const double range = std::max(m_rule.scale[u], m_hi[u] - m_lo[u]);
            // The absolute term keeps a state that never moved (a constant x0 held exactly) at rest.
            const double noise = m_rule.noise.empty() ? 0.0 : m_rule.noise[u];
            settled = hi - lo <= m_rule.rest * range + noise + 1e-12 * std::max(1.0, std::abs(hi));
        }
    }
    if (settled && m_settledAt < 0)
        m_settledAt = k;
    return settled;
}

double SettleMonitor::windowRatio(int k, double js) const
{
    if (m_rule.countedWindows >= 0 && k - m_rule.window >= m_rule.countedWindows)
        return NAN;
    const double start = m_jol[static_cast<size_t>(k - m_rule.window)] - js;
    const double initial = m_jol.front() - js;
    if (!(start > m_rule.floor * initial))
        return NAN;
    return (m_jol[static_cast<size_t>(k)] - js) / start;
}

bool SettleMonitor::cost(int k, double jol)
{
    if (m_settledAt >= 0)
        return true; // settled: its windows no longer count
    m_jol.push_back(jol);
    m_min = k == 0 ? jol : std::min(m_min, jol);
    if (k < m_rule.window)
        return true;
    const double ratio = windowRatio(k, m_min);
    return !(ratio > m_rule.gamma);
}

std::string SettleMonitor::describeBand(const std::vector<std::string>& names, const double* x) const
{
    std::ostringstream os;
    for (size_t j = 0; j < m_rule.states.size(); ++j) {
        const int i = m_rule.states[j];
        os << (j ? ", " : "") << names[static_cast<size_t>(i)] << " = " << num(x[i]) << " (target "
           << num(m_rule.target[j]) << " +- " << num(m_rule.tolerance[j]) << ")";
    }
    return os.str();
}

SettleVerdict SettleMonitor::finish(bool settled, const std::vector<std::string>& names, const double* x,
                                    const std::string& deadline) const
{
    const double t0 = m_rule.t0;
    SettleVerdict v;
    const double tauU = m_rule.tauU();
    // Every window, against the loop's lowest open-loop cost (its settled level). The first one is
    // the paper's (its contraction condition); a later one failing means the loop turned away.
    const double js = m_jol.empty() ? 0.0 : *std::min_element(m_jol.begin(), m_jol.end());
    double worst = -INFINITY;
    bool diverged = false;
    for (int k = m_rule.window; k < static_cast<int>(m_jol.size()); ++k) {
        const double ratio = windowRatio(k, js);
        if (std::isnan(ratio))
            continue;
        worst = std::max(worst, ratio);
        if (ratio > m_rule.gamma && v.contraction && !diverged) {
            const int s = k - m_rule.window;
            if (s == 0)
                v.contraction = false;
            else
                diverged = true;
            v.failedWindowEnd = k;
            v.detail = std::string(s == 0 ? "" : "it turned away: ") + "J_ol - J_s went from " +
                       num(m_jol[static_cast<size_t>(s)] - js) + " at t = " + num(t0 + s * tauU) + m_rule.unit +
                       " to " + num(m_jol[static_cast<size_t>(k)] - js) + " at t = " + num(t0 + k * tauU) +
                       m_rule.unit + " (ratio " + num(ratio) + " > gamma; J_s = " + num(js) +
                       ", the lowest J_ol of the loop)";
        }
    }
    v.cGamma = std::isfinite(worst) ? worst - m_rule.gamma : -m_rule.gamma;
    v.settles = settled && !diverged;
    if (v.settles)
        v.tSettle = t0 + m_settledAt * tauU;
    if (!v.contraction || diverged || settled)
        return v;
    const double t = t0 + static_cast<double>(m_samples - 1) * m_rule.tau;
    v.detail = "not settled " + (deadline.empty() ? "by T_max = " + num(m_rule.tMax) + m_rule.unit : deadline) +
               ": at t = " + num(t) + m_rule.unit + ", " + describeState(names, x);
    return v;
}

std::string SettleMonitor::describeState(const std::vector<std::string>& names, const double* x) const
{
    if (m_rule.banded())
        return describeBand(names, x);
    std::ostringstream os;
    os << "still moving (at rest: every state within " << num(m_rule.rest) << " of its range over "
       << num(m_rule.dwellSteps * m_rule.tau) << m_rule.unit << "); state (";
    for (int i = 0; i < m_nx; ++i)
        os << (i ? ", " : "") << names[static_cast<size_t>(i)] << " = " << num(x[i]);
    os << ")";
    return os.str();
}

SettleSegments::SettleSegments(const Problem& problem, std::vector<double> p, int kappa, int windowUpdates,
                               double gamma, double windowSeconds, bool signals)
    : m_problem(problem), m_p(std::move(p)), m_kappa(kappa), m_window(windowUpdates), m_gamma(gamma),
      m_windowSeconds(windowSeconds), m_signals(signals && problem.hasSignals())
{
    m_closed.settles = true;
    m_closed.cGamma = -INFINITY;
}

void SettleSegments::start(int k, long sample, const std::vector<double>& q, const std::vector<double>& x,
                           bool setpoint)
{
    m_afterSetpoint = setpoint;
    SettleRule rule = settleRule(m_problem, m_p, q, m_kappa, m_window, m_gamma, m_windowSeconds);
    rule.t0 = k * rule.tauU();
    if (m_signals) {
        rule.countedWindows = setpoint ? 1 : 0;
        for (const Distribution& n : m_problem.noise)
            rule.noise.push_back(n.spread() + std::abs(n.a) * (n.kind == Distribution::Kind::Constant));
    }
    m_monitor.emplace(std::move(rule), m_problem.nx());
    m_monitor->sample(x.data());
    m_first = k;
    m_sample = sample;
    m_settled = false;
    ++m_index;
}

bool SettleSegments::close(const std::vector<double>& x, double t, bool setpoint)
{
    SettleVerdict v = m_monitor->finish(!setpoint || m_settled, m_problem.x, x.data(),
                                        "before the set-point step at t = " + num(t) + m_problem.unitSuffix());
    if (left()) {
        v.settles = false;
        v.detail = m_leftDetail;
    }
    merge(m_closed, v);
    return m_closed.settles && m_closed.contraction;
}

bool SettleSegments::settledAt(int k, const std::vector<double>& x)
{
    if (!m_settled) {
        if (k > m_first && m_monitor->settledAt(k - m_first))
            m_settled = true;
        return m_settled;
    }
    // Settled, waiting for a step: the criterion must go on holding.
    if (!left() && !m_monitor->settledAt(k - m_first))
        m_leftDetail = "it left what settled means after it had settled: at t = " + num(k * m_kappa * m_problem.tau) +
                       m_problem.unitSuffix() + ", " + m_monitor->describeState(m_problem.x, x.data());
    return m_settled;
}

bool SettleSegments::pastTMax(int k) const { return !m_settled && k - m_first == m_monitor->rule().maxUpdates; }

SettleVerdict SettleSegments::finish(bool settled, const std::vector<double>& x) const
{
    SettleVerdict all = m_closed;
    SettleVerdict v = m_monitor->finish(settled, m_problem.x, x.data());
    if (left()) {
        v.settles = false;
        v.detail = m_leftDetail;
    }
    merge(all, v);
    if (!std::isfinite(all.cGamma))
        all.cGamma = -m_gamma;
    return all;
}

void SettleSegments::merge(SettleVerdict& into, SettleVerdict v) const
{
    const int index = m_index;
    if (index == 0)
        into.contraction = v.contraction;
    else if (!v.contraction)
        v.settles = false; // the first window after a step failed: the loop did not settle on the new set-point
    into.settles = into.settles && v.settles;
    into.cGamma = std::max(into.cGamma, v.cGamma);
    into.tSettle = v.tSettle;
    if (into.failedWindowEnd < 0)
        into.failedWindowEnd = v.failedWindowEnd;
    if (into.detail.empty() && !v.detail.empty())
        into.detail =
            (index == 0 ? std::string()
                        : std::string(m_afterSetpoint ? "after the set-point step" : "after the disturbance's step") +
                              " at t = " + num(m_monitor->rule().t0) + m_problem.unitSuffix() + ": ") +
            v.detail;
}

} // namespace mpct
