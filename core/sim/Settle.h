#pragma once
/// \file Settle.h
/// The long-run conditions of one closed loop (method.md §5, "The long run"): the loop must
/// settle by T_max, and until it has, the open-loop cost's excess over its settled level must
/// contract by gamma over every window. SettleMonitor is the bookkeeping alone (it never sees a
/// model), fed the plant samples and the open-loop costs as the closed loop produces them.

#include "problem/Problem.h"

#include <deque>
#include <optional>
#include <string>
#include <vector>

namespace mpct {

/// The rule one closed loop is held to, resolved from the problem, the scenario and the setting.
struct SettleRule {
    double tau = 0.0;        ///< plant step, in the document's time unit
    double t0 = 0.0;         ///< when the loop it holds starts: 0, or a set-point step's instant
    std::string unit = " s"; ///< that unit, as messages show it
    int kappa = 1;           ///< plant steps per update
    /// The updating period kappa tau, in the document's time unit.
    double tauU() const { return kappa * tau; }
    int window = 1; ///< w: contraction compares J_ol(k) with J_ol(k - w)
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
    // With the document's signals (method.md §5, "The loop as deployed"):
    /// How many windows count, from the first (-1: all). With measurement noise and disturbances
    /// the controller does not know, the open-loop cost near the settled level moves by amounts
    /// that say nothing of convergence: the paper's first window counts (1), or none after a
    /// disturbance's step (0), and the loop is held to settling by T_max and staying settled.
    int countedWindows = -1;
    /// [nx] or empty: at rest, a state may also move by its measurement noise's spread.
    std::vector<double> noise;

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
    /// The state against the criterion, in words: "y = 0.3 (target 0.2 +- 0.05), ..." or, at rest,
    /// "still moving (...); state (...)".
    std::string describeState(const std::vector<std::string>& stateNames, const double* x) const;
    /// The verdict after the last update (`settled`: settledAt said so), with every window checked
    /// against the settled level, the lowest open-loop cost of the loop. `deadline`: what it was to
    /// settle by, in words ("before the set-point step at t = 4 s"; empty: "by T_max = ...").
    SettleVerdict finish(bool settled, const std::vector<std::string>& stateNames, const double* x,
                         const std::string& deadline = {}) const;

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

/// The long run of one loop over its set-points (method.md §5): one SettleMonitor per segment
/// between set-point steps, each holding its segment to the settle rule from where it starts,
/// with the targets of its q. Without steps, one segment: the SettleMonitor alone.
class SettleSegments {
public:
    /// For a loop of `problem` on plant parameters p, updated every kappa plant steps, with
    /// contraction windows of `windowUpdates` updates (`windowSeconds` long: the dwell's default).
    SettleSegments(const Problem& problem, std::vector<double> p, int kappa, int windowUpdates, double gamma,
                   double windowSeconds, bool signals);

    /// A segment starts at update k, plant sample `sample`, with task parameters q at state x, the
    /// first one at t = 0, later ones at a set-point step (`setpoint`) or a disturbance's.
    void start(int k, long sample, const std::vector<double>& q, const std::vector<double>& x, bool setpoint = true);
    /// The segment ends at time t, at a set-point step (`setpoint`: it must have settled by then)
    /// or a disturbance's step (the rule restarts, whatever the loop reached): false when the loop
    /// has failed and may stop.
    bool close(const std::vector<double>& x, double t, bool setpoint);
    /// At update k, before its solve: whether the segment has settled. Once it has, its windows stop
    /// counting and the loop must stay settled until the next step; left() says if it did not.
    bool settledAt(int k, const std::vector<double>& x);
    /// True once a settled segment has left its criterion (the loop has failed).
    bool left() const { return !m_leftDetail.empty(); }
    /// At update k: the segment's T_max has passed and it has not settled.
    bool pastTMax(int k) const;
    /// The monitor the loop feeds: its samples always, its costs until the segment has settled
    /// (then they no longer count).
    SettleMonitor* monitor() { return m_monitor ? &*m_monitor : nullptr; }
    int first() const { return m_first; }         ///< the update the segment started at
    long startSample() const { return m_sample; } ///< the plant sample it started at
    /// The verdict over every segment, the last one closed as it stands (`settled`: settledAt said
    /// so); its detail says where the first failure was.
    SettleVerdict finish(bool settled, const std::vector<double>& x) const;

private:
    /// `v` of the current segment merged into `into`.
    void merge(SettleVerdict& into, SettleVerdict v) const;

    const Problem& m_problem;
    const std::vector<double> m_p;
    const int m_kappa, m_window;
    const double m_gamma, m_windowSeconds;
    const bool m_signals;
    std::string m_leftDetail; ///< where a settled segment left its criterion
    std::optional<SettleMonitor> m_monitor;
    int m_first = 0, m_index = -1;
    long m_sample = 0;
    bool m_settled = false, m_afterSetpoint = true;
    SettleVerdict m_closed; ///< of the segments before this one
};

} // namespace mpct
