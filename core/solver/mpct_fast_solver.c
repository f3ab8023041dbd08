/* \file mpct_fast_solver.c
   Projected Gauss-Newton / Levenberg-Marquardt on a box (FastSolver.h explains the method).
   Plain loops in a fixed order: every sum runs from the first index to the last, so that any C
   compiler that does not contract or reassociate gives the same bits. */
#include "solver/mpct_fast_solver.h"

#include <math.h>

/* A predicted decrease below this share of |J| cannot be told from rounding in J (a sum of a few
   hundred terms, each rounded to 1.1e-16). */
#define MPCT_FAST_MEASURABLE 1e-13

static double mpct_fast_max(double a, double b) { return a < b ? b : a; }
static double mpct_fast_min(double a, double b) { return b < a ? b : a; }

static double mpct_fast_dot(int n, const double* a, const double* b)
{
    double s = 0.0;
    int i;
    for (i = 0; i < n; ++i)
        s += a[i] * b[i];
    return s;
}

/* out = H v, H column-major n x n; each entry summed over the columns in order. */
static void mpct_fast_gemv(int n, const double* H, const double* v, double* out)
{
    int i, j;
    for (i = 0; i < n; ++i) {
        double s = 0.0;
        for (j = 0; j < n; ++j)
            s += H[i + j * n] * v[j];
        out[i] = s;
    }
}

static void mpct_fast_project(int n, double* v, const double* lo, const double* hi)
{
    int i;
    for (i = 0; i < n; ++i)
        v[i] = mpct_fast_min(mpct_fast_max(v[i], lo[i]), hi[i]);
}

/* max_i |a_i - b_i| */
static double mpct_fast_distance(int n, const double* a, const double* b)
{
    double d = 0.0;
    int i;
    for (i = 0; i < n; ++i)
        d = mpct_fast_max(d, fabs(a[i] - b[i]));
    return d;
}

static int mpct_fast_finite(int n, const double* v)
{
    int i;
    for (i = 0; i < n; ++i)
        if (!isfinite(v[i]))
            return 0;
    return 1;
}

/* In place Cholesky A = L L' of the leading m x m block of A (leading dimension ld), lower
   triangle; 0 if A is not numerically positive definite. */
static int mpct_fast_cholesky(int m, int ld, double* A)
{
    int i, j, k;
    for (j = 0; j < m; ++j) {
        double d = A[j + j * ld];
        for (k = 0; k < j; ++k)
            d -= A[j + k * ld] * A[j + k * ld];
        if (!(d > 0.0))
            return 0;
        d = sqrt(d);
        A[j + j * ld] = d;
        for (i = j + 1; i < m; ++i) {
            double s = A[i + j * ld];
            for (k = 0; k < j; ++k)
                s -= A[i + k * ld] * A[j + k * ld];
            A[i + j * ld] = s / d;
        }
    }
    return 1;
}

/* b := (L L')^{-1} b */
static void mpct_fast_cholesky_solve(int m, int ld, const double* L, double* b)
{
    int i, k;
    for (i = 0; i < m; ++i) {
        double s = b[i];
        for (k = 0; k < i; ++k)
            s -= L[i + k * ld] * b[k];
        b[i] = s / L[i + i * ld];
    }
    for (i = m - 1; i >= 0; --i) {
        double s = b[i];
        for (k = i + 1; k < m; ++k)
            s -= L[k + i * ld] * b[k];
        b[i] = s / L[i + i * ld];
    }
}

MPCT_FAST_API mpct_fast_status mpct_fast_solve(const mpct_fast_problem* pb, int n, const double* lo, const double* hi,
                                               double* z, double* cost, int max_iter, double tol, double* memory,
                                               int* free_idx, mpct_fast_work* w, const char** message)
{
    const size_t nn = (size_t)n * (size_t)n;
    double* g = memory;
    double* gTrial = g + n;
    double* d = gTrial + n;
    double* trial = d + n;
    double* best = trial + n;
    double* gFree = best + n;
    double* dFree = gFree + n;
    double* step = dFree + n;
    double* Hstep = step + n;
    double* zc = Hstep + n; /* the iterate (z receives the best point at the end) */
    double* H = zc + n;
    double* HTrial = H + nn;
    double* Hff = HTrial + nn;
    double lambda = 1e-3; /* Levenberg-Marquardt damping, per solve */
    double J, bestJ, Jt;
    int i, a, b, fuseFirstTrial = 1;
    mpct_fast_status status = MPCT_FAST_MAX_ITERATIONS;
    const char* why = "";

    w->iterations = w->cost_evaluations = w->hessian_evaluations = w->factorisations = 0;
    for (i = 0; i < n; ++i)
        zc[i] = mpct_fast_min(mpct_fast_max(z[i], lo[i]), hi[i]);

    J = pb->evaluate(pb->user, zc, g, H);
    ++w->hessian_evaluations;
    bestJ = J;
    for (i = 0; i < n; ++i)
        best[i] = zc[i];
    if (!isfinite(J) || !mpct_fast_finite(n, g)) {
        status = MPCT_FAST_EVALUATION_ERROR;
        why = "the cost or its gradient is not finite at the initial point";
    }

    while (status == MPCT_FAST_MAX_ITERATIONS) {
        int nf = 0, accepted = 0, haveDerivatives = 0, firstAttempt = 0, stalled = 0, attempt;
        double scale = 1e-12;
        const double atBound = 1e-12;

        /* Converged? (projected gradient, scaled like Ipopt's relative tolerance) */
        for (i = 0; i < n; ++i)
            trial[i] = zc[i] - g[i];
        mpct_fast_project(n, trial, lo, hi);
        if (mpct_fast_distance(n, trial, zc) <= tol * mpct_fast_max(1.0, fabs(J))) {
            status = MPCT_FAST_CONVERGED;
            break;
        }
        if (w->iterations >= max_iter)
            break;
        ++w->iterations;

        /* Free variables: not at a bound that the gradient pushes against. */
        for (i = 0; i < n; ++i) {
            const int lower = zc[i] <= lo[i] + atBound * mpct_fast_max(1.0, fabs(lo[i])) && g[i] > 0;
            const int upper = zc[i] >= hi[i] - atBound * mpct_fast_max(1.0, fabs(hi[i])) && g[i] < 0;
            if (!lower && !upper)
                free_idx[nf++] = i;
        }
        for (a = 0; a < nf; ++a)
            gFree[a] = g[free_idx[a]];
        for (a = 0; a < nf; ++a)
            scale = mpct_fast_max(scale, fabs(H[free_idx[a] + free_idx[a] * n]));

        /* Levenberg-Marquardt on the free variables: (H_FF + lambda D) d = -g_F, D the diagonal
           of H_FF. lambda adapts to how well the Gauss-Newton model predicted the decrease,
           which keeps steps sensible far from the optimum (cold starts, stiff penalties).
           While first trials keep being accepted, the first trial is evaluated with its
           derivatives, which are then the next iteration's at no extra cost; after a rejection
           the first trial costs only J again (the penalty kinks make runs of rejections). */
        Jt = J;
        for (attempt = 0; attempt < 25 && nf > 0; ++attempt) {
            double predicted;
            for (b = 0; b < nf; ++b)
                for (a = 0; a < nf; ++a)
                    Hff[a + b * n] = H[free_idx[a] + free_idx[b] * n];
            for (a = 0; a < nf; ++a)
                Hff[a + a * n] += lambda * mpct_fast_max(Hff[a + a * n], 1e-9 * scale) + 1e-14 * scale;
            ++w->factorisations;
            if (!mpct_fast_cholesky(nf, n, Hff)) {
                lambda = mpct_fast_max(lambda * 10, 1e-6);
                continue;
            }
            for (a = 0; a < nf; ++a)
                dFree[a] = -gFree[a];
            mpct_fast_cholesky_solve(nf, n, Hff, dFree);
            for (i = 0; i < n; ++i)
                d[i] = 0.0;
            for (a = 0; a < nf; ++a)
                d[free_idx[a]] = dFree[a];
            for (i = 0; i < n; ++i)
                trial[i] = zc[i] + d[i];
            mpct_fast_project(n, trial, lo, hi);
            for (i = 0; i < n; ++i)
                step[i] = trial[i] - zc[i];
            mpct_fast_gemv(n, H, step, Hstep);
            predicted = -(mpct_fast_dot(n, g, step) + 0.5 * mpct_fast_dot(n, step, Hstep));
            haveDerivatives = attempt == 0 && fuseFirstTrial;
            if (haveDerivatives) {
                Jt = pb->evaluate(pb->user, trial, gTrial, HTrial);
                ++w->hessian_evaluations;
            } else {
                Jt = pb->cost(pb->user, trial);
                ++w->cost_evaluations;
            }
            if (isfinite(Jt) && Jt < J && predicted > 0) {
                /* A good prediction lowers the damping: fast (/20) while steps keep being
                   accepted at the first try (the trials that carry their derivatives), gently
                   (/3) just after retries, where the model was wrong a moment ago. Over 720
                   seeded cold starts (PVTOL, CSTR, 5 and 10 iterations) this ends at an equal or
                   lower cost than Ipopt in 68-72 % of the cases, against 62-67 % with /3 always,
                   and with no more evaluations; /20 always reaches 72-76 % but retries so often
                   near the optimum that a solve takes 18 % longer. */
                const double rho = (J - Jt) / predicted;
                if (rho > 0.75)
                    lambda = mpct_fast_max(lambda / (haveDerivatives ? 20.0 : 3.0), 1e-12);
                else if (rho < 0.25)
                    lambda *= 2;
                accepted = 1;
                firstAttempt = attempt == 0;
                break;
            }
            mpct_fast_gemv(n, H, d, Hstep); /* the step before projection onto the bounds */
            if (-(mpct_fast_dot(n, g, d) + 0.5 * mpct_fast_dot(n, d, Hstep)) <=
                MPCT_FAST_MEASURABLE * mpct_fast_max(1.0, fabs(J))) {
                /* Rejected, and the model promised less than J can resolve even before the
                   projection: more damping only shrinks the promise. Either the gradient is at
                   the level of rounding (a stationary point to the precision of J) or a step this
                   small could not show a decrease anyway. */
                stalled = 1;
                break;
            }
            lambda = mpct_fast_min(mpct_fast_max(lambda * 3, 1e-6), 1e12);
        }
        fuseFirstTrial = accepted && firstAttempt;
        if (stalled) {
            status = MPCT_FAST_CONVERGED;
            break;
        }
        if (!accepted) {
            /* Projected gradient step with Armijo backtracking. */
            double t = 1.0 / mpct_fast_max(1.0, scale);
            int ls;
            haveDerivatives = 0;
            for (ls = 0; ls < 40 && !accepted; ++ls, t *= 0.5) {
                for (i = 0; i < n; ++i)
                    trial[i] = zc[i] - t * g[i];
                mpct_fast_project(n, trial, lo, hi);
                Jt = pb->cost(pb->user, trial);
                ++w->cost_evaluations;
                for (i = 0; i < n; ++i)
                    step[i] = trial[i] - zc[i];
                /* Strictly lower: an "accepted" step that leaves J where it was is no progress. */
                accepted = isfinite(Jt) && Jt < J && Jt <= J + 1e-4 * mpct_fast_dot(n, g, step);
            }
        }
        if (!accepted) {
            if (mpct_fast_distance(n, trial, zc) < 1e-14) {
                status = MPCT_FAST_CONVERGED;
            } else {
                status = MPCT_FAST_FAILED;
                why = "no descent step found";
            }
            break;
        }
        for (i = 0; i < n; ++i)
            zc[i] = trial[i];
        if (haveDerivatives) {
            double* t;
            J = Jt;
            t = g;
            g = gTrial;
            gTrial = t;
            t = H;
            H = HTrial;
            HTrial = t;
        } else {
            J = pb->evaluate(pb->user, zc, g, H);
            ++w->hessian_evaluations;
        }
        if (!isfinite(J) || !mpct_fast_finite(n, g)) {
            status = MPCT_FAST_EVALUATION_ERROR;
            why = "the cost or its gradient is not finite";
            break;
        }
        if (J < bestJ) {
            bestJ = J;
            for (i = 0; i < n; ++i)
                best[i] = zc[i];
        }
        if (pb->stop && pb->stop(pb->user, w)) {
            status = MPCT_FAST_STOPPED;
            break;
        }
    }
    for (i = 0; i < n; ++i)
        z[i] = best[i];
    *cost = bestJ;
    if (message)
        *message = why;
    return status;
}
