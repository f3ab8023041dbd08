// The control moves' term of J (method.md §4): its value by hand, its derivatives against finite
// differences, the same bits whichever sweeps run, and what the closed loop makes of it.
#include "../TestProblems.h"
#include "ocp/Ocp.h"
#include "ocp/OcpNative.h"
#include "sim/ClosedLoop.h"
#include "sim/Controller.h"
#include "solver/SolverRegistry.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace mpct;

namespace {

// A damped pendulum, its torque's moves penalised (weight 0.5) and limited to 2 per second.
std::string pendulum(const std::string& moves)
{
    return test::document(R"~(
[variables]
x = ["th", "om"]
u = ["T"]
p = ["g"]
[controls]
min = [-3]
max = [3]
[ode]
th = "om"
om = "-g*sin(th) - 0.1*om + T"
[constraints]
speed = "om/0.8 - 1"
[cost]
stage = "th^2 + 0.1*om^2 + 0.01*T^2"
terminal = "10*th^2 + om^2"
[scenario.x0]
th = "uniform(-1, 1)"
om = 0
[scenario.p]
g = 9.81
)~" + moves,
                          0.1);
}

const std::string kMoves = "[moves]\nweight = [0.5]\nrate_max = [2]\ninitial = [-0.5]\n";

DesignVector setting(int kappa, int N, int nCtr, double rhoCstr)
{
    DesignVector pi;
    pi.kappa = kappa;
    pi.mu_d = 1;
    pi.N_pred = N;
    pi.n_ctr = nCtr;
    pi.rho_f = 3;
    pi.rho_cstr = rhoCstr;
    return pi;
}

} // namespace

TEST(Moves, AHandWorkedTwoBlockExampleGivesItsCost)
{
    // tau_u = 2 x 0.1 = 0.2 s, so the rate limit 2/s allows moves of 0.4 per instant; N_pred = 4.
    const auto with = test::compileText(pendulum(kMoves)), without = test::compileText(pendulum(""));
    const DesignVector pi = setting(2, 4, 2, 100);
    const Ocp a(with, pi), b(without, pi);
    ASSERT_TRUE(a.hasMoves());
    ASSERT_FALSE(b.hasMoves());
    const std::vector<double> x0{0.3, 0.1}, p{9.81}, z{1.0, 0.2}, uPrev{-0.5};
    // du_0 = 1 - (-0.5) = 1.5, du_1 = 0.2 - 1 = -0.8; blocks 2 and 3 repeat block 1 (no move).
    // weights: (tau_u / N) 0.5 (1.5^2 + 0.8^2) = 0.05 x 0.5 x 2.89 = 0.07225
    // limits: (rho_cstr / N) ((1.5/0.4 - 1)^2 + (0.8/0.4 - 1)^2) = 25 (7.5625 + 1) = 214.0625
    const double expected = 0.07225 + 214.0625;
    const OcpContext ctx{x0.data(), p.data(), nullptr, uPrev.data()};
    EXPECT_NEAR(a.cost(z.data(), ctx, *a.makeWorkspace()) - b.cost(z.data(), ctx, *b.makeWorkspace()), expected,
                1e-12 * expected);
    // Without u_prev in the context the document's initial one applies: here the same -0.5.
    const OcpContext noPrev{x0.data(), p.data(), nullptr};
    EXPECT_EQ(a.cost(z.data(), noPrev, *a.makeWorkspace()), a.cost(z.data(), ctx, *a.makeWorkspace()));
    // Moves within the limit and no weight: nothing at all.
    const auto limitOnly = test::compileText(pendulum("[moves]\nrate_max = [2]\n"));
    const Ocp c(limitOnly, pi);
    const std::vector<double> small{0.1, 0.3}, zero{0.0};
    const OcpContext fromZero{x0.data(), p.data(), nullptr, zero.data()};
    EXPECT_EQ(c.cost(small.data(), fromZero, *c.makeWorkspace()), b.cost(small.data(), fromZero, *b.makeWorkspace()));
}

TEST(Moves, DerivativesAgreeWithFiniteDifferences)
{
    const auto m = test::compileText(pendulum(kMoves));
    std::mt19937_64 rng(11);
    const std::vector<double> x0{0.6, -0.2}, p{9.81};
    for (int trial = 0; trial < 8; ++trial) {
        const DesignVector pi = setting(1 + trial % 3, 4 + trial % 4, 1 + trial % 4, trial % 2 ? 1e3 : 30);
        const Ocp ocp(m, pi);
        auto ws = ocp.makeWorkspace();
        const int n = ocp.nz();
        std::vector<double> z(static_cast<size_t>(n)), uPrev{std::uniform_real_distribution<double>(-2, 2)(rng)};
        for (double& v : z)
            v = std::uniform_real_distribution<double>(-2.5, 2.5)(rng); // moves beyond the limits too
        const OcpContext ctx{x0.data(), p.data(), nullptr, uPrev.data()};
        std::vector<double> g(z.size()), H(z.size() * z.size()), He(H.size()), gp(z.size()), gm(z.size());
        const double J = ocp.gaussNewton(z.data(), ctx, *ws, g.data(), H.data());
        EXPECT_EQ(J, ocp.cost(z.data(), ctx, *ws));
        ocp.exactHessian(z.data(), ctx, *ws, gp.data(), He.data());
        const double h = 1e-6;
        for (int j = 0; j < n; ++j) {
            auto zp = z, zm = z;
            zp[static_cast<size_t>(j)] += h;
            zm[static_cast<size_t>(j)] -= h;
            const double fd = (ocp.cost(zp.data(), ctx, *ws) - ocp.cost(zm.data(), ctx, *ws)) / (2 * h);
            EXPECT_NEAR(g[static_cast<size_t>(j)], fd, 1e-5 * std::max(1.0, std::fabs(fd))) << pi.str() << " z" << j;
            ocp.costGradient(zp.data(), ctx, *ws, gp.data());
            ocp.costGradient(zm.data(), ctx, *ws, gm.data());
            for (int i = 0; i < n; ++i) {
                const size_t I = static_cast<size_t>(i), at = static_cast<size_t>(j * n + i);
                const double d2 = (gp[I] - gm[I]) / (2 * h);
                EXPECT_NEAR(He[at], d2, 1e-4 * std::max(1.0, std::fabs(d2)))
                    << pi.str() << " H(" << i << "," << j << ")";
            }
        }
        // The moves' part of the Gauss-Newton matrix is exact: the matrix with moves minus the
        // one without is the exact Hessian's difference.
        const Ocp plain(test::compileText(pendulum("")), pi);
        auto wsPlain = plain.makeWorkspace();
        std::vector<double> g0(z.size()), H0(H.size()), He0(H.size());
        plain.gaussNewton(z.data(), ctx, *wsPlain, g0.data(), H0.data());
        plain.exactHessian(z.data(), ctx, *wsPlain, g0.data(), He0.data());
        for (size_t k = 0; k < H.size(); ++k)
            EXPECT_NEAR(H[k] - H0[k], He[k] - He0[k], 1e-9 * std::max(1.0, std::fabs(H[k]))) << pi.str() << " " << k;
        // Symmetric, and the sensitivity-sum reference agrees.
        Eigen::Map<Eigen::MatrixXd> Hm(H.data(), n, n);
        EXPECT_LE((Hm - Hm.transpose()).norm(), 1e-12 * std::max(1.0, Hm.norm()));
        std::vector<double> gr(z.size()), Hr(H.size());
        ocp.gaussNewtonBySensitivities(z.data(), ctx, *ws, gr.data(), Hr.data());
        for (size_t k = 0; k < H.size(); ++k)
            EXPECT_NEAR(Hr[k], H[k], 1e-9 * std::max(1.0, std::fabs(H[k])));
    }
}

TEST(Moves, NativeAndInterpretedSweepsGiveTheSameBits)
{
    const auto native = test::compileText(pendulum(kMoves));
    ASSERT_NE(native->native(), nullptr) << native->nativeStatus();
    const auto interpreted = OcpModel::make(native->sharedModel(), OcpBackend::Interpreted);
    std::mt19937_64 rng(3);
    const std::vector<double> x0{0.6, -0.2}, p{9.81}, uPrev{1.2};
    for (int trial = 0; trial < 6; ++trial) {
        const DesignVector pi = setting(1 + trial % 3, 6, 2 + trial % 3, 1e3);
        const Ocp a(native, pi), b(interpreted, pi);
        auto wa = a.makeWorkspace(), wb = b.makeWorkspace();
        const size_t n = static_cast<size_t>(a.nz());
        std::vector<double> z(n), ga(n), gb(n), Ha(n * n), Hb(n * n);
        for (double& v : z)
            v = std::uniform_real_distribution<double>(-3, 3)(rng);
        const OcpContext ctx{x0.data(), p.data(), nullptr, uPrev.data()};
        EXPECT_EQ(a.cost(z.data(), ctx, *wa), b.cost(z.data(), ctx, *wb));
        EXPECT_EQ(a.gaussNewton(z.data(), ctx, *wa, ga.data(), Ha.data()),
                  b.gaussNewton(z.data(), ctx, *wb, gb.data(), Hb.data()));
        EXPECT_EQ(ga, gb);
        EXPECT_EQ(Ha, Hb);
    }
}

namespace {

/// What a closed loop of the shipped CSTR in hours did with its controls: the moves of Tc from
/// the first u_prev on, and the rate limit's worst violation.
struct Moved {
    double squares = 0, largest = 0, variation = 0, worstRate = 0;
    ClosedLoopResult r;
};
Moved cstrHours(const std::string& weight, bool rateLimit)
{
    std::string text = test::exampleText("cstr_hours.toml");
    text.replace(text.find("weight = [0.5]"), 14, "weight = [" + weight + "]");
    if (!rateLimit)
        text.replace(text.find("rate_max = [10]"), 15, "");
    const auto model = test::compileText(text);
    const Problem& prob = model->model().problem();
    const DesignVector pi = DesignVector::parse("kappa=2,mu_d=1,N_pred=12,n_ctr=4,rho_f=50,rho_cstr=1e3,max_iter=50");
    Scenario sc;
    sc.x0 = {0.35, 0.1};
    sc.p = prob.nominalP();
    sc.q = {0.55, 3};
    SimOptions opt;
    opt.horizon = Horizon::Window;
    opt.T = 4; // h: 40 updates, the loop settled
    const auto solver = makeSolver(SolverKind::Fast);
    const auto clock = makeClock(ClockKind::Model, SolverKind::Fast);
    Moved m;
    m.r = simulate(model, pi, sc, opt, *solver, *clock, SolverOptions{});
    const double limit = 10 * pi.tauU(prob.tau);
    double prev = prob.firstUPrev()[0];
    for (size_t k = 0; k + 1 < m.r.u.size(); k += static_cast<size_t>(pi.kappa)) {
        const double du = m.r.u[k][0] - prev;
        m.squares += du * du;
        m.largest = std::max(m.largest, std::fabs(du));
        m.variation += std::fabs(du);
        m.worstRate = std::max(m.worstRate, std::fabs(du) / limit - 1);
        prev = m.r.u[k][0];
    }
    return m;
}

} // namespace

TEST(Moves, APenaltyMovesTheInputsLess)
{
    // From u_prev = 0 the coolant goes to its bound 2 and settles near 1.2 with or without a
    // weight, so the total variation is about 3.7 either way (0 -> 2 -> 1.2); the weight spreads
    // the moves out: smaller moves, a smaller sum of squares, the cost the weight puts on them.
    const Moved free = cstrHours("0.0", false), penalised = cstrHours("0.5", false), heavy = cstrHours("5", false);
    for (const Moved* m : {&free, &penalised, &heavy})
        ASSERT_FALSE(m->r.failed) << m->r.failure;
    EXPECT_LT(penalised.squares, 0.9 * free.squares);
    EXPECT_LT(heavy.squares, 0.6 * free.squares);
    EXPECT_LT(heavy.largest, 0.8 * free.largest);
    EXPECT_LT(heavy.variation, 1.02 * free.variation);
    EXPECT_GT(free.worstRate, 0.5) << "without a limit the first move is beyond 10 per hour";
}

TEST(Moves, TheRateLimitHoldsWithinCMaxAndCountsAsAConstraint)
{
    const Moved limited = cstrHours("0.5", true);
    ASSERT_FALSE(limited.r.failed) << limited.r.failure;
    EXPECT_LE(limited.worstRate, 0.1) << "c_max";
    EXPECT_GT(limited.worstRate, 0.0) << "the limit is active: a move at it, violated by the penalty's slack";
    EXPECT_GE(limited.r.cCstr, limited.worstRate);
    EXPECT_TRUE(limited.r.constraints);
}

TEST(Moves, TheControllerMeasuresEachFirstMoveFromTheControlItAppliedLast)
{
    // The same state twice: the second solve starts its moves from the first one's control, so
    // with a heavy weight it stays nearer to it than a fresh controller (from u_prev = -0.5) does.
    const auto model = test::compileText(pendulum("[moves]\nweight = [50]\ninitial = [-0.5]\n"));
    const DesignVector pi = setting(1, 6, 3, 1e3);
    const auto solver = makeSolver(SolverKind::Fast);
    const auto clock = makeClock(ClockKind::Model, SolverKind::Fast);
    auto mem = solver->makeMemory();
    Controller c(model, pi, *solver, *mem, *clock, SolverOptions{});
    const std::vector<double> x{0.8, 0.0}, p{9.81};
    const double first = c.feedback(x.data(), p.data(), nullptr).u[0];
    const double second = c.feedback(x.data(), p.data(), nullptr).u[0];
    c.reset();
    const double again = c.feedback(x.data(), p.data(), nullptr).u[0];
    EXPECT_EQ(again, first) << "reset forgets the last control";
    EXPECT_LT(std::fabs(second - first), std::fabs(first - (-0.5)));
}
