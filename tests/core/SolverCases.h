#pragma once
// Seeded random solves of the shipped examples, shared by FastSolverTest and the cold-start
// benchmark (bench/ColdStarts.cpp): settings drawn from the design bounds, states from the
// scenario generator, each started from the Ocp's initial guess (a cold start).
#include "TestProblems.h"
#include "ocp/Ocp.h"
#include "sim/Scenario.h"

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

} // namespace mpct::test
