// Cost after the same number of iterations from a cold start, fast solver against Ipopt
// (Gauss-Newton): seeded PVTOL and CSTR solves (tests/core/SolverCases.h, the set FastSolverTest
// samples), each solved by both with max_iter 1, 2, 3, 5 and 10 from the Ocp's initial guess.
// Prints, per iteration limit, the share of cases where the fast solver ends at an equal or lower
// cost, the geometric mean of fast / Ipopt cost and the mean iterations used.
// Usage: mpct_cold_starts [cases per example, default 180] [seed, default 29]
#include "SolverCases.h"
#include "solver/FastSolver.h"
#include "solver/IpoptSolver.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace mpct;

int main(int argc, char** argv)
{
    const int count = argc > 1 ? std::atoi(argv[1]) : 180;
    const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 29;
    test::ColdStartComparison compare;
    std::printf("| example | max_iter | fast <= Ipopt | geomean fast / Ipopt | Ipopt iterations | fast iterations |\n");
    std::printf("|---|---:|---:|---:|---:|---:|\n");
    for (const char* ex : {"pvtol.toml", "cstr.toml"}) {
        const auto cases = test::coldStarts(ex, count, seed);
        for (int iters : {1, 2, 3, 5, 10}) {
            int better = 0;
            double logRatio = 0, itA = 0, itB = 0;
            for (const test::SolveCase& c : cases) {
                const auto pair = compare.solve(c, iters);
                const SolveResult &a = pair.ipopt, &b = pair.fast;
                better += pair.fastNoWorse();
                logRatio += std::log(std::max(b.cost, 1e-300) / std::max(a.cost, 1e-300));
                itA += a.stats.work.iterations;
                itB += b.stats.work.iterations;
                if (std::getenv("MPCT_DEBUG_COMPARE"))
                    std::printf("  %s it %d %s: ipopt %.6g fast %.6g\n", ex, iters, c.pi.str().c_str(), a.cost, b.cost);
            }
            const double n = static_cast<double>(cases.size());
            std::printf("| %s | %d | %.1f %% | %.3f | %.2f | %.2f |\n", ex, iters, 100.0 * better / n,
                        std::exp(logRatio / n), itA / n, itB / n);
            std::fflush(stdout);
        }
    }
    return 0;
}
