// The long run's bookkeeping (method.md §5) on sequences worked out by hand: when a loop has
// settled, which windows count and what they say, and what the closed loop makes of it.
#include "sim/Settle.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace mpct;

namespace {
/// tau 0.1 s, one plant step per update, windows of two updates, gamma 0.9; a band of +-0.1
/// around 0 on the only state, to be held at 4 consecutive samples (a dwell of 3 steps).
SettleRule bandRule()
{
    SettleRule r;
    r.tau = 0.1;
    r.kappa = 1;
    r.window = 2;
    r.gamma = 0.9;
    r.dwellSteps = 3;
    r.tMax = 10;
    r.maxUpdates = 100;
    r.states = {0};
    r.target = {0.0};
    r.tolerance = {0.1};
    r.scale = {1.0};
    return r;
}
/// Feeds sample k (the state at update k) and the cost of update k, as the closed loop does.
struct Loop {
    SettleMonitor monitor;
    int k = 0;
    explicit Loop(SettleRule r) : monitor(std::move(r), 1) {}
    void first(double x) { monitor.sample(&x); }
    /// Update k's cost, then the state at update k + 1; says whether the window ending at k holds.
    bool step(double jol, double next)
    {
        const bool ok = monitor.cost(k, jol);
        monitor.sample(&next);
        ++k;
        return ok;
    }
};
const std::vector<std::string> kNames{"x"};
} // namespace

TEST(Settle, TheBandMustHoldForTheDwellAtConsecutiveSamples)
{
    Loop l(bandRule());
    // samples 0..8: in the band at 2, 3, then out at 4, then in from 5 on
    const double xs[] = {1, 0.5, 0.05, 0.05, 0.2, 0.05, 0.05, 0.05, 0.05};
    l.first(xs[0]);
    const double jol[] = {10, 5, 2, 1, 0.5, 0.25, 0.125, 0.0625};
    for (int k = 1; k <= 8; ++k) {
        ASSERT_TRUE(l.step(jol[k - 1], xs[k]));
        // four samples in a row in the band: samples 5, 6, 7, 8, at update 8 and not before
        EXPECT_EQ(l.monitor.settledAt(k), k == 8) << "update " << k;
        if (k == 8)
            break;
    }
    const double x = 0.05;
    const SettleVerdict v = l.monitor.finish(true, kNames, &x);
    EXPECT_TRUE(v.settles);
    EXPECT_TRUE(v.contraction);
    EXPECT_DOUBLE_EQ(v.tSettle, 0.8);
    EXPECT_TRUE(v.detail.empty()) << v.detail;
    // The windows against J_s = 0.0625, the lowest cost: (J(k) - J_s) / (J(k - 2) - J_s) for k = 2..7 is
    // 0.19497, 0.18987, 0.22581, 0.2, 0.14286, 0; the worst is 0.4375 / 1.9375.
    EXPECT_NEAR(v.cGamma, (0.5 - 0.0625) / (2 - 0.0625) - 0.9, 1e-15);
}

TEST(Settle, ALoopThatContractsFirstAndTurnsAwayLaterDoesNotSettle)
{
    SettleRule r = bandRule();
    Loop l(r);
    l.first(1.0);
    // J_ol 10, 6, 3, 2, 2.5, 4, 8: the first window [0, 2] contracts; [4, 6] rises 12-fold.
    const double jol[] = {10, 6, 3, 2, 2.5, 4, 8};
    bool stopped = false;
    for (int k = 0; k < 7 && !stopped; ++k)
        stopped = !l.step(jol[k], 0.5);
    // Measured from the lowest cost so far (2), the window ending at 6 already fails: the loop
    // stops there, not at T_max.
    EXPECT_TRUE(stopped);
    EXPECT_EQ(l.k, 7);
    const double x = 0.5;
    const SettleVerdict v = l.monitor.finish(false, kNames, &x);
    EXPECT_TRUE(v.contraction) << "the first window, the paper's, holds: (3 - 2) / (10 - 2) = 0.125";
    EXPECT_FALSE(v.settles);
    EXPECT_EQ(v.failedWindowEnd, 6);
    EXPECT_NE(v.detail.find("it turned away: J_ol - J_s went from 0.5 at t = 0.4 s to 6 at t = 0.6 s (ratio 12"),
              std::string::npos)
        << v.detail;
    EXPECT_DOUBLE_EQ(v.cGamma, 12 - 0.9);
}

TEST(Settle, TheFirstWindowIsThePapersContraction)
{
    Loop l(bandRule());
    l.first(1.0);
    // 10, 9.8, 9.7, 5, 1: against the lowest cost so far (9.7 at update 2) the first window holds,
    // so the loop goes on; against the loop's lowest (1) it does not: (9.7 - 1) / (10 - 1) > 0.9.
    const double jol[] = {10, 9.8, 9.7, 5, 1};
    for (double j : jol)
        ASSERT_TRUE(l.step(j, 1.0));
    const double x = 1.0;
    const SettleVerdict v = l.monitor.finish(false, kNames, &x);
    EXPECT_FALSE(v.contraction);
    EXPECT_FALSE(v.settles);
    EXPECT_EQ(v.failedWindowEnd, 2);
    EXPECT_EQ(v.detail.rfind("J_ol - J_s went from 9 at t = 0 s to 8.7 at t = 0.2 s", 0), 0u) << v.detail;
}

TEST(Settle, WindowsThatStartAtTheSettledLevelDoNotCount)
{
    // Window of one update, gamma 0.9. J_s = 0.01, the initial excess 99.99: windows whose start is
    // within 1e-3 of it (0.09999) are noise at the settled level.
    const double jol[] = {100, 10, 1, 0.05, 0.0501, 0.01};
    for (double floor : {1e-3, 0.0}) {
        SettleRule r = bandRule();
        r.window = 1;
        r.floor = floor;
        Loop l(r);
        l.first(1.0);
        for (double j : jol)
            l.step(j, 1.0);
        const double x = 0.0;
        const SettleVerdict v = l.monitor.finish(true, kNames, &x);
        if (floor > 0) {
            // the counted windows end at 1, 2 and 3: 9.99 / 99.99, 0.99 / 9.99, 0.04 / 0.99
            EXPECT_TRUE(v.settles) << v.detail;
            EXPECT_NEAR(v.cGamma, 9.99 / 99.99 - 0.9, 1e-12);
        } else {
            // counted, 0.05 -> 0.0501 is a rise: (0.0401 / 0.04 > 0.9)
            EXPECT_FALSE(v.settles);
            EXPECT_EQ(v.failedWindowEnd, 4);
        }
    }
}

TEST(Settle, AtRestIsMotionWithinAShareOfTheStatesRange)
{
    SettleRule r = bandRule();
    r.states.clear(), r.target.clear(), r.tolerance.clear();
    r.rest = 0.01;
    r.dwellSteps = 2;
    for (double scale : {1.0, 0.1}) {
        r.scale = {scale};
        SettleMonitor m(r, 1);
        // the last three samples move by 0.009, within 0.01 of max(scale, excursion 0.999)
        const double xs[] = {0, 0.5, 0.9, 0.99, 0.995, 0.999};
        std::vector<bool> settled;
        for (int k = 0; k < 6; ++k) {
            m.sample(&xs[k]);
            settled.push_back(k > 0 && m.settledAt(k));
        }
        EXPECT_EQ(settled, (std::vector<bool>{false, false, false, false, false, true})) << "scale " << scale;
    }
    // A state that barely moved is measured against the spread of its x0 when that is larger.
    const double still[] = {5.0, 5.0, 5.0001};
    for (double scale : {0.0, 1.0}) {
        r.scale = {scale};
        SettleMonitor m(r, 1);
        for (double x : still)
            m.sample(&x);
        EXPECT_EQ(m.settledAt(2), scale > 0) << "scale " << scale; // 1e-4 against 0.01 * 1e-4, or 0.01 * 1
    }
}

TEST(Settle, NotSettledByTMaxSaysWhereTheLoopWas)
{
    Loop l(bandRule());
    l.first(1.0);
    for (double j : {10.0, 5.0, 2.0, 1.0})
        ASSERT_TRUE(l.step(j, 0.5));
    const double x = 0.5;
    const SettleVerdict v = l.monitor.finish(false, kNames, &x);
    EXPECT_TRUE(v.contraction);
    EXPECT_FALSE(v.settles);
    EXPECT_EQ(v.detail, "not settled by T_max = 10 s: at t = 0.4 s, x = 0.5 (target 0 +- 0.1)");
}
