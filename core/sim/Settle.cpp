#include "sim/Settle.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mpct {

namespace {
std::string num(double v)
{
    std::ostringstream os;
    os.precision(4);
    os << v;
    return os.str();
}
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
    const double tauU = r.kappa * r.tau;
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
            settled = hi - lo <= m_rule.rest * range + 1e-12 * std::max(1.0, std::abs(hi));
        }
    }
    if (settled && m_settledAt < 0)
        m_settledAt = k;
    return settled;
}

double SettleMonitor::windowRatio(int k, double js) const
{
    const double start = m_jol[static_cast<size_t>(k - m_rule.window)] - js;
    const double initial = m_jol.front() - js;
    if (!(start > m_rule.floor * initial))
        return NAN;
    return (m_jol[static_cast<size_t>(k)] - js) / start;
}

bool SettleMonitor::cost(int k, double jol)
{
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

SettleVerdict SettleMonitor::finish(bool settled, const std::vector<std::string>& names, const double* x) const
{
    SettleVerdict v;
    const double tauU = m_rule.kappa * m_rule.tau;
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
                       num(m_jol[static_cast<size_t>(s)] - js) + " at t = " + num(s * tauU) + m_rule.unit + " to " +
                       num(m_jol[static_cast<size_t>(k)] - js) + " at t = " + num(k * tauU) + m_rule.unit + " (ratio " +
                       num(ratio) + " > gamma; J_s = " + num(js) + ", the lowest J_ol of the loop)";
        }
    }
    v.cGamma = std::isfinite(worst) ? worst - m_rule.gamma : -m_rule.gamma;
    v.settles = settled && !diverged;
    if (v.settles)
        v.tSettle = m_settledAt * tauU;
    if (!v.contraction || diverged || settled)
        return v;
    const double t = static_cast<double>(m_samples - 1) * m_rule.tau;
    std::ostringstream os;
    os << "not settled by T_max = " << num(m_rule.tMax) << m_rule.unit << ": at t = " << num(t) << m_rule.unit << ", ";
    if (m_rule.banded()) {
        os << describeBand(names, x);
    } else {
        os << "still moving (at rest: every state within " << num(m_rule.rest) << " of its range over "
           << num(m_rule.dwellSteps * m_rule.tau) << m_rule.unit << "); state (";
        for (int i = 0; i < m_nx; ++i)
            os << (i ? ", " : "") << names[static_cast<size_t>(i)] << " = " << num(x[i]);
        os << ")";
    }
    v.detail = os.str();
    return v;
}

} // namespace mpct
