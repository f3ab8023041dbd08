// The loop as deployed (method.md §5): a solve's control applied at the next updating instant,
// with and without the controller's compensation, against what can be worked out by hand.
#include "../TestProblems.h"
#include "sim/ClosedLoop.h"
#include "solver/FastSolver.h"

#include <gtest/gtest.h>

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
