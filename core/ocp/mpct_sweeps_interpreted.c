/* ocp/mpct_sweeps.c for any model (see mpct_sweeps_interpreted.h): the sizes from the context,
   a row as W doubles, and stage functions that run the model's tapes and loop over their
   structural non-zeros where the native code has them unrolled (NativeKernels' StageText). Each
   stage function performs the generated one's operations in its order: adding a row that is
   zero but for some columns, as the generated code does, leaves the other columns as they are,
   so it is written here as the additions to those columns. */
#include "ocp/mpct_sweeps_interpreted.h"

#include <string.h>

/* The row length is the context's, or a constant where a file that includes this one sets
   MPCT_SWEEPS_WIDTH (mpct_sweeps_interpreted_w8.c, _w16.c): a loop of known length is unrolled
   and vectorised, which the small models' sweeps gain about 8 % from. */
#ifdef MPCT_SWEEPS_WIDTH
#define W MPCT_SWEEPS_WIDTH
#else
#define W (sw->w)
#define MPCT_SWEEPS_NAME(n) mpct_interpreted_##n
#endif
#define MPCT_API
#define mpct_cost MPCT_SWEEPS_NAME(cost)
#define mpct_evaluate MPCT_SWEEPS_NAME(evaluate)

#define SWEEP_CTX mpct_interpreted *sw,
#define SWEEP_ARG sw,
#define NX (sw->nx)
#define NU (sw->nu)
#define NC (sw->nc)
#define PN (NX * W)

#define ROWP double*
#define CROWP const double*
#define ROWU double*
#define CROWU const double*
#define ROW(M, i) ((M) + (size_t)(i) * (size_t)W)
#define ROWS_AT(b) (b)
#define CROWS_AT(b) (b)
#define LANE(r, c) ((r)[c])
#define ROW_BUFFER(name, n, member) double* const name = sw->member
#define DOUBLE_BUFFER(name, n, member) double* const name = sw->member
#define ZERO_CONTROLS(name) const double* const name = sw->zeros

static inline void row_zero_w(int w, double* y)
{
    for (int c = 0; c < w; ++c)
        y[c] = 0.0;
}
static inline void row_copy_w(int w, double* y, const double* x)
{
    for (int c = 0; c < w; ++c)
        y[c] = x[c];
}
static inline void row_add_w(int w, double* y, const double* x)
{
    for (int c = 0; c < w; ++c)
        y[c] += x[c];
}
static inline void row_axpy_w(int w, double* y, double s, const double* x)
{
    for (int c = 0; c < w; ++c)
        y[c] += s * x[c];
}
static inline void row_sum_axpy_w(int w, double* y, const double* x, double s, const double* z)
{
    for (int c = 0; c < w; ++c)
        y[c] = x[c] + s * z[c];
}
static inline void row_add_sym_w(int w, double* y, double v, double s, const double* b, double t, const double* a)
{
    for (int c = 0; c < w; ++c)
        y[c] += v * (s * b[c] + t * a[c]);
}
#define row_zero(y) row_zero_w(W, y)
#define row_copy(y, x) row_copy_w(W, y, x)
#define row_add(y, x) row_add_w(W, y, x)
#define row_axpy(y, s, x) row_axpy_w(W, y, s, x)
#define row_sum_axpy(y, x, s, z) row_sum_axpy_w(W, y, x, s, z)
#define row_add_sym(y, v, s, b, t, a) row_add_sym_w(W, y, v, s, b, t, a)

#define BLOCK(acc) double acc[8] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0}
static inline void block_axpy(double* acc, const double* src, double s)
{
    for (int c = 0; c < 8; ++c)
        acc[c] += src[c] * s;
}
static inline void block_store(double* dst, const double* acc) { memcpy(dst, acc, 8 * sizeof(double)); }

/* Loads x, and u when it is not the control loaded last, into the tape's registers and runs it.
   p and q were loaded with the context, once per evaluation (Ocp::interpreted). */
static const double* run(const mpct_interpreted* sw, mpct_tape* t, const double* x, const double* u)
{
    double* r = t->registers;
    if (x != r) /* the RK4 stages' x is the dynamics tape's own input (Ocp::interpreted) */
        memcpy(r, x, sizeof(double) * (size_t)sw->nx);
    if (t->u != u) {
        memcpy(r + sw->nx, u, sizeof(double) * (size_t)sw->nu);
        t->u = u;
    }
    mpct_tape_run(t->tape, r);
    return r;
}

static inline void add_symmetric(SWEEP_CTX ROWP Q, CROWP a, CROWP b, double v, int same);

/* f and the slope of P at one RK4 stage: K = fx Pin + [0 fu] */
static void stage_jacobian(SWEEP_CTX const double* x, const double* u, const double* p, const double* q,
                           const double* Pin, double* k, double* K)
{
    const double* r = run(sw, &sw->fJac, x, u);
    for (int i = 0; i < NX; ++i)
        k[i] = r[sw->fJac.out[i]];
    for (int i = 0; i < NX; ++i)
        row_zero(ROW(K, i));
    for (int e = 0; e < sw->nfx; ++e)
        row_axpy(ROW(K, sw->fx[e].i), r[sw->fx[e].reg], ROW(Pin, sw->fx[e].j));
    for (int e = 0; e < sw->nfu; ++e)
        LANE(ROW(K, sw->fu[e].i), NX + sw->fu[e].j) += r[sw->fu[e].reg];
}

static void stage_dynamics(SWEEP_CTX const double* x, const double* u, const double* p, const double* q, double* k)
{
    const double* r = run(sw, &sw->f, x, u);
    for (int i = 0; i < NX; ++i)
        k[i] = r[sw->f.out[i]];
}

/* l; q += w G' grad l; Q += w G' Hess(l) G */
static double stage_cost_derivatives(SWEEP_CTX const double* x, const double* u, const double* p, const double* q,
                                     const double* G, double w, double* qv, double* Q, int hess)
{
    const double* r = run(sw, &sw->lDer, x, u);
    const int* out = sw->lDer.out;
    for (int i = 0; i < NX; ++i) {
        const double v = w * r[out[1 + i]];
        row_axpy(qv, v, ROW(G, i));
    }
    for (int j = 0; j < NU; ++j)
        LANE(qv, NX + j) += w * r[out[1 + NX + j]];
    if (hess)
        for (int e = 0; e < sw->nlzz; ++e) {
            const mpct_entry* h = &sw->lzz[e];
            add_symmetric(sw, Q, ROW(G, h->i), ROW(G, h->j), w * r[h->reg], h->i == h->j);
        }
    return r[out[0]];
}

static double stage_cost(SWEEP_CTX const double* x, const double* u, const double* p, const double* q)
{
    return run(sw, &sw->l, x, u)[sw->l.out[0]];
}

/* rho_cstr max(0, c_i)^2 and its row dc_i/d(x_k, u) = cx_i P + [0 cu_i] */
static void constraints_derivatives(SWEEP_CTX const double* x, const double* u, const double* p, const double* q,
                                    const double* P, double wc, double* J, double* qv, double* Q, int hess)
{
    const double* r = run(sw, &sw->cJac, x, u);
    double* row = sw->row;
    for (int ci = 0; ci < NC; ++ci) {
        const double v = r[sw->cJac.out[ci]];
        if (!(v > 0))
            continue;
        *J += wc * v * v;
        row_zero(row);
        for (int e = 0; e < sw->ncx; ++e)
            if (sw->cx[e].i == ci)
                row_axpy(row, r[sw->cx[e].reg], ROW(P, sw->cx[e].j));
        for (int e = 0; e < sw->ncu; ++e)
            if (sw->cu[e].i == ci)
                LANE(row, NX + sw->cu[e].j) += r[sw->cu[e].reg];
        row_axpy(qv, 2.0 * wc * v, row);
        if (hess)
            add_symmetric(sw, Q, row, row, 2.0 * wc, 1);
    }
}

static void constraints_penalty(SWEEP_CTX const double* x, const double* u, const double* p, const double* q, double wc,
                                double* J)
{
    const double* r = run(sw, &sw->c, x, u);
    for (int ci = 0; ci < NC; ++ci) {
        const double v = r[sw->c.out[ci]];
        if (v > 0)
            *J += wc * v * v;
    }
}

static double terminal_cost(SWEEP_CTX const double* x, const double* u, const double* p, const double* q)
{
    return run(sw, &sw->psi, x, u)[sw->psi.out[0]];
}

static double terminal_derivatives(SWEEP_CTX const double* x, const double* u, const double* p, const double* q,
                                   double* psix, double* psixx)
{
    const double* r = run(sw, &sw->psiDer, x, u);
    const int* out = sw->psiDer.out;
    for (int i = 0; i < NX; ++i)
        psix[i] = r[out[1 + i]];
    for (int i = 0; i < NX * NX; ++i)
        psixx[i] = r[out[1 + NX + i]];
    return r[out[0]];
}

#include "ocp/mpct_sweeps.c"
