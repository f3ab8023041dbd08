// The loop as deployed (method.md §5): a solve's control applied at the next updating instant,
// with and without the controller's compensation, against what can be worked out by hand.
#include "../TestProblems.h"
#include "sim/ClosedLoop.h"
#include "sim/Settle.h"
#include "sim/Signals.h"
#include "solver/FastSolver.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

using namespace mpct;

namespace {

/// x' = u, l = x^2 at the end of each of n RK4 sub-steps of h, no terminal penalty, one block
/// (N_pred = n_ctr = 1). RK4 is exact here, so with x(s h) = x0 + s h u the OCP is
/// min_u sum_{s=1..n} (x0 + s h u)^2, whose minimiser is u = -g x0 / tau_u with
/// g = n sum s / sum s^2 = 3 n / (2 n + 1): 15 / 11 for n = 5. A high gain: the loop without delay
/// is x_k+1 = (1 - g) x_k (stable, |1 - g| < 1); applied one update late from the state measured
/// before, x_k+2 = x_k+1 - g x_k, whose roots have |z| = sqrt(g) > 1 (unstable); compensated, the
/// controller optimises from x_k+1 = x_k + tau_u u_k-1 (exact: the prediction is the plant), so
/// x_k+2 = (1 - g) x_k+1 again, one period later.
const char* kIntegrator = R"~(
[variables]
x = ["x"]
u = ["u"]
[controls]
min = [-100]
max = [100]
[ode]
x = "u"
[cost]
stage = "x^2"
[scenario.x0]
x = "uniform(-1, 1)"
[setpoints]
x = "0"
[settle]
tolerance = { x = 0.01 }
dwell = 0.5
T_max = 20
)~";

// kappa 5 at tau = 0.05: tau_u = 0.25, n_steps = ceil(1 + mu_d (kappa - 1)) = 5
const char* kSetting = "kappa=5,mu_d=1,N_pred=1,n_ctr=1,rho_f=1,rho_cstr=1e3,max_iter=10";
constexpr double kGain = 15.0 / 11.0;

/// The state at each updating instant of a window of `updates` updates.
std::vector<double> instants(const ClosedLoopResult& r, int kappa)
{
    std::vector<double> x;
    for (size_t i = 0; i < r.x.size(); i += static_cast<size_t>(kappa))
        x.push_back(r.x[i][0]);
    return x;
}

ClosedLoopResult loop(Delay delay, Horizon horizon, double x0 = 0.8, double T = 2.5)
{
    static const auto model = test::compileText(test::document(kIntegrator, 0.05));
    FastSolver solver;
    ModelClock clock;
    SimOptions o;
    o.T = T;
    o.horizon = horizon;
    o.delay = delay;
    SolverOptions exact; // the quadratic's minimiser to rounding, so that the recurrences hold to 1e-9
    exact.tol = 1e-14;
    return simulate(model, DesignVector::parse(kSetting), Scenario{{x0}, {}, {}}, o, solver, clock, exact);
}

} // namespace

TEST(DeployedLoop, TheIntegratorsStatesAreTheRecurrencesWorkedOutByHand)
{
    const double x0 = 0.8;
    const std::vector<double> none = instants(loop(Delay::None, Horizon::Window, x0), 5);
    const std::vector<double> late = instants(loop(Delay::UpdateUncompensated, Horizon::Window, x0), 5);
    const std::vector<double> compensated = instants(loop(Delay::Update, Horizon::Window, x0), 5);
    ASSERT_EQ(none.size(), 11u) << "10 updates of 0.25 s and the final sample";
    ASSERT_EQ(late.size(), none.size());
    ASSERT_EQ(compensated.size(), none.size());
    // By hand. Before the first solve's control is ready the control is the first u_prev, the
    // middle of the bounds: 0, so x_1 = x_0 with a delay.
    std::vector<double> a{x0}, b{x0, x0}, c{x0, x0};
    for (size_t k = 1; k < none.size(); ++k)
        a.push_back((1 - kGain) * a.back());
    for (size_t k = 2; k < none.size(); ++k) {
        b.push_back(b[k - 1] - kGain * b[k - 2]);
        c.push_back((1 - kGain) * c[k - 1]);
    }
    for (size_t k = 0; k < none.size(); ++k) {
        EXPECT_NEAR(none[k], a[k], 1e-9) << "no delay, instant " << k;
        EXPECT_NEAR(late[k], b[k], 1e-9) << "one update late, instant " << k;
        EXPECT_NEAR(compensated[k], c[k], 1e-9) << "compensated, instant " << k;
    }
    // The uncompensated loop grows as sqrt(g)^k, the others shrink as |1 - g|^k.
    double largest = 0;
    for (double x : late)
        largest = std::max(largest, std::fabs(x));
    EXPECT_GT(largest, 2 * x0);
    EXPECT_LT(std::fabs(compensated.back()), 1e-3);
}

TEST(DeployedLoop, TheDelayExcludesTheHighGainSettingAndCompensationCertifiesItAgain)
{
    const ClosedLoopResult none = loop(Delay::None, Horizon::LongRun);
    const ClosedLoopResult late = loop(Delay::UpdateUncompensated, Horizon::LongRun);
    const ClosedLoopResult compensated = loop(Delay::Update, Horizon::LongRun);
    EXPECT_TRUE(none.success()) << toString(none.failedCondition()) << ": " << none.why();
    EXPECT_FALSE(late.success());
    EXPECT_FALSE(late.settles);
    EXPECT_TRUE(compensated.success()) << toString(compensated.failedCondition()) << ": " << compensated.why();
    // One period later than without the delay: the first period runs on the first u_prev.
    EXPECT_NEAR(compensated.tSettle, none.tSettle + 0.25, 1e-9);
    // The applied control is the one computed an update before: u over period k + 1 is the solve
    // of instant k.
    for (size_t k = 0; k + 1 < compensated.Jol.size(); ++k)
        EXPECT_NEAR(compensated.u[(k + 1) * 5][0], -kGain * compensated.x[(k + 1) * 5][0] / 0.25, 1e-9)
            << "instant " << k;
}

namespace {

/// The double integrator p'' = u, one block of one sub-step (N_pred = n_ctr = 1, mu_d = 0: n_steps
/// = 1, h = tau_u = T), the stage cost p^2 and the terminal penalty (p + c v)^2 at its end: RK4 is
/// exact, so with p1 = b1 + a1 u, b1 = p + v T, a1 = T^2 / 2, and p1 + c v1 = b2 + a2 u,
/// b2 = p + (T + c) v, a2 = T^2 / 2 + c T, J = T p1^2 + (p1 + c v1)^2 is least at
/// u = -(T a1 b1 + a2 b2) / (T a1^2 + a2^2) = -K x. With c = 0.1 and T = 0.25 the loop without
/// delay, x_k+1 = (A - B K) x_k, shrinks by 0.18 per update; applied one update late from x_k,
/// z_k+1 = [A B; -K 0] z_k grows by 1.6; compensated it is A - B K again, one period later.
const char* kDoubleIntegrator = R"~(
[variables]
x = ["p", "v"]
u = ["a"]
[controls]
min = [-1000]
max = [1000]
[ode]
p = "v"
v = "a"
[cost]
stage = "p^2"
terminal = "(p + 0.1*v)^2"
[scenario.x0]
p = "uniform(-1, 1)"
v = 0
[setpoints]
p = "0"
[settle]
tolerance = { p = 0.001 }
dwell = 0.5
T_max = 20
)~";

} // namespace

TEST(DeployedLoop, TheDoubleIntegratorIsTheLinearLoopWorkedOutByHandWithEachDelay)
{
    const auto model = test::compileText(test::document(kDoubleIntegrator, 0.05));
    const DesignVector pi = DesignVector::parse("kappa=5,mu_d=0,N_pred=1,n_ctr=1,rho_f=1,rho_cstr=1e3,max_iter=10");
    const double T = 0.25, c = 0.1, a1 = T * T / 2, a2 = T * T / 2 + c * T, den = T * a1 * a1 + a2 * a2;
    const double K[2] = {(T * a1 + a2) / den, (T * a1 * T + a2 * (T + c)) / den};
    const double A[2][2] = {{1, T}, {0, 1}}, B[2] = {T * T / 2, T};
    auto loop = [&](Delay delay, Horizon horizon, double duration) {
        FastSolver solver;
        ModelClock clock;
        SimOptions o;
        o.T = duration;
        o.horizon = horizon;
        o.delay = delay;
        SolverOptions exact;
        exact.tol = 1e-14;
        return simulate(model, pi, Scenario{{0.01, 0.0}, {}, {}}, o, solver, clock, exact);
    };
    // By hand, 8 updates from p = 0.01 (the control before the first solve is the middle of the
    // bounds, 0).
    std::vector<std::array<double, 2>> none{{0.01, 0}}, late{{0.01, 0}}, compensated{{0.01, 0}};
    double uLate = 0, uComp = 0;
    auto step = [&](const std::array<double, 2>& x, double u) {
        return std::array<double, 2>{A[0][0] * x[0] + A[0][1] * x[1] + B[0] * u, A[1][1] * x[1] + B[1] * u};
    };
    for (int k = 0; k < 8; ++k) {
        const std::array<double, 2> x = none.back(), xl = late.back(), xc = compensated.back();
        none.push_back(step(x, -(K[0] * x[0] + K[1] * x[1])));
        late.push_back(step(xl, uLate));
        uLate = -(K[0] * xl[0] + K[1] * xl[1]); // computed from x_k, applied over period k + 1
        const std::array<double, 2> predicted = step(xc, uComp);
        compensated.push_back(predicted);
        uComp = -(K[0] * predicted[0] + K[1] * predicted[1]); // from the state it predicts at k + 1
    }
    const ClosedLoopResult a = loop(Delay::None, Horizon::Window, 2.0),
                           b = loop(Delay::UpdateUncompensated, Horizon::Window, 2.0),
                           d = loop(Delay::Update, Horizon::Window, 2.0);
    for (size_t k = 0; k <= 8; ++k)
        for (size_t i = 0; i < 2; ++i) {
            EXPECT_NEAR(a.x[k * 5][i], none[k][i], 1e-11) << "no delay, instant " << k;
            EXPECT_NEAR(b.x[k * 5][i], late[k][i], 1e-11 * std::max(1.0, std::fabs(late[k][i])))
                << "late, instant " << k;
            EXPECT_NEAR(d.x[k * 5][i], compensated[k][i], 1e-11) << "compensated, instant " << k;
        }
    // 0.18 per update against 1.6: after 8 updates the late loop is far out, the others at rest.
    EXPECT_GT(std::fabs(late[8][0]) + std::fabs(late[7][0]), 0.1);
    EXPECT_LT(std::fabs(none[8][0]), 1e-6);
    // The long run's verdicts: settled, excluded, settled again one period later.
    const ClosedLoopResult x = loop(Delay::None, Horizon::LongRun, 0.5),
                           y = loop(Delay::UpdateUncompensated, Horizon::LongRun, 0.5),
                           z = loop(Delay::Update, Horizon::LongRun, 0.5);
    EXPECT_TRUE(x.success()) << toString(x.failedCondition()) << ": " << x.why();
    EXPECT_FALSE(y.success());
    EXPECT_TRUE(z.success()) << toString(z.failedCondition()) << ": " << z.why();
    EXPECT_NEAR(z.tSettle, x.tSettle + 0.25, 1e-9);
}

namespace {

/// x' = u + F, the integrator with a force F the controller does not know; its set-point x_ref steps.
std::string integratorWith(const std::string& extra, const std::string& force = "constant", double at = 3.0)
{
    std::string doc = R"~(
[variables]
x = ["x"]
u = ["u"]
q = ["x_ref"]
d = ["F"]
[controls]
min = [-100]
max = [100]
[ode]
x = "u + F"
[cost]
stage = "(x - x_ref)^2"
[scenario.x0]
x = "uniform(-1, 1)"
[scenario.q]
x_ref = 0
[setpoints]
x = "x_ref"
[settle]
tolerance = { x = 0.05 }
dwell = 0.5
T_max = 20
)~";
    if (force == "constant")
        doc += "[scenario.d]\nF = { signal = \"constant\", value = 0 }\n";
    else
        doc += "[scenario.d]\nF = { signal = \"step\", at = " + std::to_string(at) + ", size = 0.1 }\n";
    return doc + extra;
}

ClosedLoopResult signalLoop(const std::shared_ptr<const OcpModel>& model, double x0, Horizon horizon = Horizon::LongRun,
                            Delay delay = Delay::None, double duration = 0)
{
    FastSolver solver;
    ModelClock clock;
    SimOptions o;
    o.horizon = horizon;
    o.delay = delay;
    o.scenarioSignals = true;
    o.duration = duration;
    SolverOptions exact;
    exact.tol = 1e-14;
    Scenario sc = drawScenarios(model->model().problem(), 5, 1).front();
    sc.x0 = {x0};
    return simulate(model, DesignVector::parse(kSetting), sc, o, solver, clock, exact);
}

} // namespace

TEST(DeployedLoop, AnUnknownForceLeavesTheOffsetWorkedOutByHand)
{
    // x_k+1 = x_k + tau_u (u_k + F) with u_k = -g x_k / tau_u: x* = tau_u F / g, here
    // 0.25 * 0.1 * 11 / 15; the step comes at t = 1 s, the loop restarts its rule there.
    const auto model = test::compileText(test::document(integratorWith("", "step", 1.0), 0.05));
    const ClosedLoopResult r = signalLoop(model, 0.8, Horizon::LongRun, Delay::None, 10);
    ASSERT_TRUE(r.success()) << toString(r.failedCondition()) << ": " << r.why();
    EXPECT_GT(r.tSettle, 1.0) << "settled after the force's step";
    ASSERT_EQ(r.d.size(), r.x.size());
    EXPECT_EQ(r.d[19][0], 0.0) << "nominal before t = 1 s";
    EXPECT_EQ(r.d[20][0], 0.1);
    EXPECT_NEAR(r.x.back()[0], 0.25 * 0.1 * 11.0 / 15.0, 1e-9);
}

TEST(DeployedLoop, TheLoopSettlesOnEachSetPointItIsGiven)
{
    const auto model = test::compileText(
        test::document(integratorWith("[scenario.q_steps]\ncount = 2\nat = 3\nx_ref = \"uniform(0.5, 1)\"\n"), 0.05));
    const ClosedLoopResult r = signalLoop(model, 0.8, Horizon::LongRun, Delay::Update);
    ASSERT_TRUE(r.success()) << toString(r.failedCondition()) << ": " << r.why();
    ASSERT_EQ(r.q.size(), r.x.size());
    // q steps at the updating instants at or after 3 s and 6 s (tau_u = 0.25 s: exactly there)
    EXPECT_EQ(r.q[59][0], 0.0);
    EXPECT_NE(r.q[60][0], 0.0);
    EXPECT_EQ(r.q[119][0], r.q[60][0]);
    EXPECT_NE(r.q[120][0], r.q[60][0]);
    EXPECT_GT(r.tSettle, 6.0) << "settled after the last step";
    EXPECT_LE(std::fabs(r.x.back()[0] - r.q.back()[0]), 0.05);
    // The same steps whatever the setting: the signals are the scenario's.
    const ClosedLoopResult none = signalLoop(model, 0.8, Horizon::LongRun, Delay::None);
    EXPECT_EQ(none.q[120][0], r.q[120][0]);
}

TEST(DeployedLoop, ASetPointStepBeforeTheLoopSettledFailsItWithTheReason)
{
    // the step at 0.5 s: the loop from 0.8 is not inside 0.05 for 0.5 s by then
    const auto model = test::compileText(
        test::document(integratorWith("[scenario.q_steps]\nat = 0.5\nx_ref = \"uniform(0.5, 1)\"\n"), 0.05));
    const ClosedLoopResult r = signalLoop(model, 0.8);
    EXPECT_EQ(r.failedCondition(), Condition::Settle);
    EXPECT_EQ(r.detail.rfind("not settled before the set-point step at t = 0.5 s: ", 0), 0u) << r.detail;
}

TEST(DeployedLoop, SetPointStepsNeedTheLongRun)
{
    const auto model = test::compileText(
        test::document(integratorWith("[scenario.q_steps]\nat = 3\nx_ref = \"uniform(0.5, 1)\"\n"), 0.05));
    EXPECT_THROW(signalLoop(model, 0.8, Horizon::Window), std::invalid_argument);
}

TEST(DeployedLoop, TheControllerSeesTheNoiseTheScenarioDrawsThePlantDoesNot)
{
    const auto model =
        test::compileText(test::document(integratorWith("[scenario.noise]\nx = \"normal(0, 0.01)\"\n"), 0.05));
    const Problem& prob = model->model().problem();
    const ClosedLoopResult r = signalLoop(model, 0.8);
    ASSERT_FALSE(r.xMeasured.empty());
    Scenario sc = drawScenarios(prob, 5, 1).front();
    const ScenarioSignals signals(prob, sc, true);
    double n = 0, sum2 = 0;
    for (size_t k = 0; k < r.xMeasured.size(); ++k) {
        signals.noise(static_cast<long>(k) * 5, &n);
        EXPECT_EQ(r.xMeasured[k][0], r.x[k * 5][0] + n) << "update " << k;
        sum2 += n * n;
    }
    EXPECT_NEAR(std::sqrt(sum2 / r.xMeasured.size()), 0.01, 0.004) << "the declared standard deviation";
    // The same seed, the same noise; another seed, another.
    double again = 0, other = 0;
    ScenarioSignals(prob, sc, true).noise(10, &again);
    signals.noise(10, &n);
    EXPECT_EQ(again, n);
    sc.seed += 1;
    ScenarioSignals(prob, sc, true).noise(10, &other);
    EXPECT_NE(other, n);
    // Off, the paper's loop: the exact state, nominal disturbances, constant q.
    EXPECT_FALSE(ScenarioSignals(prob, sc, false).noisy());
}

TEST(DeployedLoop, ASettledLoopThatLeavesItsBandWhileWaitingForAStepHasFailed)
{
    const auto model = test::compileText(
        test::document(integratorWith("[scenario.q_steps]\nat = 3\nx_ref = \"uniform(0.5, 1)\"\n"), 0.05));
    const Problem& prob = model->model().problem();
    // kappa 5 at tau = 0.05, the dwell 0.5 s: 10 plant samples in the band, two updates
    SettleSegments s(prob, {}, 5, 1, 0.98, 0.5, true);
    std::vector<double> x{0.0};
    s.start(0, 0, {0.0}, x);
    int k = 0;
    for (; !s.settledAt(k, x); ++k) {
        ASSERT_LT(k, 4) << "in the band for the dwell: settled";
        for (int j = 0; j < 5; ++j)
            s.monitor()->sample(x.data());
    }
    EXPECT_EQ(k, 2) << "x0 and two periods: the 11 samples of a dwell of 10 steps";
    EXPECT_TRUE(s.monitor()->cost(k, 1.0)) << "settled: its costs no longer count";
    x[0] = 0.2; // out of the band while the step is still to come
    s.monitor()->sample(x.data());
    EXPECT_TRUE(s.settledAt(k + 1, x));
    ASSERT_TRUE(s.left());
    const SettleVerdict v = s.finish(false, x);
    EXPECT_FALSE(v.settles);
    EXPECT_EQ(
        v.detail.rfind("it left what settled means after it had settled: at t = 0.75 s, x = 0.2 (target 0 +- 0.05)", 0),
        0u)
        << v.detail;
}
