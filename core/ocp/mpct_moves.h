/* The control moves' part of the OCP's cost (docs/method.md section 4), in C99: the study's Ocp and the
   exported controller compile this one text, so that both compute the same bits. */
#ifndef MPCT_MOVES_H
#define MPCT_MOVES_H

#ifndef MPCT_MOVES_API
#define MPCT_MOVES_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* The moves du_k = u_k - u_{k-1} of the n_ctr blocks of z [n_ctr nu], u_{-1} = u_prev [nu] (the
   control applied at the last updating instant), cost
       w sum_k sum_i weight_i du_ki^2 + wc sum_k sum_i max(0, |du_ki| / limit_i - 1)^2,
   w = tau_u / N_pred (a move weighs as the stage cost held over one updating period does),
   wc = rho_cstr / N_pred (as a soft constraint's penalty at one sub-step), limit_i = rate_max_i tau_u (HUGE_VAL: no limit). Blocks
   past n_ctr repeat the last one and move by 0. Returns the term; adds its gradient to grad [nz]
   and its Hessian (exact: the term is piecewise quadratic in z) to hess [nz x nz], column-major,
   each when not null. */
MPCT_MOVES_API double mpct_moves(const double* z, const double* u_prev, int n_ctr, int nu, const double* weight,
                                 const double* limit, double w, double wc, double* grad, double* hess);

#ifndef MPCT_MOVES_COST_ONLY /* the exported controller has no closed loop to measure */
/* One applied move du = u - u_prev [nu] as the closed loop measures it: returns
   sum_i weight_i du_i^2 and writes max_i max(0, |du_i| / limit_i - 1) to *violation, the rate
   limits' share of the constraint violation at that instant, and the i of that largest one to
   *which (-1: none violated). */
MPCT_MOVES_API double mpct_move_measure(const double* u, const double* u_prev, int nu, const double* weight,
                                        const double* limit, double* violation, int* which);
#endif

#ifdef __cplusplus
}
#endif

#endif
