// Closed loop on PVTOL and small problems: regulation, the three verdicts, recorded failures.
#include "sim/ClosedLoop.h"
#include "../TestProblems.h"
#include "sim/Scenario.h"
#include "solver/FastSolver.h"
#include "solver/IpoptSolver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

using namespace mpct;

namespace {
DesignVector reasonable()
{
    return DesignVector::parse("kappa=2,mu_d=0.5,N_pred=10,n_ctr=4,rho_f=10,rho_cstr=1e6,max_iter=10");
}
Scenario pvtolScenario() { return Scenario{{1, -1, 0.3, 0, 0, 0}, {0.04, 1.0}, {0, 0, 1, M_PI}}; }
} // namespace

TEST(ClosedLoop, PvtolReachesTheSetPoint)
{
    auto m = test::example("pvtol.toml");
    IpoptSolver solver;
    ModelClock clock;
    SimOptions opt;
    opt.T = 3.0;
    ClosedLoopResult r = simulate(m, reasonable(), pvtolScenario(), opt, solver, clock);
    ASSERT_FALSE(r.failed) << r.failure;
    EXPECT_EQ(r.m, 75);
    EXPECT_EQ(r.tSolver.size(), 75u);
    EXPECT_EQ(r.t.size(), 151u); // m * kappa + 1 plant samples
    EXPECT_NEAR(r.t.back(), 3.0, 1e-9);
    EXPECT_LT(std::fabs(r.x.back()[0]), 0.05);
    EXPECT_LT(std::fabs(r.x.back()[1]), 0.05);
    EXPECT_TRUE(r.contraction);
    EXPECT_LT(r.cGamma, 0.0);
    EXPECT_EQ(r.clock, ClockKind::Model);
    // Controls within their saturation.
    for (const auto& u : r.u)
        for (double v : u)
            EXPECT_LE(std::fabs(v), 50.0 + 1e-9);
}

TEST(ClosedLoop, TighteningCmaxFlipsTheConstraintVerdict)
{
    auto m = test::example("pvtol.toml");
    IpoptSolver solver;
    ModelClock clock;
    // A large tilt with a tight rate limit and a soft penalty: the rate constraint is touched.
    Scenario sc{{0, 0, 2.0, 0, 0, 0}, {0.04, 1.0}, {0, 0, 0.5, M_PI}};
    DesignVector pi = reasonable();
    pi.rho_cstr = 1e2;
    SimOptions opt;
    opt.cMax = 1e9;
    ClosedLoopResult loose = simulate(m, pi, sc, opt, solver, clock);
    ASSERT_FALSE(loose.failed) << loose.failure;
    ASSERT_GT(loose.cCstr, 0.01);
    EXPECT_TRUE(loose.constraints);
    opt.cMax = 0.5 * loose.cCstr;
    ClosedLoopResult tight = simulate(m, pi, sc, opt, solver, clock);
    EXPECT_FALSE(tight.constraints);
    EXPECT_DOUBLE_EQ(tight.cCstr, loose.cCstr); // same trajectory, only the verdict changed
    EXPECT_EQ(tight.failedCondition(), Condition::Constraints);
}

TEST(ClosedLoop, ModelClockRealTimeVerdictFlipsWhereItIsPredicted)
{
    auto m = test::example("pvtol.toml");
    IpoptSolver solver;
    ModelClock clock;
    const DesignVector pi = reasonable();
    SimOptions opt;
    ClosedLoopResult base = simulate(m, pi, pvtolScenario(), opt, solver, clock);
    ASSERT_FALSE(base.failed);
    const double tMax = *std::max_element(base.tSolver.begin(), base.tSolver.end());
    const double tauU = pi.tauU(0.02);
    const double flip = tMax / tauU; // dev_acc below which the budget is too small
    opt.devAcc = flip * 1.01;
    ClosedLoopResult ok = simulate(m, pi, pvtolScenario(), opt, solver, clock);
    EXPECT_TRUE(ok.realTime);
    EXPECT_LE(ok.cRT, 0.0);
    opt.devAcc = flip * 0.99;
    ClosedLoopResult late = simulate(m, pi, pvtolScenario(), opt, solver, clock);
    EXPECT_FALSE(late.realTime);
    EXPECT_GT(late.cRT, 0.0);
    EXPECT_NEAR(late.cRT, 1.0 / 0.99 - 1.0, 1e-9);
    // Deterministic: the same run twice gives the same times.
    EXPECT_EQ(ok.tSolver, base.tSolver);
}

TEST(ClosedLoop, StopAtFirstFailureAbortsEarly)
{
    auto m = test::example("pvtol.toml");
    IpoptSolver solver;
    ModelClock clock;
    SimOptions opt;
    opt.devAcc = 0.01; // hopeless budget
    opt.stopAtFirstFailure = true;
    ClosedLoopResult r = simulate(m, reasonable(), pvtolScenario(), opt, solver, clock);
    EXPECT_FALSE(r.realTime);
    EXPECT_TRUE(r.truncated);
    EXPECT_EQ(r.tSolver.size(), 1u);
    EXPECT_EQ(r.status.front(), SolveStatus::TimeBudgetExceeded);
    EXPECT_EQ(r.failedCondition(), Condition::RealTime);
}

TEST(ClosedLoop, NonFiniteModelGivesARecordedFailure)
{
    // x runs negative within the first update, where sqrt(a) in the cost is NaN.
    auto m = test::compileText(test::document(R"~(
[variables]
x = ["a"]
u = ["v"]
[controls]
min = [-1]
max = [1]
[ode]
a = "-20 + v"
[cost]
stage = "a^2 + v^2 + sqrt(a)"
[scenario.x0]
a = 0.1
)~",
                                              0.02));
    IpoptSolver solver;
    ModelClock clock;
    SimOptions opt;
    ClosedLoopResult r;
    EXPECT_NO_THROW(r = simulate(m, reasonable(), Scenario{{0.1}, {}, {}}, opt, solver, clock));
    EXPECT_TRUE(r.failed);
    EXPECT_FALSE(r.success());
    EXPECT_NE(r.failure.find("at t ="), std::string::npos) << r.failure;
    EXPECT_EQ(r.failedCondition(), Condition::Failure);
}

TEST(ClosedLoop, NativeAndInterpretedSweepsGiveTheSameClosedLoops)
{
    // End to end, over the settings of the solver grid (kappa 5, both n_steps, saturating
    // controls): the native sweeps must reproduce the interpreter's closed loops bit for bit,
    // so that a study gives the same answer on a machine without a C compiler (or with
    // MPCT_NATIVE=0, which the programs turn into OcpBackend::Interpreted).
    auto native = test::example("pvtol.toml");
    ASSERT_NE(native->native(), nullptr) << native->nativeStatus();
    auto interpreted = OcpModel::make(native->sharedModel(), OcpBackend::Interpreted);
    EXPECT_EQ(interpreted->native(), nullptr);
    EXPECT_EQ(interpreted->nativeStatus(), "interpreted (asked for)");
    ModelClock clock;
    SimOptions opt;
    opt.T = 0.5;
    const auto scenarios = drawScenarios(native->model().problem(), 42, 3);
    for (const char* setting : {"kappa=5,mu_d=0,N_pred=5,n_ctr=3,rho_f=10,rho_cstr=1e5,max_iter=20",
                                "kappa=5,mu_d=1,N_pred=15,n_ctr=3,rho_f=10,rho_cstr=1e5,max_iter=20"})
        for (const Scenario& sc : scenarios) {
            FastSolver a, b;
            const DesignVector pi = DesignVector::parse(setting);
            ClosedLoopResult ra = simulate(native, pi, sc, opt, a, clock);
            ClosedLoopResult rb = simulate(interpreted, pi, sc, opt, b, clock);
            EXPECT_EQ(ra.x, rb.x) << setting;
            EXPECT_EQ(ra.u, rb.u) << setting;
            EXPECT_EQ(ra.Jol, rb.Jol) << setting;
            EXPECT_EQ(ra.iterations, rb.iterations) << setting;
            EXPECT_EQ(ra.evaluations, rb.evaluations) << setting;
        }
}

namespace {
/// Charges a fixed 10 s to every solve, bounded by wall time or not as asked.
class FixedClock final : public Clock {
public:
    explicit FixedClock(bool bounded) : m_bounded(bounded) {}
    ClockKind kind() const override { return ClockKind::Model; } // a label only
    double mark() const override { return 0.0; }
    double elapsed(double, const SolveWork&) const override { return 10.0; }
    bool boundedByWallTime() const override { return m_bounded; }

private:
    bool m_bounded;
};
} // namespace

TEST(SolveTimer, AClockBoundedByWallTimeIsNotReadWhileTheWallTimeIsWithinTheBudget)
{
    // The shortcut saves a system call per iteration with the thread CPU clock; it must only
    // apply to clocks that promise never to run ahead of wall time.
    const SolveWork w;
    EXPECT_FALSE(SolveTimer(FixedClock(true)).exceeds(5.0, w)); // wall time since start << 5 s
    EXPECT_TRUE(SolveTimer(FixedClock(false)).exceeds(5.0, w)); // the clock itself says 10 s
    EXPECT_TRUE(SolveTimer(FixedClock(true)).exceeds(-1.0, w)); // wall time over: read the clock
    EXPECT_DOUBLE_EQ(SolveTimer(FixedClock(true)).elapsed(w), 10.0);
    // The real clocks: a wall or thread-CPU solve cannot exceed a day; a negative budget always.
    WallClock wall;
    ThreadCpuClock cpu;
    EXPECT_FALSE(SolveTimer(wall).exceeds(86400.0, w));
    EXPECT_FALSE(SolveTimer(cpu).exceeds(86400.0, w));
    EXPECT_TRUE(SolveTimer(cpu).exceeds(-1.0, w));
    EXPECT_FALSE(ModelClock().boundedByWallTime());
}

TEST(ClosedLoop, ANonFiniteConstraintIsANumericalFailure)
{
    // a runs negative in the first update; sqrt(a) in the constraint is then NaN, which used to
    // count as no violation at all.
    auto m = test::compileText(test::document(R"~(
[variables]
x = ["a"]
u = ["v"]
[controls]
min = [-1]
max = [1]
[ode]
a = "-20 + v"
[constraints]
root = "sqrt(a) - 10"
[cost]
stage = "a^2 + v^2"
[scenario.x0]
a = 0.1
)~",
                                              0.02));
    FastSolver solver;
    ModelClock clock;
    const ClosedLoopResult r = simulate(m, reasonable(), Scenario{{0.1}, {}, {}}, SimOptions{}, solver, clock);
    EXPECT_TRUE(r.failed);
    EXPECT_EQ(r.failure.rfind("non-finite constraint value at t = ", 0), 0u) << r.failure;
    EXPECT_EQ(r.failedCondition(), Condition::Failure);
}

namespace {
std::string replaced(std::string text, const std::string& from, const std::string& to)
{
    const size_t at = text.find(from);
    if (at == std::string::npos)
        throw std::runtime_error("not in the example: " + from);
    return text.replace(at, from.size(), to);
}
} // namespace

TEST(ClosedLoop, ADocumentInHoursIsTheSameLoopAsItsRescalingToSeconds)
{
    // The CSTR as its source writes it, with rates per hour (time_unit = "h", tau = 0.05 h), and
    // the same model rescaled by hand to seconds: tau 180 s, every rate and the stage cost's rate
    // divided by 3600. The same closed loop, within rounding, and the same verdicts: the budget
    // dev_acc tau_u is the same number of seconds of computation.
    const std::string text = test::exampleText("cstr.toml");
    const std::string hours = replaced(text, "tau = 0.05\n", "time_unit = \"h\"\ntau = 0.05\n");
    std::string seconds = replaced(text, "tau = 0.05\n", "tau = 180\n");
    seconds = replaced(seconds, "ca = \"1 - ca - rate\"", "ca = \"(1 - ca - rate)/3600\"");
    seconds = replaced(seconds, "T = \"-T + dH*rate + 0.3*(Tc - T)\"", "T = \"(-T + dH*rate + 0.3*(Tc - T))/3600\"");
    seconds = replaced(seconds, "stage = \"10*(ca - ca_ref)^2 + (T - T_ref)^2 + 0.01*Tc^2\"",
                       "stage = \"(10*(ca - ca_ref)^2 + (T - T_ref)^2 + 0.01*Tc^2)/3600\"");
    const auto h = test::compileText(hours), s = test::compileText(seconds);
    ASSERT_EQ(h->model().problem().timeUnit, TimeUnit::Hours);
    EXPECT_EQ(h->model().problem().secondsPerTimeUnit(), 3600.0);
    EXPECT_EQ(s->model().problem().timeUnit, TimeUnit::Seconds);
    const DesignVector pi = DesignVector::parse("kappa=2,mu_d=0.5,N_pred=10,n_ctr=4,rho_f=10,rho_cstr=1e4,max_iter=10");
    const Scenario sc{{0.5, 0.4}, {0.072, 8.0}, {0.5, 3.0}};
    for (const Horizon horizon : {Horizon::Window, Horizon::LongRun}) {
        SimOptions oh, os;
        oh.horizon = os.horizon = horizon;
        oh.T = 0.5;                   // h
        os.T = 1800.0;                // s
        oh.devAcc = os.devAcc = 1e-7; // a budget that binds: tau_u = 0.1 h is 0.036 ms of computation
        ModelClock ch, cs;
        FastSolver fh, fs;
        const ClosedLoopResult rh = simulate(h, pi, sc, oh, fh, ch);
        const ClosedLoopResult rs = simulate(s, pi, sc, os, fs, cs);
        EXPECT_EQ(rh.budget, rs.budget);
        EXPECT_DOUBLE_EQ(rh.budget, 1e-7 * 0.1 * 3600);
        ASSERT_EQ(rh.x.size(), rs.x.size());
        ASSERT_EQ(rh.u.size(), rs.u.size());
        for (size_t k = 0; k < rh.x.size(); ++k) {
            EXPECT_NEAR(3600 * rh.t[k], rs.t[k], 1e-9 * std::max(1.0, rs.t[k]));
            for (size_t i = 0; i < rh.x[k].size(); ++i)
                EXPECT_NEAR(rh.x[k][i], rs.x[k][i], 1e-9 * std::max(1.0, std::fabs(rs.x[k][i]))) << k;
            for (size_t j = 0; j < rh.u[k].size(); ++j)
                EXPECT_NEAR(rh.u[k][j], rs.u[k][j], 1e-9 * std::max(1.0, std::fabs(rs.u[k][j]))) << k;
        }
        EXPECT_EQ(rh.tSolver, rs.tSolver); // the model clock charges the same work the same seconds
        EXPECT_EQ(rh.realTime, rs.realTime);
        EXPECT_FALSE(rh.realTime) << "the budget was meant to bind: the comparison covers a failed verdict";
        EXPECT_EQ(rh.constraints, rs.constraints);
        EXPECT_EQ(rh.contraction, rs.contraction);
        EXPECT_EQ(rh.settles, rs.settles);
        EXPECT_NEAR(rh.cRT, rs.cRT, 1e-12);
        EXPECT_NEAR(rh.cGamma, rs.cGamma, 1e-9);
        // What a failure or the settle rule says is in the document's unit.
        if (rh.failed || !rh.failure.empty()) {
            EXPECT_NE(rh.failure.find(" h"), std::string::npos) << rh.failure;
        }
    }
    EXPECT_NE(describeConditions(h->model().problem(), SimOptions{}).find("T = 0.5 h"), std::string::npos);
}
