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

/* L := the Cholesky factor of L L' + x x' (m x m, leading dimension ld); x is overwritten. The
   rotations of LINPACK's dchud: O(m^2), and stable (an update, never a downdate). */
static void mpct_fast_cholesky_update(int m, int ld, double* L, double* x)
{
    int i, k;
    for (k = 0; k < m; ++k) {
        const double lkk = L[k + k * ld], r = sqrt(lkk * lkk + x[k] * x[k]), c = r / lkk, s = x[k] / lkk;
        L[k + k * ld] = r;
        for (i = k + 1; i < m; ++i) {
            L[i + k * ld] = (L[i + k * ld] + s * x[i]) / c;
            x[i] = c * x[i] - s * L[i + k * ld];
        }
    }
}

/* Removes row and column p from the matrix whose m x m Cholesky factor is L: the rows and columns
   after p move up and left by one, and the block after p absorbs p's column (A_33 = L_31 L_31' +
   l_32 l_32' + L_33 L_33', so the new trailing factor is L_33 updated by l_32). x: scratch [m]. */
static void mpct_fast_cholesky_delete(int m, int ld, double* L, int p, double* x)
{
    int i, j;
    for (i = p + 1; i < m; ++i)
        x[i - p - 1] = L[i + p * ld];
    for (j = 0; j < m - 1; ++j) {
        const int oj = j < p ? j : j + 1;
        for (i = j < p ? p : j; i < m - 1; ++i)
            L[i + j * ld] = L[i + 1 + oj * ld];
    }
    mpct_fast_cholesky_update(m - 1 - p, ld, L + p + p * ld, x);
}

/* Appends row and column a (a[0..m-1] against the factored rows, a[m] the diagonal) to the matrix
   whose m x m Cholesky factor is L: the new row is L^{-1} a, its pivot sqrt(a_mm - |L^{-1} a|^2).
   0 when that pivot is lost to cancellation (below 1e-10 of a_mm): the caller factors afresh. */
static int mpct_fast_cholesky_append(int m, int ld, double* L, const double* a)
{
    int i, k;
    double d = a[m];
    for (i = 0; i < m; ++i) {
        double s = a[i];
        for (k = 0; k < i; ++k)
            s -= L[i + k * ld] * L[m + k * ld];
        L[m + i * ld] = s / L[i + i * ld];
        d -= L[m + i * ld] * L[m + i * ld];
    }
    if (!(d > 1e-10 * a[m]))
        return 0;
    L[m + m * ld] = sqrt(d);
    return 1;
}

/* dt = P(d + t s) for t = 1, 1/2, 1/4, ... until q decreases by at least 1e-4 of its first-order
   prediction qg'(dt - d) (Armijo along the projection arc); returns q(dt), or q itself when 30
   halvings found no decrease. *clamped tells whether the accepted point was cut by the box.
   q(dt) = q + qg'r + r'Br / 2 with r = dt - d = t s + c, c nonzero only where the box cut
   (usually a few components): r'Br = t^2 s'Bs + 2 t c'Bs + c'Bc costs one product with B for
   the whole search instead of one per halving. The components of s that push a variable already
   on its bound outward are set to 0 first: the projection keeps such a variable where it is for
   every t, and on a cold start most of them would otherwise count as cut in every halving
   (O(n) each). Bs: scratch [n]. */
static double mpct_fast_arc_search(int n, const double* H, const double* B, const double* dl, const double* du,
                                   const double* d, double q, const double* qg, double* s, double* dt, double* Bs,
                                   double* t, int* clamped)
{
    int i, j, ls;
    double sBs;
    for (i = 0; i < n; ++i)
        if ((d[i] <= dl[i] && s[i] < 0) || (d[i] >= du[i] && s[i] > 0))
            s[i] = 0.0;
    mpct_fast_gemv(n, H, s, Bs);
    for (i = 0; i < n; ++i)
        Bs[i] += B[i] * s[i];
    sBs = mpct_fast_dot(n, s, Bs);
    for (*t = 1.0, ls = 0; ls < 30; ++ls, *t *= 0.5) {
        double slope = 0.0, cBs = 0.0, cBc = 0.0, qt;
        *clamped = 0;
        for (i = 0; i < n; ++i) {
            const double v = d[i] + *t * s[i];
            dt[i] = mpct_fast_min(mpct_fast_max(v, dl[i]), du[i]);
            *clamped = *clamped || dt[i] != v;
            slope += qg[i] * (dt[i] - d[i]);
        }
        if (*clamped)
            for (i = 0; i < n; ++i) {
                const double vi = d[i] + *t * s[i], ci = dt[i] - vi;
                if (dt[i] == vi)
                    continue;
                cBs += ci * Bs[i];
                cBc += ci * ci * B[i];
                for (j = 0; j < n; ++j) {
                    const double vj = d[j] + *t * s[j];
                    if (dt[j] != vj)
                        cBc += ci * H[i + j * n] * (dt[j] - vj);
                }
            }
        qt = q + slope + 0.5 * (*t * *t * sBs + 2.0 * *t * cBs + cBc);
        if (qt < q && qt <= q + 1e-4 * slope)
            return qt;
    }
    return q;
}

/* The damped Gauss-Newton model q(d) = g'd + d'(H + diag(B))d / 2 minimised over the box
   dl <= d <= du (dl <= 0 <= du) by Bertsekas' projected Newton method (SIAM J. Control Optim.
   20(2), 1982): the variables within eps of a bound that the model's gradient pushes outward
   move along that gradient (onto the bound), the others take the Newton step of their block,
   and the step backtracks along its projection onto the box (Armijo on q, which needs no
   evaluation of J). eps is the size of the projected gradient, at most 1e-3 of the variable's
   range: without it a variable next to its bound stays free while its Newton step runs into
   the bound, the arc search halves until nothing moves, and the solve stopped as if converged
   (a CSTR case of FastSolverTest); a larger eps (1e-2) or none changes the cold-start figures
   by a point or two.
   Should the Newton arc find no decrease (a nearly singular block), a projected gradient step
   is taken instead, so the result decreases q whenever d = 0 is not stationary. A full Newton
   step inside the box on an unchanged face solves the QP. At most MPCT_FAST_QP_ITERATIONS steps,
   so the work per call is bounded and the QP may be solved inexactly (the predicted decrease is
   still exact for the d returned). The free block is factored once, at the first step; later
   steps update its factor for the few variables that leave or enter the face (O(nf^2) each),
   and factor afresh only when more than a third of the block changed, so a step costs about as
   much as two products with H. With a factorisation per step (as this QP first did), 12 steps
   made a paper-scale study's solver time 65 % longer than 4; updated, 12 cost what 4 did, and
   the 720 cold starts of bench/ColdStarts.cpp end at or below Ipopt's cost in 90.7 % of the
   cases against 88.1 % with 4 (24 steps: 90.4 %). Returns the predicted decrease -q(d) (d in
   `d`), or -1 when a factorisation fails. Counts its steps and fresh factorisations in w.
   Scratch: qg, s, dt, Bdt [n], mark [n] (the face), F [n x n] (the factor, in free_idx's order). */
#define MPCT_FAST_QP_ITERATIONS 12
static double mpct_fast_box_qp(int n, const double* H, const double* B, const double* g, const double* dl,
                               const double* du, double* d, double* qg, double* s, double* dt, double* Bdt,
                               double* mark, double* F, int* free_idx, mpct_fast_work* w)
{
    int i, a, b, it, faceSolved = 0, nf = 0, factored = 0;
    double q = 0.0;
    for (i = 0; i < n; ++i) {
        d[i] = 0.0;
        mark[i] = -1.0;
    }
    for (it = 0; it < MPCT_FAST_QP_ITERATIONS; ++it) {
        int leaving = 0, entering = 0, clamped = 0;
        double t = 1.0, qt, eps = 0.0;
        mpct_fast_gemv(n, H, d, qg);
        for (i = 0; i < n; ++i) {
            qg[i] += B[i] * d[i] + g[i];
            eps = mpct_fast_max(eps, fabs(mpct_fast_min(mpct_fast_max(d[i] - qg[i], dl[i]), du[i]) - d[i]));
        }
        if (eps == 0.0)
            break; /* stationary: d solves the QP */
        /* The face: mark 1 free and factored, 0 fixed, 2 free but not yet in the factor. */
        for (i = 0; i < n; ++i) {
            const double e = mpct_fast_min(eps, 1e-3 * (du[i] - dl[i]));
            const int atLower = d[i] <= dl[i] + e && qg[i] > 0, atUpper = d[i] >= du[i] - e && qg[i] < 0;
            if (atLower || atUpper) {
                leaving += mark[i] == 1.0;
                mark[i] = 0.0;
            } else if (mark[i] != 1.0) {
                ++entering;
                mark[i] = 2.0;
            }
        }
        /* The last step minimised q on its face and the face is unchanged: every fixed variable
           still pushes outward, so d solves the QP. */
        if (faceSolved && leaving == 0 && entering == 0)
            break;
        ++w->qp_steps;
        /* The free block's factor: updated when at most a third of it leaves or enters the face
           (O(nf^2) per variable), factored afresh (nf^3 / 6) at the first step or otherwise. */
        if (factored && 3 * (leaving + entering) <= nf) {
            for (a = nf - 1; a >= 0; --a)
                if (mark[free_idx[a]] == 0.0) {
                    mpct_fast_cholesky_delete(nf, n, F, a, dt);
                    for (b = a; b < nf - 1; ++b)
                        free_idx[b] = free_idx[b + 1];
                    --nf;
                }
            for (i = 0; i < n && factored; ++i)
                if (mark[i] == 2.0) {
                    for (a = 0; a < nf; ++a)
                        dt[a] = H[free_idx[a] + i * n];
                    dt[nf] = H[i + i * n] + B[i];
                    factored = mpct_fast_cholesky_append(nf, n, F, dt);
                    mark[i] = 1.0;
                    free_idx[nf++] = i;
                }
        } else
            factored = 0;
        if (!factored) {
            nf = 0;
            for (i = 0; i < n; ++i)
                if (mark[i] != 0.0) {
                    mark[i] = 1.0;
                    free_idx[nf++] = i;
                }
            for (b = 0; b < nf; ++b)
                for (a = b; a < nf; ++a)
                    F[a + b * n] = H[free_idx[a] + free_idx[b] * n];
            for (a = 0; a < nf; ++a)
                F[a + a * n] += B[free_idx[a]];
            ++w->factorisations;
            if (!mpct_fast_cholesky(nf, n, F))
                return -1.0;
            factored = 1;
        }
        for (i = 0; i < n; ++i)
            s[i] = -qg[i]; /* the fixed variables: along the gradient, onto their bound */
        if (nf > 0) {
            /* Newton step on the free variables: B_FF s_F = -qg_F. */
            for (a = 0; a < nf; ++a)
                dt[a] = -qg[free_idx[a]];
            mpct_fast_cholesky_solve(nf, n, F, dt);
            for (a = 0; a < nf; ++a)
                s[free_idx[a]] = dt[a];
        }
        qt = mpct_fast_arc_search(n, H, B, dl, du, d, q, qg, s, dt, Bdt, &t, &clamped);
        if (!(qt < q)) {
            /* Projected gradient step, scaled by the curvature along the gradient. */
            double gBg;
            mpct_fast_gemv(n, H, qg, Bdt);
            for (i = 0; i < n; ++i)
                Bdt[i] += B[i] * qg[i];
            gBg = mpct_fast_dot(n, qg, Bdt);
            if (!(gBg > 0.0))
                break;
            for (i = 0; i < n; ++i)
                s[i] = -qg[i] * (mpct_fast_dot(n, qg, qg) / gBg);
            qt = mpct_fast_arc_search(n, H, B, dl, du, d, q, qg, s, dt, Bdt, &t, &clamped);
            if (!(qt < q))
                break;   /* no decrease of the model left to resolve */
            clamped = 1; /* a gradient step solves no face */
        }
        for (i = 0; i < n; ++i)
            d[i] = dt[i];
        q = qt;
        faceSolved = t == 1.0 && !clamped; /* a full Newton step inside the box: q's minimum on the face */
    }
    return -q;
}

/* Where along a rejected full step d the penalty wall it ran into begins, and the fraction of d
   to try next. The penalty max(0, c)^2 of a constraint that is inactive at the iterate has no
   curvature in the model m(a) = J + a g'd + a^2 d'Bd / 2, so the excess of J over the model,
   P(a) = J(zc + a d) - m(a), is taken for a wall k (a - a_w)^2 that starts at a_w. P1 is the
   excess at the full step; a_w comes from its slope dP1 there when the trial was evaluated with
   its gradient (1 - a_w = 2 P1 / dP1), otherwise from the excess Ph at half the step
   ((1 - a_w) / (1/2 - a_w) = sqrt(P1 / Ph)); m + P is least at a = (2 k a_w - g'd) / (d'Bd + 2 k),
   just past the wall's start when it is steep. Returns that a, or -1 when the excess does not look
   like a wall (the caller then halves). Against halving alone: 92.1 against 90.7 % of the 720 cold
   starts (91.3 against 89.6 % over four seeds of the set, each at or above 90.3 %), 13 % fewer
   evaluations per iteration in the grid. */
static double mpct_fast_wall(double gd, double dBd, double P1, double dP1, double Ph)
{
    double aw, k;
    if (!(P1 > 0.0))
        return -1.0;
    if (dP1 > 0.0)
        aw = 1.0 - 2.0 * P1 / dP1;
    else if (Ph > 0.0 && P1 > 4.0 * Ph) /* sqrt(P1 / Ph) > 2: the wall starts before d / 2 */
        aw = (0.5 * sqrt(P1 / Ph) - 1.0) / (sqrt(P1 / Ph) - 1.0);
    else
        return -1.0;
    if (!(aw > 0.0 && aw < 1.0))
        return -1.0;
    k = P1 / ((1.0 - aw) * (1.0 - aw));
    return (2.0 * k * aw - gd) / (dBd + 2.0 * k);
}

/* The damping a variable needs at least: what keeps its own Newton step |g| / (H_ii + B) within
   half its range, B = max(0, 2 |g| / range - H_ii). Marquardt's lambda H_ii alone leaves a
   variable of little curvature, such as a control late in a short horizon, all but undamped: on
   cold starts its step swings across the whole box, and the trajectory it makes runs into the
   state constraints' penalty walls, where cutting back keeps a few percent of the step. Ipopt
   is damped so, by accident of its barrier: the bound multipliers start at 1, so the barrier
   adds about 4 / range to each diagonal, and its gradient-based scaling of J makes that
   sizeable against J's curvature (on that cell's first cold solve an absolute damping of 0.5
   reproduces Ipopt's first step: 33.4 long in the max norm against its 34.3, J 22,615 at a
   quarter of it against its 22,622). The floor vanishes as g does on free variables (so the local
   convergence is Gauss-Newton's), and a variable its bound holds is not moved by the QP; the
   caller also scales it down as lambda falls, so that a variable whose descent runs straight to
   a bound is not held to half a range per step for long (what it changed in the solver grid and
   on cold starts: bench/RESULTS.md). */
#define MPCT_FAST_LAMBDA0 1e-3 /* the damping a solve starts with */
static double mpct_fast_floor(double g, double Hii, double range)
{
    return range > 0.0 ? mpct_fast_max(0.0, 2.0 * fabs(g) / range - Hii) : 0.0; /* a fixed variable never moves */
}

/* The solve's vectors and matrices, carved from the caller's memory. g, H and trial are the
   current ones: a step swaps them with gTrial, HTrial and step rather than copying. */
typedef struct {
    double *g, *gTrial, *d, *trial, *best, *step;
    double* zc;                             /* the iterate (z receives the best point at the end) */
    double *dl, *du;                        /* the box around zc */
    double* Bd;                             /* the damping's diagonal */
    double *qg, *s, *dt, *Bdt, *mark, *Hff; /* the box QP's scratch */
    double *H, *HTrial;
} mpct_fast_buffers;

static mpct_fast_buffers mpct_fast_carve(int n, double* memory)
{
    const size_t nn = (size_t)n * (size_t)n;
    mpct_fast_buffers b;
    b.g = memory;
    b.gTrial = b.g + n;
    b.d = b.gTrial + n;
    b.trial = b.d + n;
    b.best = b.trial + n;
    b.step = b.best + n;
    b.zc = b.step + n;
    b.dl = b.zc + n;
    b.du = b.dl + n;
    b.Bd = b.du + n;
    b.qg = b.Bd + n;
    b.s = b.qg + n;
    b.dt = b.s + n;
    b.Bdt = b.dt + n;
    b.mark = b.Bdt + n;
    b.H = b.mark + n;
    b.HTrial = b.H + nn;
    b.Hff = b.HTrial + nn;
    return b;
}

static void mpct_fast_swap(double** a, double** b)
{
    double* t = *a;
    *a = *b;
    *b = t;
}

/* What one iteration's search for a step found: the trial point is b->trial, its J Jt, and its
   gradient and Hessian are in b->gTrial and b->HTrial if have_derivatives. */
typedef struct {
    int accepted, first_attempt, stalled, have_derivatives;
    double Jt;
} mpct_fast_trial;

/* The step: the damped Gauss-Newton model g'd + d'(H + lambda D)d / 2 minimised over the box
   (mpct_fast_box_qp), D the diagonal of H, so the step is feasible and its predicted decrease
   is the model's own (a step of the unconstrained model cut off at the bounds can promise a
   decrease the projection destroys; on cold starts, where controls saturate, such steps were
   rejected until the damping made them tiny). A rejected trial is cut back along the same step
   (backtracking, as Ipopt's line search does), not recomputed with more damping: the rejections
   come from the penalty kinks (max(0, c)^2 has no curvature until c crosses 0, so the model
   cannot see the wall the full step runs into) and more damping turns the step towards the
   badly scaled gradient, where cutting back keeps its Gauss-Newton shape. The first or second
   cut goes to where the wall begins, estimated from the rejected trials' J (and the full
   trial's slope when it was evaluated with its gradient: mpct_fast_wall), the later ones halve.
   Each rejection still raises lambda gently (x1.5) for the next iteration. lambda falls with a
   good prediction: fast (/20) while steps keep being accepted at the first try, gently (/3)
   just after a backtrack. While first trials keep being accepted, the first trial is evaluated
   with its derivatives (fuse), which are then the next iteration's at no extra cost; after a
   rejection the first trial costs only J again (the kinks make runs of rejections). */
static mpct_fast_trial mpct_fast_damped_step(const mpct_fast_problem* pb, int n, const double* lo, const double* hi,
                                             double J, double scale, int fuse, int max_iter, double* lambda,
                                             mpct_fast_buffers* b, int* free_idx, mpct_fast_work* w)
{
    mpct_fast_trial r = {0, 0, 0, 0, J};
    double predicted = 0.0, frac = 1.0, gd = 0.0, dBd = 0.0, Pfull = 0.0;
    int attempt, cuts = 0, i;
    for (attempt = 0; attempt < 25; ++attempt) {
        if (attempt > 0 && predicted > 0) {
            /* Backtrack: the model's decrease along frac d is -(frac g'd + frac^2 d'Bd / 2).
               The first cut goes to where the wall the full step ran into begins when the
               full trial's gradient tells (mpct_fast_wall), else the second one does, from
               the excess at the full and the half step; the others halve. Within [0.1, 0.9]
               of the last trial, as an interpolating line search keeps its steps. */
            const double excess = r.Jt - (J - predicted); /* of J over the model, at the trial */
            double a = -1.0, cut = 0.5;
            if (cuts == 0)
                Pfull = excess;
            if (cuts == 0 && r.have_derivatives && isfinite(r.Jt))
                a = mpct_fast_wall(gd, dBd, excess, mpct_fast_dot(n, b->gTrial, b->d) - (gd + dBd), 0.0);
            else if (cuts == 1 && frac == 0.5 && isfinite(Pfull) && isfinite(r.Jt))
                a = mpct_fast_wall(gd, dBd, Pfull, 0.0, excess);
            if (a > 0.0)
                cut = mpct_fast_min(mpct_fast_max(a / frac, 0.1), 0.9);
            ++cuts;
            frac *= cut;
            for (i = 0; i < n; ++i)
                b->d[i] *= cut;
            predicted = -(frac * gd + 0.5 * frac * frac * dBd);
        } else {
            /* Marquardt's damping lambda H_ii, plus what keeps each variable's own Newton
               step |g_i| / (H_ii + B_i) within half its range (mpct_fast_floor), relaxed as
               lambda falls below its start: good predictions earn longer steps. */
            const double relax = mpct_fast_min(1.0, *lambda / MPCT_FAST_LAMBDA0);
            for (i = 0; i < n; ++i)
                b->Bd[i] = *lambda * mpct_fast_max(b->H[i + i * n], 1e-9 * scale) + 1e-14 * scale +
                           relax * mpct_fast_floor(b->g[i], b->H[i + i * n], hi[i] - lo[i]);
            predicted = mpct_fast_box_qp(n, b->H, b->Bd, b->g, b->dl, b->du, b->d, b->qg, b->s, b->dt, b->Bdt, b->mark,
                                         b->Hff, free_idx, w);
            if (predicted < 0) { /* not positive definite to working precision */
                *lambda = mpct_fast_max(*lambda * 10, 1e-6);
                continue;
            }
            frac = 1.0;
            cuts = 0;
            gd = mpct_fast_dot(n, b->g, b->d);
            dBd = -2.0 * (predicted + gd);
        }
        for (i = 0; i < n; ++i)
            b->trial[i] = b->zc[i] + b->d[i];
        mpct_fast_project(n, b->trial, lo, hi); /* zc + (hi - zc) may round past hi */
        /* The last iteration's trials cost only J: derivatives at its point would serve only
           the convergence test, which could change nothing but the status the solve reports. */
        r.have_derivatives = attempt == 0 && fuse && w->iterations < max_iter;
        if (r.have_derivatives) {
            r.Jt = pb->evaluate(pb->user, b->trial, b->gTrial, b->HTrial);
            ++w->hessian_evaluations;
        } else {
            r.Jt = pb->cost(pb->user, b->trial);
            ++w->cost_evaluations;
        }
        if (isfinite(r.Jt) && r.Jt < J) {
            const double rho = (J - r.Jt) / predicted;
            if (rho > 0.75)
                *lambda = mpct_fast_max(*lambda / (r.have_derivatives ? 20.0 : 3.0), 1e-12);
            else if (rho < 0.25)
                *lambda *= 2;
            if (rho < 0.25 && frac == 1.0) {
                /* Accepted, but the full step decreased J by less than a quarter of what the
                   model promised: the model is poor along d (on cold starts, the dynamics'
                   nonlinearity over a long horizon), and J may be lower short of the full
                   step. One evaluation of J at the half step tells; the lower point is taken. */
                double Jh;
                for (i = 0; i < n; ++i)
                    b->step[i] = b->zc[i] + 0.5 * b->d[i];
                mpct_fast_project(n, b->step, lo, hi);
                Jh = pb->cost(pb->user, b->step);
                ++w->cost_evaluations;
                if (isfinite(Jh) && Jh < r.Jt) {
                    mpct_fast_swap(&b->trial, &b->step);
                    r.Jt = Jh;
                    r.have_derivatives = 0; /* those of the full step's point */
                }
            }
            r.accepted = 1;
            r.first_attempt = attempt == 0;
            return r;
        }
        if (predicted <= MPCT_FAST_MEASURABLE * mpct_fast_max(1.0, fabs(J))) {
            /* Rejected, and the model promised less than J can resolve: a shorter or more
               damped step only shrinks the promise. Either the gradient is at the level of
               rounding (a stationary point to the precision of J) or a step this small could
               not show a decrease anyway. */
            r.stalled = 1;
            return r;
        }
        *lambda = mpct_fast_min(mpct_fast_max(*lambda * 1.5, 1e-6), 1e12);
    }
    return r;
}

/* When no damped step was accepted: a projected gradient step with Armijo backtracking, the
   trial in b->trial. Returns whether it was accepted, with its J in *Jt. */
static int mpct_fast_gradient_step(const mpct_fast_problem* pb, int n, const double* lo, const double* hi, double J,
                                   double scale, mpct_fast_buffers* b, mpct_fast_work* w, double* Jt)
{
    double t = 1.0 / mpct_fast_max(1.0, scale);
    int ls, i, accepted = 0;
    for (ls = 0; ls < 40 && !accepted; ++ls, t *= 0.5) {
        for (i = 0; i < n; ++i)
            b->trial[i] = b->zc[i] - t * b->g[i];
        mpct_fast_project(n, b->trial, lo, hi);
        *Jt = pb->cost(pb->user, b->trial);
        ++w->cost_evaluations;
        for (i = 0; i < n; ++i)
            b->step[i] = b->trial[i] - b->zc[i];
        /* Strictly lower: an "accepted" step that leaves J where it was is no progress. */
        accepted = isfinite(*Jt) && *Jt < J && *Jt <= J + 1e-4 * mpct_fast_dot(n, b->g, b->step);
    }
    return accepted;
}

MPCT_FAST_API mpct_fast_status mpct_fast_solve(const mpct_fast_problem* pb, int n, const double* lo, const double* hi,
                                               double* z, double* cost, int max_iter, double tol, double* memory,
                                               int* free_idx, mpct_fast_work* w, const char** message)
{
    mpct_fast_buffers b = mpct_fast_carve(n, memory);
    double lambda = MPCT_FAST_LAMBDA0; /* Levenberg-Marquardt damping, per solve */
    double J, bestJ;
    int i, fuseFirstTrial = 1, derivativesAtZc = 1;
    mpct_fast_status status = MPCT_FAST_MAX_ITERATIONS;
    const char* why = "";

    w->iterations = w->cost_evaluations = w->hessian_evaluations = w->factorisations = w->qp_steps = 0;
    for (i = 0; i < n; ++i)
        b.zc[i] = mpct_fast_min(mpct_fast_max(z[i], lo[i]), hi[i]);

    J = pb->evaluate(pb->user, b.zc, b.g, b.H);
    ++w->hessian_evaluations;
    bestJ = J;
    for (i = 0; i < n; ++i)
        b.best[i] = b.zc[i];
    if (!isfinite(J) || !mpct_fast_finite(n, b.g)) {
        status = MPCT_FAST_EVALUATION_ERROR;
        why = "the cost or its gradient is not finite at the initial point";
    }

    while (status == MPCT_FAST_MAX_ITERATIONS) {
        mpct_fast_trial r;
        double scale = 1e-12;

        /* Converged? (projected gradient, scaled like Ipopt's relative tolerance) */
        if (!derivativesAtZc)
            break; /* the iteration limit's last step: not evaluated, so not tested */
        for (i = 0; i < n; ++i)
            b.trial[i] = b.zc[i] - b.g[i];
        mpct_fast_project(n, b.trial, lo, hi);
        if (mpct_fast_distance(n, b.trial, b.zc) <= tol * mpct_fast_max(1.0, fabs(J))) {
            status = MPCT_FAST_CONVERGED;
            break;
        }
        if (w->iterations >= max_iter)
            break;
        ++w->iterations;

        for (i = 0; i < n; ++i) {
            scale = mpct_fast_max(scale, fabs(b.H[i + i * n]));
            b.dl[i] = lo[i] - b.zc[i];
            b.du[i] = hi[i] - b.zc[i];
        }
        r = mpct_fast_damped_step(pb, n, lo, hi, J, scale, fuseFirstTrial, max_iter, &lambda, &b, free_idx, w);
        fuseFirstTrial = r.accepted && r.first_attempt;
        if (r.stalled) {
            status = MPCT_FAST_CONVERGED;
            break;
        }
        if (!r.accepted) {
            r.have_derivatives = 0;
            r.accepted = mpct_fast_gradient_step(pb, n, lo, hi, J, scale, &b, w, &r.Jt);
        }
        if (!r.accepted) {
            if (mpct_fast_distance(n, b.trial, b.zc) < 1e-14) {
                status = MPCT_FAST_CONVERGED;
            } else {
                status = MPCT_FAST_FAILED;
                why = "no descent step found";
            }
            break;
        }
        for (i = 0; i < n; ++i)
            b.zc[i] = b.trial[i];
        if (r.have_derivatives) {
            J = r.Jt;
            mpct_fast_swap(&b.g, &b.gTrial);
            mpct_fast_swap(&b.H, &b.HTrial);
        } else if (w->iterations >= max_iter) {
            J = r.Jt;
            derivativesAtZc = 0;
        } else {
            J = pb->evaluate(pb->user, b.zc, b.g, b.H);
            ++w->hessian_evaluations;
        }
        if (!isfinite(J) || !mpct_fast_finite(n, b.g)) {
            status = MPCT_FAST_EVALUATION_ERROR;
            why = "the cost or its gradient is not finite";
            break;
        }
        if (J < bestJ) {
            bestJ = J;
            for (i = 0; i < n; ++i)
                b.best[i] = b.zc[i];
        }
        if (pb->stop && pb->stop(pb->user, w)) {
            status = MPCT_FAST_STOPPED;
            break;
        }
    }
    for (i = 0; i < n; ++i)
        z[i] = b.best[i];
    *cost = bestJ;
    if (message)
        *message = why;
    return status;
}
