// The fast solver's inner pieces against hand-checkable answers: the Cholesky factor after a
// deletion or an append equals a fresh factor of the changed matrix, and the projected Newton box
// QP ends at a point that satisfies the QP's optimality conditions. The C file is included with
// static linkage (MPCT_FAST_API, as the exported controller does) to reach its static functions.
#define MPCT_FAST_API static
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
extern "C" {
#include "solver/mpct_fast_solver.c"
}
#pragma GCC diagnostic pop

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace {

// A random symmetric positive definite n x n matrix (column-major), condition about 1e3.
std::vector<double> spd(int n, std::mt19937_64& rng)
{
    std::normal_distribution<double> N(0.0, 1.0);
    std::vector<double> G(n * n), A(n * n, 0.0);
    for (double& g : G)
        g = N(rng);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            double s = i == j ? 1e-3 * n : 0.0;
            for (int k = 0; k < n; ++k)
                s += G[i + k * n] * G[j + k * n];
            A[i + j * n] = s;
        }
    return A;
}

// The factor of A's rows and columns `rows`, in that order, stored with leading dimension ld.
std::vector<double> freshFactor(const std::vector<double>& A, int n, const std::vector<int>& rows, int ld)
{
    const int m = static_cast<int>(rows.size());
    std::vector<double> L(ld * ld, 0.0);
    for (int b = 0; b < m; ++b)
        for (int a = b; a < m; ++a)
            L[a + b * ld] = A[rows[a] + rows[b] * n];
    EXPECT_TRUE(mpct_fast_cholesky(m, ld, L.data()));
    return L;
}

double lowerDistance(const std::vector<double>& L1, const std::vector<double>& L2, int m, int ld)
{
    double d = 0.0;
    for (int j = 0; j < m; ++j)
        for (int i = j; i < m; ++i)
            d = std::max(d, std::fabs(L1[i + j * ld] - L2[i + j * ld]));
    return d;
}

} // namespace

TEST(BoxQp, FactorAfterDeletionsAndAppendsEqualsAFreshFactor)
{
    std::mt19937_64 rng(11);
    const int n = 14;
    for (int trial = 0; trial < 20; ++trial) {
        const std::vector<double> A = spd(n, rng);
        std::vector<int> rows;
        for (int i = 0; i < 10; ++i)
            rows.push_back(i);
        std::vector<double> L = freshFactor(A, n, rows, n);
        std::vector<double> x(n);
        // Delete the first, a middle and the last row, then append three others.
        for (int p : {0, 4, -1}) {
            if (p < 0)
                p = static_cast<int>(rows.size()) - 1;
            mpct_fast_cholesky_delete(static_cast<int>(rows.size()), n, L.data(), p, x.data());
            rows.erase(rows.begin() + p);
            const std::vector<double> F = freshFactor(A, n, rows, n);
            EXPECT_LT(lowerDistance(L, F, static_cast<int>(rows.size()), n), 1e-10) << "delete " << p;
        }
        for (int j : {12, 0, 13}) {
            const int m = static_cast<int>(rows.size());
            for (int a = 0; a < m; ++a)
                x[a] = A[rows[a] + j * n];
            x[m] = A[j + j * n];
            ASSERT_TRUE(mpct_fast_cholesky_append(m, n, L.data(), x.data()));
            rows.push_back(j);
            const std::vector<double> F = freshFactor(A, n, rows, n);
            EXPECT_LT(lowerDistance(L, F, m + 1, n), 1e-10) << "append " << j;
        }
    }
    // A row that repeats one already factored makes the matrix singular: refused, not a NaN.
    const std::vector<double> A = spd(4, rng);
    std::vector<double> L = freshFactor(A, 4, {0, 1}, 4), a = {A[0], A[1], A[0]};
    EXPECT_FALSE(mpct_fast_cholesky_append(2, 4, L.data(), a.data()));
}

TEST(BoxQp, ProjectedNewtonSolvesRandomBoxQps)
{
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    int solved = 0, someActive = 0, withUpdates = 0;
    const int cases = 400;
    for (int c = 0; c < cases; ++c) {
        const int n = 4 + c % 37; // up to 40 variables, as the OCPs of the examples
        // Half steep (many bounds active), half mild (a few: the face changes by a few variables).
        const double steep = c % 2 ? 10.0 * n : 0.3;
        std::vector<double> H = spd(n, rng), B(n, 0.0), g(n), dl(n), du(n);
        for (int i = 0; i < n; ++i) {
            g[i] = steep * U(rng);
            dl[i] = -0.5 - 0.5 * std::fabs(U(rng));
            du[i] = 0.5 + 0.5 * std::fabs(U(rng));
        }
        std::vector<double> d(n), qg(n), s(n), dt(n), Bdt(n), mark(n), F(n * n);
        std::vector<int> freeIdx(n);
        mpct_fast_work work{};
        const double decrease =
            mpct_fast_box_qp(n, H.data(), B.data(), g.data(), dl.data(), du.data(), d.data(), qg.data(), s.data(),
                             dt.data(), Bdt.data(), mark.data(), F.data(), freeIdx.data(), &work);
        ASSERT_GE(decrease, 0.0);
        // The decrease returned is the model's at the point returned.
        double q = 0.0;
        for (int i = 0; i < n; ++i) {
            double Hd = 0.0;
            for (int j = 0; j < n; ++j)
                Hd += H[i + j * n] * d[j];
            q += g[i] * d[i] + 0.5 * d[i] * Hd;
            EXPECT_GE(d[i], dl[i]);
            EXPECT_LE(d[i], du[i]);
        }
        EXPECT_NEAR(-q, decrease, 1e-9 * std::max(1.0, decrease));
        // Optimality (KKT): the model's gradient vanishes on free variables and pushes bound ones
        // outward; measured as the projected gradient step, relative to the gradient's size.
        double kkt = 0.0, gmax = 0.0;
        int active = 0;
        for (int i = 0; i < n; ++i) {
            double grad = g[i];
            for (int j = 0; j < n; ++j)
                grad += H[i + j * n] * d[j];
            kkt = std::max(kkt, std::fabs(std::clamp(d[i] - grad, dl[i], du[i]) - d[i]));
            gmax = std::max(gmax, std::fabs(g[i]));
            active += d[i] == dl[i] || d[i] == du[i];
        }
        solved += kkt <= 1e-9 * gmax;
        EXPECT_GE(work.qp_steps, work.factorisations);
        EXPECT_LE(work.qp_steps, MPCT_FAST_QP_ITERATIONS);
        // From d = 0 every variable starts free: a solution with bounds active took more than
        // one face; one factorisation for several steps means the factor was updated.
        if (c % 2 == 0 && active > 0 && kkt <= 1e-9 * gmax) {
            ++someActive;
            withUpdates += work.factorisations == 1 && work.qp_steps > 1;
        }
    }
    // The step count is bounded (MPCT_FAST_QP_ITERATIONS), so a QP may end inexact; on these
    // it rarely does. The mild ones change the face by a few variables, and almost all are solved
    // with one factorisation and updates after it (146 of 150 at the time of writing).
    EXPECT_GE(solved, cases * 9 / 10) << solved << " of " << cases;
    EXPECT_GE(someActive, cases / 4);
    EXPECT_GE(10 * withUpdates, 9 * someActive) << withUpdates << " of " << someActive;
}

namespace {

// J(z) = (z - a)^2 with a Hessian 2 s that is too small when s < 1: the model's step from 0 is
// a / s (damped by 1 + lambda, lambda = 1e-3 at the start).
struct Parabola {
    double a, s;
};

double parabolaEvaluate(void* user, const double* z, double* grad, double* hess)
{
    const Parabola& p = *static_cast<const Parabola*>(user);
    grad[0] = 2.0 * (z[0] - p.a);
    hess[0] = 2.0 * p.s;
    return (z[0] - p.a) * (z[0] - p.a);
}

double parabolaCost(void* user, const double* z)
{
    const Parabola& p = *static_cast<const Parabola*>(user);
    return (z[0] - p.a) * (z[0] - p.a);
}

} // namespace

// A full step that decreases J by less than a quarter of the model's promise is compared with
// the half step. With s = 0.55 the step to about 1.82 a is accepted (J from a^2 to 0.67 a^2,
// against a predicted 1.82 a^2) and the half step, J = 0.008 a^2, is taken; with s = 0.9 the full
// step keeps 89 % of its promise and stands, without the extra evaluation.
TEST(FastSolverLineSearch, APoorlyPredictedFullStepIsComparedWithTheHalfStep)
{
    for (double s : {0.55, 0.9}) {
        Parabola p{1.0, s};
        const mpct_fast_problem problem{parabolaEvaluate, parabolaCost, nullptr, &p};
        const double lo = -10.0, hi = 10.0;
        double z = 0.0, J = 0.0;
        std::vector<double> memory(MPCT_FAST_MEMORY_DOUBLES(1));
        int freeIdx[1];
        mpct_fast_work work{};
        const char* message = nullptr;
        // n at run time: with the constant 1 inlined, GCC's -Warray-bounds follows face changes
        // that one variable cannot make.
        volatile int n = 1;
        const mpct_fast_status status =
            mpct_fast_solve(&problem, n, &lo, &hi, &z, &J, 1, 1e-12, memory.data(), freeIdx, &work, &message);
        EXPECT_EQ(status, MPCT_FAST_MAX_ITERATIONS) << message;
        const double full = p.a / (s * (1.0 + 1e-3));
        EXPECT_NEAR(z, s < 0.6 ? 0.5 * full : full, 1e-9) << "s = " << s;
        EXPECT_EQ(J, parabolaCost(&p, &z));
        // The one iteration is the last the limit allows: its trial costs J alone, and the half
        // step one more.
        EXPECT_EQ(work.hessian_evaluations, 1);
        EXPECT_EQ(work.cost_evaluations, s < 0.6 ? 2 : 1) << "s = " << s;
    }
}

// The damping's floor: a variable steps at most half its range per iteration. J = (z - 8)^2 on
// [-10, 10] (an exact model, s = 1) from the lower bound: the Newton step (18) would end at the
// minimum; with the floor B = 2 |g| / 20 - H = 1.6 it is 36 / (2 + 1.6 + lambda 2), just under 10.
// That costs this one-variable case an iteration: the floor is for cold starts, where a variable
// of little curvature would otherwise swing across its box. It relaxes as lambda falls after
// good steps (and is 0 once |g| is below H times half the range), so the solve still converges
// as Gauss-Newton does.
TEST(FastSolverDamping, EachVariableStepsAtMostHalfItsRange)
{
    Parabola p{8.0, 1.0};
    const mpct_fast_problem problem{parabolaEvaluate, parabolaCost, nullptr, &p};
    const double lo = -10.0, hi = 10.0;
    std::vector<double> memory(MPCT_FAST_MEMORY_DOUBLES(1));
    int freeIdx[1];
    const char* message = nullptr;
    volatile int n = 1; // as above
    double z = lo, J = 0.0;
    mpct_fast_work work{};
    EXPECT_EQ(mpct_fast_solve(&problem, n, &lo, &hi, &z, &J, 1, 1e-12, memory.data(), freeIdx, &work, &message),
              MPCT_FAST_MAX_ITERATIONS)
        << message;
    EXPECT_NEAR(z, lo + 36.0 / (2.0 + 1.6 + 1e-3 * 2.0), 1e-9);
    z = lo;
    EXPECT_EQ(mpct_fast_solve(&problem, n, &lo, &hi, &z, &J, 20, 1e-10, memory.data(), freeIdx, &work, &message),
              MPCT_FAST_CONVERGED)
        << message;
    EXPECT_NEAR(z, 8.0, 1e-9);
    EXPECT_LE(work.iterations, 4);
}
