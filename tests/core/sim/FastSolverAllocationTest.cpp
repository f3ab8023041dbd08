// The fast solver's iteration loop allocates nothing: a solve allowed 2 iterations and one
// allowed 10 make exactly as many heap allocations. Counts every malloc of this process (Eigen
// allocates with malloc, operator new ends there too) by interposing glibc's: a test
// executable of its own for that reason. Under AddressSanitizer, which owns malloc, through its
// allocation hook instead.
#include "../TestProblems.h"
#include "solver/FastSolver.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_allocations{0};
}

#if defined(__SANITIZE_ADDRESS__) || defined(__has_feature) && __has_feature(address_sanitizer)
// <sanitizer/allocator_interface.h>, which GCC does not install
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*)(const volatile void*, size_t),
                                                         void (*)(const volatile void*));
namespace {
void countAllocation(const volatile void*, size_t) { g_allocations.fetch_add(1, std::memory_order_relaxed); }
void ignoreFree(const volatile void*) {}
// Both hooks are needed, or none is installed.
const int g_hooked = __sanitizer_install_malloc_and_free_hooks(countAllocation, ignoreFree);
} // namespace
#else
extern "C" void* __libc_malloc(std::size_t);
extern "C" void* malloc(std::size_t n)
{
    g_allocations.fetch_add(1, std::memory_order_relaxed);
    return __libc_malloc(n);
}
#endif

using namespace mpct;

TEST(FastSolver, IterationLoopIsAllocationFree)
{
    auto m = test::example("pvtol.toml");
    DesignVector pi = DesignVector::parse("kappa=3,mu_d=1,N_pred=12,n_ctr=5,rho_f=50,rho_cstr=1e5,max_iter=20");
    Ocp ocp(m, pi);
    auto ws = ocp.makeWorkspace();
    std::vector<double> x0{1, -1, 2.0, 0, 0, 0.5}, p{0.04, 1.0}, q{0, 0, 0.5, M_PI};
    OcpContext ctx{x0.data(), p.data(), q.data()};
    FastSolver solver;
    auto mem = solver.makeMemory();
    ModelClock clock;
    auto count = [&](int iters, int& done) {
        SolverOptions o;
        o.maxIter = iters;
        o.tol = 1e-14;
        const long before = g_allocations.load();
        SolveResult r = solver.solve(ocp, ctx, *ws, *mem, ocp.initialGuess(), o, clock);
        done = r.stats.work.iterations;
        return g_allocations.load() - before;
    };
    int itWarm = 0, it2 = 0, it10 = 0;
    count(10, itWarm); // first solve of this size: buffers are sized here
    const long a2 = count(2, it2);
    const long a10 = count(10, it10);
    ASSERT_EQ(it2, 2);
    ASSERT_GT(it10, 2);
    EXPECT_EQ(a10, a2) << "allocations grew with the number of iterations";
    EXPECT_GT(a2, 0) << "the counter counts nothing: malloc is not interposed";
}
