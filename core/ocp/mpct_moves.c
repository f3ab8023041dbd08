#include "ocp/mpct_moves.h"

#include <math.h>

MPCT_MOVES_API double mpct_moves(const double* z, const double* u_prev, int n_ctr, int nu, const double* weight,
                                 const double* limit, double w, double wc, double* grad, double* hess)
{
    const int nz = n_ctr * nu;
    double J = 0.0;
    int k, i;
    for (k = 0; k < n_ctr; ++k)
        for (i = 0; i < nu; ++i) {
            const int a = k * nu + i, b = a - nu; /* z's index of u_k,i and of u_k-1,i */
            const double d = z[a] - (k ? z[b] : u_prev[i]);
            double g = 0.0, hh = 0.0; /* the term's first and second derivative in d */
            if (weight[i] > 0.0) {
                J += w * weight[i] * d * d;
                g += 2.0 * w * weight[i] * d;
                hh += 2.0 * w * weight[i];
            }
            if (limit[i] < HUGE_VAL) {
                const double c = fabs(d) / limit[i] - 1.0;
                if (c > 0.0) {
                    J += wc * c * c;
                    g += 2.0 * wc * c * (d > 0.0 ? 1.0 : -1.0) / limit[i];
                    hh += 2.0 * wc / (limit[i] * limit[i]);
                }
            }
            if (grad) {
                grad[a] += g;
                if (k)
                    grad[b] -= g;
            }
            if (hess) {
                hess[a * nz + a] += hh;
                if (k) {
                    hess[b * nz + b] += hh;
                    hess[a * nz + b] -= hh;
                    hess[b * nz + a] -= hh;
                }
            }
        }
    return J;
}

#ifndef MPCT_MOVES_COST_ONLY
MPCT_MOVES_API double mpct_move_measure(const double* u, const double* u_prev, int nu, const double* weight,
                                        const double* limit, double* violation, int* which)
{
    double cost = 0.0, v = 0.0;
    int i;
    *which = -1;
    for (i = 0; i < nu; ++i) {
        const double d = u[i] - u_prev[i];
        if (weight[i] > 0.0)
            cost += weight[i] * d * d;
        if (limit[i] < HUGE_VAL) {
            const double c = fabs(d) / limit[i] - 1.0;
            if (c > v) {
                v = c;
                *which = i;
            }
        }
    }
    *violation = v;
    return cost;
}
#endif
