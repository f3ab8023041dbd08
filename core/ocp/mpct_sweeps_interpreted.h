#ifndef MPCT_SWEEPS_INTERPRETED_H
#define MPCT_SWEEPS_INTERPRETED_H
/* The sweeps of ocp/mpct_sweeps.c for any model, its tapes interpreted: what Ocp runs when a
   model has no native code (ocp/OcpNative.h). The same C text as the native code's, compiled
   once with the sizes read from the context and rows of W doubles in the workspace. */

#ifdef __cplusplus
extern "C" {
#endif

/* A structurally non-zero entry (row i, column j) of a tape's matrix output and the register that
   holds it after the tape has run (StageEntry). */
typedef struct mpct_entry {
    int i, j, reg;
} mpct_entry;

/* One tape and its register file: inputs [x | u | p | q] in the first registers, output i in
   registers[out[i]]; u, the controls loaded last (null: none yet). */
typedef struct {
    const void* tape; /* a const mpct::Tape* */
    double* registers;
    const int* out;
    const double* u;
} mpct_tape;

/* Runs the tape on its registers (Tape::run; ocp/OcpStagewise.cpp). */
void mpct_tape_run(const void* tape, double* registers);

typedef struct mpct_interpreted {
    int nx, nu, nc, np, nq, w;
    mpct_tape f, fJac, l, lDer, c, cJac, psi, psiDer;
    const mpct_entry *fx, *fu, *cx, *cu, *lzz;
    int nfx, nfu, ncx, ncu, nlzz;
    /* scratch, sized as the native code's stack arrays: rows of w doubles
       G, Q [w x w]; Ps, Ksum, T [nx x w]; KP [2 nx x w]; qv, vt, row [w]; and vectors
       kv [4 nx]; lam, psix [nx]; xin [nx], the input registers of the dynamics tape that runs; Wm, psixx [nx x nx]; sums [nu x nzp]; zeros [nu] */
    double *G, *Ps, *KP, *Ksum, *qv, *Q, *vt, *T, *row;
    double *kv, *xin, *lam, *Wm, *psix, *psixx, *sums;
    const double* zeros;
} mpct_interpreted;

/* NativeKernels::Cost and NativeKernels::Evaluate with the context first: for any row length
   and, with a suffix, for rows of 8 and of 16 doubles */
#define MPCT_INTERPRETED_SWEEPS(suffix)                                                                                \
    double mpct_interpreted_cost##suffix(mpct_interpreted* sw, const double* z, const double* x0, const double* p,     \
                                         const double* q, const int* dims, const double* scalars, double* x);          \
    double mpct_interpreted_evaluate##suffix(mpct_interpreted* sw, const double* z, const double* x0, const double* p, \
                                             const double* q, const int* dims, const double* scalars, double* grad,    \
                                             double* hess, double* x, double* stepP, double* stepq, double* stepQ,     \
                                             double* S0, double* S1);
MPCT_INTERPRETED_SWEEPS()
MPCT_INTERPRETED_SWEEPS(_w8)
MPCT_INTERPRETED_SWEEPS(_w16)

#ifdef __cplusplus
}
#endif

#endif
