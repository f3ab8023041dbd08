#pragma once
/// \file Settle.h
/// The long-run conditions of one closed loop (method.md §5, "The long run"): the loop must
/// settle by T_max, and until it has, the open-loop cost's excess over its settled level must
/// contract by gamma over every window. SettleMonitor is the bookkeeping alone (it never sees a
/// model), fed the plant samples and the open-loop costs as the closed loop produces them.

#include "problem/Problem.h"

#include <deque>
#include <string>
#include <vector>

namespace mpct {

/// The rule one closed loop is held to, resolved from the problem, the scenario and the setting.
struct SettleRule {
    double tau = 0.0;        ///< plant step, in the document's time unit
    std::string unit = " s"; ///< that unit, as messages show it
    int kappa = 1;           ///< plant steps per update
    int window = 1;          ///< w: contraction compares J_ol(k) with J_ol(k - w)
    double gamma = 0.98;
    int dwellSteps = 1; ///< D: the criterion must hold at D + 1 consecutive plant samples
    double tMax = 0.0;  ///< s
    int maxUpdates = 1; ///< updates before T_max; the settle test at update maxUpdates is the last
    /// A window counts only while its start is above this share of the initial excess (below it,
    /// the open-loop cost is at its settled level up to the solver's and the arithmetic's noise).
    double floor = 1e-3;
    // The declared band (method.md §5): |x_i - target_i| <= tolerance_i for each listed state.
    std::vector<int> states;
    std::vector<double> target, tolerance;
    // At rest (no band declared): every state moves by at most rest * max(scale_i, its excursion so
    // far) over the dwell; scale_i is the spread of x0_i.
    double rest = 1e-3;
    std::vector<double> scale; ///< [nx]

    bool banded() const { return !states.empty(); }
};

/// The rule for a closed loop of `problem` on a scenario with task and plant parameters (p, q),
/// updated every kappa plant steps, with a contraction window of `windowUpdates` updates
/// (`windowSeconds` long: the dwell's default).
SettleRule settleRule(const Problem& problem, const std::vector<double>& p, const std::vector<double>& q, int kappa,
                      int windowUpdates, double gamma, double windowSeconds);

/// The long-run verdict of one closed loop.
struct SettleVerdict {
    bool settles = false;     ///< settled by T_max, every counted window after the first contracting
    bool contraction = true;  ///< the first window (the paper's) contracted
    double tSettle = -1.0;    ///< s, when it had settled (-1: it did not)
    double cGamma = 0.0;      ///< worst counted window's excess ratio - gamma (-gamma: no window counted)
    int failedWindowEnd = -1; ///< update at which the first failing window ends (-1: none)
    std::string detail;       ///< where and how the failed condition failed ("" when both hold)
};

class SettleMonitor {
public:
    SettleMonitor(SettleRule rule, int nx);

    /// The plant state at the next plant sample (x0 first, then after every plant step).
    void sample(const double* x);
    /// At update k, before its solve: whether the loop has settled (then it stops there).
    bool settledAt(int k);
    /// J_ol(k) of update k's solve. False when a window ending at k fails already, measured from
    /// the lowest cost so far (a necessary condition of the final one: the loop may stop).
    bool cost(int k, double jol);
    /// The verdict after the last update (`settled`: settledAt said so), with every window checked
    /// against the settled level, the lowest open-loop cost of the loop.
    SettleVerdict finish(bool settled, const std::vector<std::string>& stateNames, const double* x) const;

    const SettleRule& rule() const { return m_rule; }

private:
    bool inBand(const double* x) const;
    /// The window ending at k, measured from level `js`: its ratio, or NaN when it does not count.
    double windowRatio(int k, double js) const;
    std::string describeBand(const std::vector<std::string>& names, const double* x) const;

    SettleRule m_rule;
    int m_nx;
    long m_samples = 0;                       ///< plant samples seen
    long m_bandRun = 0;                       ///< consecutive samples in the band, up to the latest
    std::deque<std::vector<double>> m_recent; ///< the last D + 1 samples (at rest)
    std::vector<double> m_lo, m_hi;           ///< [nx] excursion so far
    std::vector<double> m_jol;
    double m_min = 0.0;   ///< lowest J_ol so far
    int m_settledAt = -1; ///< the update at which settledAt said yes
};

} // namespace mpct
