// Per-solve and per-iteration time of Ipopt (both Hessian options) and of the fast solver on
// PVTOL over the benchmark grid of the controller issue: N_pred x n_ctr x n_steps x max_iter. Each cell is a
// closed loop (T = 0.5 s, no time budget) on the same 3 scenarios. Prints a Markdown table.
// Every cell runs Ipopt Gauss-Newton and the fast solver with max_iter 1, 2, 3, 5 and 20 (the
// cost reached per iteration), Ipopt's other Hessian options with 5 and 20.
// Usage: mpct_solver_grid [problem.toml] [wall|cpu] [--quick|--gauss-newton]   (--quick: Gauss-Newton
// only, max_iter 20 only: the cells used for the parallel-load comparison; --gauss-newton: Ipopt
// Gauss-Newton and the fast solver only)
#include "ocp/OcpModel.h"
#include "problem/ProblemReader.h"
#include "sim/ClosedLoop.h"
#include "solver/SolverRegistry.h"

#include <cstdio>
#include <iostream>

using namespace mpct;

int main(int argc, char** argv)
{
    const std::string file = argc > 1 ? argv[1] : std::string(MPCT_SOURCE_DIR) + "/resources/examples/pvtol.toml";
    const ClockKind clockKind = parseEnum<ClockKind>(argc > 2 ? argv[2] : "cpu");
    const std::string mode = argc > 3 ? argv[3] : "";
    const bool quick = mode == "--quick";
    ReadResult rr = readProblemFile(file);
    if (!rr.problem) {
        std::cerr << rr.errors.at(0).str() << "\n";
        return 1;
    }
    auto model = OcpModel::compile(*rr.problem, file);
    const auto scenarios = drawScenarios(*rr.problem, 42, 3);
    std::unique_ptr<Clock> clockPtr = makeClock(clockKind, SolverKind::Ipopt); // the model clock is not measured here
    const Clock& clock = *clockPtr;
    std::printf("| solver | Hessian | N_pred | n_ctr | n_steps | max_iter | ms/solve | ms/iteration | iterations | "
                "evals/solve | in our evaluations | mean J_ol |\n");
    std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    struct Variant {
        SolverKind solver;
        HessianMode h;
    };
    std::vector<Variant> variants{{SolverKind::Ipopt, HessianMode::GaussNewton},
                                  {SolverKind::Fast, HessianMode::GaussNewton}};
    if (mode.empty()) {
        variants.push_back({SolverKind::Ipopt, HessianMode::Exact});
        variants.push_back({SolverKind::Ipopt, HessianMode::LimitedMemory});
    }
    std::vector<int> iterLimits{1, 2, 3, 5, 20};
    if (quick)
        iterLimits = {20};
    // The solvers of one cell run back to back, so that a drift of the machine's speed during
    // the run (a shared virtual machine) does not bias their ratio.
    for (int N : {5, 15, 25})
        for (int nc : {3, 10})
            for (int ns : {1, 5})
                for (int it : iterLimits)
                    for (const Variant& v : variants) {
                        if (v.h != HessianMode::GaussNewton && it != 5 && it != 20)
                            continue;
                        DesignVector pi;
                        pi.kappa = 5;
                        pi.mu_d = ns == 1 ? 0.0 : 1.0; // n_steps = ceil(1 + mu_d * 4)
                        pi.N_pred = N;
                        pi.n_ctr = std::min(nc, N);
                        pi.rho_f = 10;
                        pi.rho_cstr = 1e5;
                        pi.max_iter = it;
                        SolverOptions so;
                        so.hessian = v.h;
                        std::unique_ptr<Solver> solver = makeSolver(v.solver);
                        std::unique_ptr<SolverMemory> mem = solver->makeMemory();
                        SimOptions opt;
                        double total = 0, eval = 0, jol = 0;
                        long iters = 0, evals = 0, solves = 0;
                        for (const auto& sc : scenarios) {
                            ClosedLoopResult r = simulate(model, pi, sc, opt, *solver, *mem, clock, so);
                            for (size_t k = 0; k < r.tSolver.size(); ++k) {
                                total += r.tSolver[k];
                                jol += r.Jol[k];
                                iters += r.iterations[k];
                                ++solves;
                            }
                            eval += r.evalSeconds;
                            evals += r.evaluations;
                        }
                        std::printf("| %s | %s | %d | %d | %d | %d | %.3f | %.4f | %.1f | %.1f | %.0f%% | %.1f |\n",
                                    toString(v.solver), toString(v.h), N, pi.n_ctr, pi.nSteps(), it,
                                    1e3 * total / solves, 1e3 * total / std::max(1L, iters),
                                    static_cast<double>(iters) / solves, static_cast<double>(evals) / solves,
                                    100.0 * eval / total, jol / solves);
                        std::fflush(stdout);
                    }
    return 0;
}
