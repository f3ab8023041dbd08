#pragma once
// Seeded random solves of the shipped examples, shared by FastSolverTest and the cold-start
// benchmark (bench/ColdStarts.cpp): settings drawn from the design bounds, states from the
// scenario generator, each started from the Ocp's initial guess (a cold start).
#include "TestProblems.h"
#include "ocp/Ocp.h"
#include "sim/Scenario.h"
#include "solver/FastSolver.h"
#include "solver/IpoptSolver.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace mpct::test {

struct SolveCase {
    std::shared_ptr<const OcpModel> model;
    DesignVector pi;
    std::vector<double> x0, p, q, z0;
};

inline std::vector<SolveCase> coldStarts(const std::string& file, int count, std::uint64_t seed)
{
    auto m = example(file);
    std::vector<SolveCase> out;
    Rng rng(seed);
    const auto scen = drawScenarios(m->model().problem(), seed, count);
    for (int k = 0; k < count; ++k) {
        SolveCase c;
        c.model = m;
        c.pi.kappa = rng.uniformInt(1, 6);
        c.pi.mu_d = rng.uniform();
        c.pi.N_pred = rng.uniformInt(5, 20);
        c.pi.n_ctr = rng.uniformInt(2, std::min(8, c.pi.N_pred));
        c.pi.rho_f = std::pow(10.0, rng.uniform(0, 3));
        c.pi.rho_cstr = std::pow(10.0, rng.uniform(3, 7));
        c.x0 = scen[static_cast<size_t>(k)].x0;
        c.p = scen[static_cast<size_t>(k)].p;
        c.q = scen[static_cast<size_t>(k)].q;
        c.z0 = Ocp(m, c.pi).initialGuess();
        out.push_back(c);
    }
    return out;
}

/// The fast solver against Ipopt (Gauss-Newton) on one case, from the same cold start, at the
/// same iteration limit: what FastSolverTest asserts and the cold-start benchmark counts.
class ColdStartComparison {
public:
    struct Pair {
        SolveResult ipopt, fast;
        /// The fast solver ended at an equal or lower cost (to rounding).
        bool fastNoWorse() const { return fast.cost <= ipopt.cost * (1 + 1e-9) + 1e-12; }
    };
    Pair solve(const SolveCase& c, int maxIter)
    {
        Ocp ocp(c.model, c.pi);
        auto ws = ocp.makeWorkspace();
        const OcpContext ctx{c.x0.data(), c.p.data(), c.q.data()};
        SolverOptions o;
        o.maxIter = maxIter;
        Pair r{m_ipopt.solve(ocp, ctx, *ws, *m_ipoptMemory, c.z0, o, m_clock),
               m_fast.solve(ocp, ctx, *ws, *m_fastMemory, c.z0, o, m_clock)};
        return r;
    }

private:
    IpoptSolver m_ipopt;
    FastSolver m_fast;
    std::unique_ptr<SolverMemory> m_ipoptMemory = m_ipopt.makeMemory(), m_fastMemory = m_fast.makeMemory();
    ModelClock m_clock;
};

} // namespace mpct::test
