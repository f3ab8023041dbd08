// Known-answer tests of the Ipopt adapter, in the manner of Ipopt's hs071 example.
//
// Problem: l = (u - 0.3)^2 with a state that does not enter the cost, u in [lo, hi].
// Every block's optimum is u* = 0.3 (interior), or the bound nearest to 0.3.
#include "solver/IpoptSolver.h"
#include "../TestProblems.h"

#include <gtest/gtest.h>

using namespace mpct;

namespace {
std::string known(double lo, double hi, const std::string& stage = "(v - 0.3)^2")
{
    return test::document("[variables]\nx = [\"a\"]\nu = [\"v\"]\n[controls]\nmin = [" + std::to_string(lo) +
                          "]\nmax = [" + std::to_string(hi) + "]\n[ode]\na = \"v - a\"\n[cost]\nstage = \"" + stage +
                          "\"\n[scenario.x0]\na = 0\n");
}

DesignVector setting(int nCtr, int maxIter)
{
    DesignVector pi;
    pi.kappa = 1;
    pi.N_pred = 4;
    pi.n_ctr = nCtr;
    pi.max_iter = maxIter;
    return pi;
}
} // namespace

TEST(IpoptSolver, InteriorOptimum)
{
    auto m = test::compileText(known(-1, 1));
    Ocp ocp(m, setting(3, 50));
    auto ws = ocp.makeWorkspace();
    double x0 = 0;
    IpoptSolver solver;
    auto mem = solver.makeMemory();
    ModelClock clock;
    for (HessianMode h : {HessianMode::GaussNewton, HessianMode::Exact, HessianMode::LimitedMemory}) {
        SolverOptions o;
        o.maxIter = 50;
        o.hessian = h;
        SolveResult r = solver.solve(ocp, OcpContext{&x0, nullptr, nullptr}, *ws, *mem, {0.9, -0.9, 0.0}, o, clock);
        EXPECT_EQ(r.status, SolveStatus::Converged) << toString(h) << " " << r.message;
        for (double v : r.z)
            EXPECT_NEAR(v, 0.3, 1e-6) << toString(h);
        EXPECT_NEAR(r.cost, 0.0, 1e-10);
        EXPECT_GT(r.stats.work.iterations, 0);
        EXPECT_GT(r.stats.work.costEvaluations + r.stats.work.gradientEvaluations, 0);
        EXPECT_GT(r.stats.clockSeconds, 0.0);
    }
}

TEST(IpoptSolver, OptimumOnTheBound)
{
    auto m = test::compileText(known(-1, 0.2));
    Ocp ocp(m, setting(2, 50));
    auto ws = ocp.makeWorkspace();
    double x0 = 0;
    IpoptSolver solver;
    auto mem = solver.makeMemory();
    WallClock clock;
    SolverOptions o;
    o.maxIter = 50;
    SolveResult r = solver.solve(ocp, OcpContext{&x0, nullptr, nullptr}, *ws, *mem, {0.0, 0.0}, o, clock);
    EXPECT_EQ(r.status, SolveStatus::Converged);
    for (double v : r.z) // interior point: within its tolerance of the active bound
        EXPECT_NEAR(v, 0.2, 1e-5);
}

TEST(IpoptSolver, IterationLimitReturnsTheLastIterate)
{
    auto m = test::compileText(known(-1, 1, "(v - 0.3)^4 + exp(v)"));
    Ocp ocp(m, setting(3, 1));
    auto ws = ocp.makeWorkspace();
    double x0 = 0;
    IpoptSolver solver;
    auto mem = solver.makeMemory();
    ModelClock clock;
    SolverOptions o;
    o.maxIter = 1;
    SolveResult r = solver.solve(ocp, OcpContext{&x0, nullptr, nullptr}, *ws, *mem, {0.9, 0.9, 0.9}, o, clock);
    EXPECT_EQ(r.status, SolveStatus::MaxIterations) << r.message;
    EXPECT_EQ(r.stats.work.iterations, 1);
    EXPECT_NE(r.z, (std::vector<double>{0.9, 0.9, 0.9})); // it moved
}

TEST(IpoptSolver, TimeBudgetAbortsTheSolve)
{
    auto m = test::compileText(known(-1, 1, "(v - 0.3)^4 + exp(v)"));
    Ocp ocp(m, setting(3, 100));
    auto ws = ocp.makeWorkspace();
    double x0 = 0;
    IpoptSolver solver;
    auto mem = solver.makeMemory();
    ModelClock clock;
    SolverOptions o;
    o.maxIter = 100;
    // Model clock: 1.5 ms per solve + 0.45 ms per iteration (+ tiny evaluations): a 2.2 ms
    // budget holds after iteration 1 and is exceeded at iteration 2.
    const ModelClock::Costs& c = clock.costs();
    o.timeBudget = c.perSolve + 1.6 * c.perIteration;
    SolveResult r = solver.solve(ocp, OcpContext{&x0, nullptr, nullptr}, *ws, *mem, {0.9, 0.9, 0.9}, o, clock);
    EXPECT_EQ(r.status, SolveStatus::TimeBudgetExceeded) << toString(r.status) << " " << r.message;
    EXPECT_EQ(r.stats.work.iterations, 2); // the iteration that crossed the budget
    EXPECT_GT(r.stats.clockSeconds, o.timeBudget);
}

TEST(IpoptSolver, NonFiniteCostIsARecordedOutcome)
{
    auto m = test::compileText(known(-1, 1, "log(v - 2)")); // undefined everywhere in bounds
    Ocp ocp(m, setting(2, 20));
    auto ws = ocp.makeWorkspace();
    double x0 = 0;
    IpoptSolver solver;
    auto mem = solver.makeMemory();
    ModelClock clock;
    SolverOptions o;
    SolveResult r;
    EXPECT_NO_THROW(r = solver.solve(ocp, OcpContext{&x0, nullptr, nullptr}, *ws, *mem, {0.0, 0.0}, o, clock));
    EXPECT_TRUE(r.status == SolveStatus::EvaluationError || r.status == SolveStatus::Failed) << toString(r.status);
    EXPECT_FALSE(r.message.empty());
}
