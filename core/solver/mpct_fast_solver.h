/* \file mpct_fast_solver.h
   The fast solver's iteration (FastSolver.h explains the method) in C99, with no allocation, no
   global state and no I/O: the one copy of its arithmetic. Studies call it through FastSolver
   (core/solver/FastSolver.cpp); the exported controller (`mpctuner export --format controller`)
   carries this text and its .c verbatim, so a deployed controller computes what the study
   simulated, bit for bit, when both are compiled without contraction (-ffp-contract=off). */
#ifndef MPCT_FAST_SOLVER_H
#define MPCT_FAST_SOLVER_H

#include <stddef.h>

/* Linkage of the solver's functions: external in the tool, static in an exported controller
   (so that controllers of several models link side by side). */
#ifndef MPCT_FAST_API
#define MPCT_FAST_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* What one solve did (the device profile's work counters). */
typedef struct mpct_fast_work {
    int iterations;          /* accepted steps */
    int cost_evaluations;    /* J alone */
    int hessian_evaluations; /* J, gradient and Gauss-Newton Hessian */
    int factorisations;      /* Cholesky factorisations of the free block, afresh */
    int qp_steps;            /* projected-Newton steps of the box QPs (each O(n^2), updates included) */
} mpct_fast_work;

/* The problem: min J(z) over lo <= z <= hi. */
typedef struct mpct_fast_problem {
    /* J(z), its gradient grad [n] and Hessian hess [n x n] (column-major, full). */
    double (*evaluate)(void* user, const double* z, double* grad, double* hess);
    /* J(z) alone. */
    double (*cost)(void* user, const double* z);
    /* Optional (may be null): nonzero stops the solve after the current iteration, with the
       best point so far (a time budget). Called after every accepted step. */
    int (*stop)(void* user, const mpct_fast_work* work);
    void* user;
} mpct_fast_problem;

typedef enum mpct_fast_status {
    MPCT_FAST_CONVERGED = 0,
    MPCT_FAST_MAX_ITERATIONS = 1,
    MPCT_FAST_STOPPED = 2,          /* the stop hook said so */
    MPCT_FAST_EVALUATION_ERROR = 3, /* J or its gradient not finite */
    MPCT_FAST_FAILED = 4            /* no descent step found */
} mpct_fast_status;

/* Scratch a solve of n variables needs: this many doubles and n ints. */
#define MPCT_FAST_MEMORY_DOUBLES(n) (16 * (size_t)(n) + 3 * (size_t)(n) * (size_t)(n))

/* Solves from z (clamped into the box first); on return z holds the best point found and *cost
   its J. max_iter bounds the accepted steps, tol the projected gradient relative to max(1, |J|).
   `memory` and `free_idx` are the caller's (MPCT_FAST_MEMORY_DOUBLES(n) doubles, n ints).
   `message`, if not null, receives a static description of a failure (or ""). */
MPCT_FAST_API mpct_fast_status mpct_fast_solve(const mpct_fast_problem* problem, int n, const double* lo,
                                               const double* hi, double* z, double* cost, int max_iter, double tol,
                                               double* memory, int* free_idx, mpct_fast_work* work,
                                               const char** message);

#ifdef __cplusplus
}
#endif

#endif
