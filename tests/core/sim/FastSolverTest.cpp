// The fast solver against known answers and against Ipopt on seeded sets of PVTOL and CSTR
// problems: same optimum on converged solves, equal or better cost at equal iteration limits
// on most of them, and safe use from several threads at once.
#include "solver/FastSolver.h"
#include "../SolverCases.h"
#include "sim/Scenario.h"
#include "solver/IpoptSolver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <thread>

using namespace mpct;

using test::coldStarts;
using Case = test::SolveCase;

TEST(FastSolver, KnownAnswersInteriorAndOnTheBound)
{
    for (double hi : {1.0, 0.2}) {
        auto m = test::compileText(test::document(
            "[variables]\nx = [\"a\"]\nu = [\"v\"]\n[controls]\nmin = [-1]\nmax = [" + std::to_string(hi) +
            "]\n[ode]\na = \"v - a\"\n[cost]\nstage = \"(v - 0.3)^2\"\n[scenario.x0]\na = 0\n"));
        DesignVector pi;
        pi.kappa = 1;
        pi.N_pred = 4;
        pi.n_ctr = 3;
        Ocp ocp(m, pi);
        auto ws = ocp.makeWorkspace();
        double x0 = 0;
        FastSolver s;
        auto mem = s.makeMemory();
        ModelClock clock;
        SolverOptions o;
        o.maxIter = 20;
        o.tol = 1e-14;
        SolveResult r = s.solve(ocp, OcpContext{&x0, nullptr, nullptr}, *ws, *mem, {0.9, -0.9, 0.0}, o, clock);
        EXPECT_EQ(r.status, SolveStatus::Converged) << r.message;
        for (double v : r.z)
            EXPECT_NEAR(v, std::min(0.3, hi), 1e-10);
        EXPECT_LE(r.stats.work.iterations, 8); // damped Newton on a quadratic: a few steps
    }
}

TEST(FastSolver, SameOptimumAsIpoptOnConvergedSolves)
{
    IpoptSolver ipopt;
    FastSolver fast;
    auto ipoptMem = ipopt.makeMemory(), fastMem = fast.makeMemory();
    ModelClock clock;
    int compared = 0;
    long iterations = 0, costEvaluations = 0;
    for (const char* ex : {"pvtol.toml", "cstr.toml"}) {
        for (const Case& c : coldStarts(ex, 12, 17)) {
            Ocp ocp(c.model, c.pi);
            auto ws = ocp.makeWorkspace();
            OcpContext ctx{c.x0.data(), c.p.data(), c.q.data()};
            SolverOptions o;
            o.maxIter = 200;
            o.tol = 1e-10;
            SolveResult a = ipopt.solve(ocp, ctx, *ws, *ipoptMem, c.z0, o, clock);
            SolveResult b = fast.solve(ocp, ctx, *ws, *fastMem, c.z0, o, clock);
            iterations += b.stats.work.iterations;
            costEvaluations += b.stats.work.costEvaluations;
            if (a.status != SolveStatus::Converged || b.status != SolveStatus::Converged)
                continue;
            ++compared;
            // Same minimum (relative to the cost scale), same point.
            EXPECT_NEAR(b.cost, a.cost, 1e-7 * std::max(1.0, std::fabs(a.cost))) << ex << " " << c.pi.str();
            for (size_t i = 0; i < a.z.size(); ++i)
                EXPECT_NEAR(b.z[i], a.z[i], 1e-6 * std::max(1.0, ocp.zMax()[i] - ocp.zMin()[i]))
                    << ex << " " << c.pi.str() << " z[" << i << "]";
        }
    }
    EXPECT_GE(compared, 20) << "too few solves converged with both solvers to compare";
    // At the optimum J stops decreasing measurably: the solver must then stop, not retry
    // with more and more damping (which once cost 50 evaluations per iteration here).
    EXPECT_LE(costEvaluations, 2 * iterations)
        << costEvaluations << " value-only evaluations in " << iterations << " iterations";
}

TEST(FastSolver, EqualOrBetterCostAtEqualIterationLimits)
{
    test::ColdStartComparison compare;
    int better = 0, total = 0;
    for (const char* ex : {"pvtol.toml", "cstr.toml"})
        for (const Case& c : coldStarts(ex, 15, 29))
            for (int iters : {5, 10}) {
                const auto pair = compare.solve(c, iters);
                const SolveResult &a = pair.ipopt, &b = pair.fast;
                EXPECT_LE(b.stats.work.iterations, iters);
                ++total;
                better += pair.fastNoWorse();
                if (std::getenv("MPCT_DEBUG_COMPARE"))
                    std::printf("%s it %d: ipopt %.10g (%s) fast %.10g (%s)\n", ex, iters, a.cost, toString(a.status),
                                b.cost, toString(b.status));
            }
    // At least 90 % (what it loses are PVTOL cold starts at 5 iterations).
    EXPECT_GE(10 * better, 9 * total) << better << " of " << total;
}

// The cold solve that decided the solver grid's N_pred 5, n_ctr 5, n_steps 5 cell at max_iter 5
// (bench/SolverGrid.cpp: its first scenario's first update): every full step ran into the state
// constraints' penalty walls, and the fast solver ended at 19,961 against Ipopt's 11,815 until
// each variable's damping had its floor (half a range per step); now it ends below (10,738).
TEST(FastSolver, TheGridsShortHorizonColdSolveAtFiveIterations)
{
    test::SolveCase c;
    c.model = test::example("pvtol.toml");
    c.pi.kappa = 5;
    c.pi.mu_d = 1.0; // n_steps 5
    c.pi.N_pred = 5;
    c.pi.n_ctr = 5;
    c.pi.rho_f = 10;
    c.pi.rho_cstr = 1e5;
    const Scenario sc = drawScenarios(c.model->model().problem(), 42, 3).at(0);
    c.x0 = sc.x0;
    c.p = sc.p;
    c.q = sc.q;
    c.z0 = Ocp(c.model, c.pi).initialGuess();
    test::ColdStartComparison compare;
    const auto pair = compare.solve(c, 5);
    EXPECT_GT(pair.ipopt.cost, 11000); // the case is the hard one it was
    EXPECT_LE(pair.fast.cost, 1.05 * pair.ipopt.cost) << pair.fast.cost << " against " << pair.ipopt.cost;
}

// The last iteration the limit allows evaluates J only: derivatives at its point would serve
// nothing but the convergence test. So a solve of max_iter k that uses all k evaluates the
// derivatives at most 2k - 1 times (the start, then once or twice per earlier iteration), and
// what it reports is the cost of the point it returns.
TEST(FastSolver, TheLastIterationAllowedEvaluatesNoDerivatives)
{
    FastSolver fast;
    auto mem = fast.makeMemory();
    ModelClock clock;
    int limited = 0;
    for (const char* ex : {"pvtol.toml", "cstr.toml"})
        for (const Case& c : coldStarts(ex, 10, 41))
            for (int iters : {1, 2, 5}) {
                Ocp ocp(c.model, c.pi);
                auto ws = ocp.makeWorkspace();
                OcpContext ctx{c.x0.data(), c.p.data(), c.q.data()};
                SolverOptions o;
                o.maxIter = iters;
                o.tol = 1e-12;
                const SolveResult r = fast.solve(ocp, ctx, *ws, *mem, c.z0, o, clock);
                if (r.status != SolveStatus::MaxIterations)
                    continue;
                ++limited;
                EXPECT_EQ(r.stats.work.iterations, iters);
                EXPECT_LE(r.stats.work.hessianEvaluations, 2 * iters - 1) << ex << " " << c.pi.str();
                if (iters == 1) {
                    EXPECT_EQ(r.stats.work.hessianEvaluations, 1) << ex << " " << c.pi.str();
                }
                EXPECT_EQ(r.cost, ocp.cost(r.z.data(), ctx, *ws)) << ex << " " << c.pi.str();
            }
    EXPECT_GE(limited, 30) << "too few solves reached the iteration limit";
}
TEST(FastSolver, SolvesInParallelThreadsWithIdenticalResults)
{
    const auto cases = coldStarts("pvtol.toml", 8, 5);
    ModelClock clock;
    const FastSolver s; // one const solver, shared; a memory per thread
    auto solveAll = [&](std::vector<std::vector<double>>& out) {
        auto mem = s.makeMemory();
        for (const Case& c : cases) {
            Ocp ocp(c.model, c.pi);
            auto ws = ocp.makeWorkspace();
            SolverOptions o;
            o.maxIter = 15;
            out.push_back(s.solve(ocp, OcpContext{c.x0.data(), c.p.data(), c.q.data()}, *ws, *mem, c.z0, o, clock).z);
        }
    };
    std::vector<std::vector<double>> serial, t1, t2;
    solveAll(serial);
    std::thread a([&] { solveAll(t1); }), b([&] { solveAll(t2); });
    a.join();
    b.join();
    EXPECT_EQ(t1, serial);
    EXPECT_EQ(t2, serial);
}
