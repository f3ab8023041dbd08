// The closed loop in the long run (method.md §5) against what can be counted by hand on its own
// trajectory, and the paper's window, which must stay the paper's definition bit for bit.
#include "../TestProblems.h"
#include "ocp/Rk4.h"
#include "sim/ClosedLoop.h"
#include "sim/Scenario.h"
#include "solver/FastSolver.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace mpct;

namespace {

/// An integrator driven to 0: x' = u. Settled: |x| <= 0.01 for 0.2 s (4 plant steps), by 20 s.
const char* kIntegrator = R"~(
[variables]
x = ["x"]
u = ["u"]
[controls]
min = [-1]
max = [1]
[ode]
x = "u"
[cost]
stage = "10*x^2 + 0.1*u^2"
terminal = "10*x^2"
[scenario.x0]
x = "uniform(-1, 1)"
[setpoints]
x = "0"
[settle]
tolerance = { x = 0.01 }
dwell = 0.2
T_max = 20
)~";

DesignVector integratorSetting()
{
    return DesignVector::parse("kappa=2,mu_d=1,N_pred=10,n_ctr=4,rho_f=10,rho_cstr=1e3,max_iter=10");
}

SimOptions longRun()
{
    SimOptions o;
    o.horizon = Horizon::LongRun;
    return o;
}

/// The paper's closed loop (method.md §5) written out on its own: m = round(T / tau_u) updates,
/// kappa RK4 plant steps each, the final sample, J_ol(m) <= gamma J_ol(1), the mean of l.
struct PaperLoop {
    std::vector<std::vector<double>> x, u;
    std::vector<double> jol;
    double cost = 0, cGamma = 0;
    bool contraction = false;
};
PaperLoop paperLoop(const std::shared_ptr<const OcpModel>& om, const DesignVector& pi, const Scenario& sc,
                    const SimOptions& o, const Solver& solver, const Clock& clock)
{
    const Model& m = om->model();
    const std::unique_ptr<SolverMemory> mem = solver.makeMemory();
    SolverOptions so;
    so.maxIter = pi.max_iter;
    Controller ctrl(om, pi, solver, *mem, clock, so);
    const double tauU = pi.tauU(m.problem().tau);
    const int steps = std::max(1, static_cast<int>(std::lround(o.T / tauU)));
    PaperLoop r;
    std::vector<double> x = sc.x0, in(static_cast<size_t>(m.numInputs())), l(1),
                        work(static_cast<size_t>(m.workSize()));
    Rk4Workspace rk(m);
    double sum = 0;
    int samples = 0;
    for (int k = 0; k < steps; ++k) {
        const Feedback fb = ctrl.feedback(x.data(), sc.p.data(), sc.q.data());
        r.jol.push_back(fb.solve.cost);
        for (int s = 0; s < pi.kappa; ++s) {
            std::copy(x.begin(), x.end(), in.begin());
            std::copy(fb.u.begin(), fb.u.end(), in.begin() + m.nx());
            std::copy(sc.p.begin(), sc.p.end(), in.begin() + m.nx() + m.nu());
            std::copy(sc.q.begin(), sc.q.end(), in.begin() + m.nx() + m.nu() + m.np());
            m.stageCost().eval(in.data(), l.data(), work.data());
            sum += l[0];
            ++samples;
            r.x.push_back(x);
            r.u.push_back(fb.u);
            rk4Step(m, x.data(), fb.u.data(), sc.p.data(), m.problem().tau, rk);
        }
    }
    r.x.push_back(x);
    r.u.push_back(r.u.back());
    r.contraction = r.jol.back() <= o.gamma * r.jol.front();
    r.cGamma = r.jol.back() / r.jol.front() - o.gamma;
    r.cost = sum / samples;
    return r;
}

} // namespace

TEST(LongRun, ALoopThatSettlesStopsWhereTheBandHasHeldForTheDwell)
{
    const auto m = test::compileText(test::document(kIntegrator, 0.05));
    FastSolver solver;
    ModelClock clock;
    const ClosedLoopResult r = simulate(m, integratorSetting(), Scenario{{1.0}, {}, {}}, longRun(), solver, clock);
    ASSERT_TRUE(r.success()) << toString(r.failedCondition()) << ": " << r.why();
    EXPECT_TRUE(r.settles);
    // Counted on its own trajectory: the first update instant (every 2 plant samples) at which the
    // last 5 samples (0.2 s) are all within 0.01 of 0.
    int settledAt = -1;
    for (size_t j = 4; j < r.x.size() && settledAt < 0; j += 2) {
        bool in = true;
        for (size_t i = j - 4; i <= j; ++i)
            in = in && std::fabs(r.x[i][0]) <= 0.01;
        if (in)
            settledAt = static_cast<int>(j / 2);
    }
    ASSERT_GT(settledAt, 0);
    EXPECT_EQ(static_cast<int>(r.Jol.size()), settledAt) << "one solve per update until it had settled";
    EXPECT_EQ(r.x.size(), static_cast<size_t>(2 * settledAt + 1));
    EXPECT_DOUBLE_EQ(r.tSettle, settledAt * 0.1);
    EXPECT_NEAR(r.tCertified, settledAt * 0.1, 1e-12);
    EXPECT_LT(r.tSettle, 4.0) << "far short of T_max = 20 s: the loop stops once settled";
    // The cost is the mean of l over [0, T_max]: the 0.2 s of the dwell stand for the time not run.
    double sum = 0, tail = 0;
    const size_t ran = r.x.size() - 1;
    for (size_t i = 0; i < ran; ++i) {
        const double l = 10 * r.x[i][0] * r.x[i][0] + 0.1 * r.u[i][0] * r.u[i][0];
        sum += l;
        if (i + 4 >= ran)
            tail += l / 4;
    }
    const double total = 20 / 0.05;
    EXPECT_NEAR(r.cost, (sum + tail * (total - static_cast<double>(ran))) / total, 1e-12 * r.cost);
}

TEST(LongRun, ADurationExtendsTheTrajectoryNotTheVerdicts)
{
    const auto m = test::compileText(test::document(kIntegrator, 0.05));
    FastSolver solver;
    ModelClock clock;
    const Scenario sc{{-0.7}, {}, {}};
    const ClosedLoopResult r = simulate(m, integratorSetting(), sc, longRun(), solver, clock);
    SimOptions o = longRun();
    o.duration = 10;
    const ClosedLoopResult longer = simulate(m, integratorSetting(), sc, o, solver, clock);
    ASSERT_TRUE(r.success());
    EXPECT_NEAR(longer.t.back(), 10.0, 1e-9);
    EXPECT_GT(longer.Jol.size(), r.Jol.size());
    EXPECT_EQ(longer.tCertified, r.tCertified);
    EXPECT_EQ(longer.tSettle, r.tSettle);
    EXPECT_EQ(longer.cost, r.cost);
    EXPECT_EQ(longer.cGamma, r.cGamma);
    EXPECT_EQ(longer.cCstr, r.cCstr);
    EXPECT_EQ(longer.cRT, r.cRT);
    EXPECT_TRUE(longer.success());
    for (size_t i = 0; i < r.x.size(); ++i)
        ASSERT_EQ(longer.x[i], r.x[i]) << "sample " << i;
    EXPECT_LE(std::fabs(longer.x.back()[0]), 0.01) << "and it stays settled";
}

TEST(LongRun, ThePapersBestSettingTurnsAwayAfterItsWindow)
{
    // The setting the default study ranked first before the long run (tau_u 0.02 s, N_pred 8):
    // it passes the paper's 0.5 s window and diverges from about 1.3 s on.
    const auto m = test::example("pvtol.toml");
    const DesignVector pi = DesignVector::parse(
        "kappa=1,mu_d=0.9601845894,N_pred=8,n_ctr=3,rho_f=321.2565112,rho_cstr=9798921.015,max_iter=9");
    const Scenario sc = drawScenarios(m->model().problem(), 101, 1).front();
    FastSolver solver;
    ModelClock clock;
    SimOptions window;
    const ClosedLoopResult paper = simulate(m, pi, sc, window, solver, clock);
    EXPECT_TRUE(paper.success()) << toString(paper.failedCondition());
    const ClosedLoopResult r = simulate(m, pi, sc, longRun(), solver, clock);
    EXPECT_EQ(r.failedCondition(), Condition::Settle);
    EXPECT_TRUE(r.contraction) << "its first window is the paper's, which it passes";
    EXPECT_EQ(r.detail.rfind("it turned away: ", 0), 0u) << r.detail;
    // Stopped at the first failed window, long before T_max = 10 s.
    EXPECT_GT(r.tCertified, 1.0);
    EXPECT_LT(r.tCertified, 3.0);
    // The last solve is the one whose cost ended the failed window; the plant stopped there.
    EXPECT_EQ(r.Jol.size() + 0.0, std::round(r.tCertified / 0.02) + 1);
}

TEST(LongRun, ThePapersWindowIsThePapersDefinition)
{
    FastSolver solver;
    ModelClock clock;
    const auto pvtol = test::example("pvtol.toml");
    const auto integrator = test::compileText(test::document(kIntegrator, 0.05));
    const std::pair<std::shared_ptr<const OcpModel>, DesignVector> cases[] = {
        {pvtol, DesignVector::parse("kappa=2,mu_d=0.5,N_pred=10,n_ctr=4,rho_f=10,rho_cstr=1e6,max_iter=10")},
        {pvtol, DesignVector::parse("kappa=7,mu_d=0.9,N_pred=19,n_ctr=16,rho_f=198,rho_cstr=9.7e6,max_iter=19")},
        {integrator, integratorSetting()},
    };
    for (const auto& [m, pi] : cases)
        for (std::uint64_t seed : {1, 2, 3}) {
            const Scenario sc = drawScenarios(m->model().problem(), seed, 1).front();
            SimOptions o;
            o.T = 1.0;
            const ClosedLoopResult r = simulate(m, pi, sc, o, solver, clock);
            const PaperLoop p = paperLoop(m, pi, sc, o, solver, clock);
            ASSERT_FALSE(r.failed);
            EXPECT_EQ(r.x, p.x);
            EXPECT_EQ(r.u, p.u);
            EXPECT_EQ(r.Jol, p.jol);
            EXPECT_EQ(r.cost, p.cost);
            EXPECT_EQ(r.cGamma, p.cGamma);
            EXPECT_EQ(r.contraction, p.contraction);
            EXPECT_TRUE(r.settles) << "the window does not ask";
        }
}

TEST(LongRun, ADwellLongerThanTMaxIsRefused)
{
    const auto m = test::compileText(test::document(R"~(
[variables]
x = ["x"]
u = ["u"]
[controls]
min = [-1]
max = [1]
[ode]
x = "u"
[cost]
stage = "x^2"
[scenario.x0]
x = 1
[settle]
T_max = 0.3
)~",
                                                    0.05));
    SimOptions o = longRun(); // the dwell defaults to the window T = 0.5 s
    EXPECT_THROW(checkHorizon(m->model().problem(), o), std::invalid_argument);
    FastSolver solver;
    ModelClock clock;
    EXPECT_THROW(simulate(m, integratorSetting(), Scenario{{1.0}, {}, {}}, o, solver, clock), std::invalid_argument);
    o.T = 0.2;
    EXPECT_NO_THROW(checkHorizon(m->model().problem(), o));
}
