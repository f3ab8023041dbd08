/* The sweeps of the single-shooting OCP (ocp/Ocp.h, method.md section 4), written once for both
   backends: J(z), its gradient and the condensed Gauss-Newton Hessian, stage by stage.

   Prediction step k applies block b(k) = min(k, n_ctr - 1) and maps x_k to x_{k+1} through
   n_steps RK4 sub-steps. Within the step we carry P = d x / d(x_k, u) [NX x (NX+NU)] and sum the
   local Gauss-Newton model of the step's stage costs and penalties in (x_k, u):
       q_k = sum_s G_s' grad(l_s),   Q_k = sum_s G_s' Hess(l_s) G_s  (+ the penalty rows),
   with G_s = [P_s; 0 I]. With A_k, B_k the two blocks of P at the step's end, the terminal Psi
   and (lambda, Wm) the gradient and Gauss-Newton Hessian of the cost-to-go in x:
       lambda_N = rho_f Psi_x,   Wm_N = rho_f Psi_xx,
       [Wm_k M_k; M_k' R_k] = Q_k + P_k' Wm_{k+1} P_k,   lambda_k = q_k,x + A_k' lambda_{k+1},
       dJ/du_b += q_k,u + B_k' lambda_{k+1}.
   Telescoping sum_k S_k' Q_k,xx S_k with S_{k+1} = A_k S_k + B_k E_b (S_k = d x_k / dz) gives
       H = sum_k E_b' R_k E_b + S_k' M_k E_b + E_b' M_k' S_k,
   so only the final forward sweep touches nz, once per prediction step.

   This text is not compiled alone. Each backend defines, before it, the sizes NX, NU, NC, W
   (the row length, stageStride in ocp/Ocp.h) and PN = NX W, the row operations below, and the
   stage functions (stage_jacobian, stage_dynamics, stage_cost_derivatives, stage_cost,
   constraints_derivatives, constraints_penalty, terminal_cost, terminal_derivatives):
   - natively (ocp/OcpNative.cpp), a row is a GCC vector type of W doubles, the sizes are
     constants and the stage functions are the model's tapes as straight-line C;
   - interpreted (ocp/mpct_sweeps_interpreted.c), a row is W doubles in the workspace, the sizes
     are the context's and the stage functions run the tapes.
   Both perform the same floating-point operations in the same order and are compiled without
   contraction, so they give the same bits (tests compare them with ==).

   Row operations (y, x, z, a, b: rows; v, s: doubles):
     ROWP, CROWP         a row pointer, const; ROWU, CROWU the same into a workspace buffer
     ROW(M, i)           row i of the rows M;  ROWS_AT(buf), CROWS_AT(buf): a buffer as rows
     LANE(y, c)          column c of row y, an lvalue
     row_zero(y)  row_copy(y, x)  row_add(y, x): y += x  row_axpy(y, s, x): y += s x
     row_sum_axpy(y, x, s, z): y = x + s z      row_add_sym(y, v, s, b, t, a): y += v (s b + t a)
     BLOCK(acc), block_axpy(acc, src, s), block_store(dst, acc): eight columns of d x / dz
     ROW_BUFFER(name, rows, member), DOUBLE_BUFFER(name, n, member), ZERO_CONTROLS(name): scratch
     SWEEP_CTX, SWEEP_ARG  the backend's context as the first parameter and argument (or nothing) */

/* Q (W x W) += v (a b' + b a') / (1 + same): the symmetric contribution of one upper-triangle
   entry of a Hessian */
static inline void add_symmetric(SWEEP_CTX ROWP Q, CROWP a, CROWP b, double v, int same)
{
    for (int i = 0; i < W; ++i) {
        const double ai = LANE(a, i), bi = LANE(b, i);
        if (same) {
            if (ai == 0.0)
                continue;
            const double w = v * ai;
            row_axpy(ROW(Q, i), w, a);
        } else {
            if (ai == 0.0 && bi == 0.0)
                continue;
            row_add_sym(ROW(Q, i), v, ai, b, bi, a);
        }
    }
}

static const double kStage[4] = {0.0, 0.5, 0.5, 1.0};

/* b(k) = min(k, n_ctr - 1): the block of controls prediction step k applies */
static inline int block_of(int k, int n_ctr) { return k < n_ctr - 1 ? k : n_ctr - 1; }

/* The state at RK4 stage st of a sub-step from x: x itself, then x + cs k_{st-1} (cs = kStage[st] h) */
static inline void rk4_stage_state(SWEEP_CTX double* xin, const double* x, const double* kv, double cs, int st)
{
    for (int i = 0; i < NX; ++i)
        xin[i] = st == 0 ? x[i] : x[i] + cs * kv[(st - 1) * NX + i];
}

/* x += h/6 (k1 + 2 k2 + 2 k3 + k4), the slopes one after the other in kv */
static inline void rk4_advance(SWEEP_CTX double* x, const double* kv, double h)
{
    for (int i = 0; i < NX; ++i)
        x[i] += (h / 6.0) * (kv[i] + 2.0 * kv[NX + i] + 2.0 * kv[2 * NX + i] + kv[3 * NX + i]);
}

/* x_N, J without the terminal penalty, and per prediction step P, q_k and (if hess) Q_k */
static double mpct_forward(SWEEP_CTX const double* z, const double* x0, const double* p, const double* q,
                           const int* dims, const double* scalars, double* x, double* stepP, double* stepq,
                           double* stepQ)
{
    const int N = dims[0], n_ctr = dims[1], n_steps = dims[2], hess = dims[3];
    const double h = scalars[0], w = scalars[1], wc = scalars[2];
    ROW_BUFFER(G, W, G);
    ROW_BUFFER(Ps, NX, Ps);
    ROW_BUFFER(KP, 2 * NX, KP);
    ROW_BUFFER(Ksum, NX, Ksum);
    ROW_BUFFER(qv, 1, qv);
    ROW_BUFFER(Q, W, Q);
    DOUBLE_BUFFER(kv, 4 * NX, kv);
    DOUBLE_BUFFER(xin, NX, xin);
    ROWP P = G; /* the top NX rows of G = [P; 0 I] */
    for (int i = 0; i < W; ++i)
        row_zero(ROW(G, i));
    for (int i = 0; i < NX; ++i) /* written at each sub-step's first stage before it is read; set here so */
        row_zero(ROW(Ksum, i));  /* that no compiler takes it for uninitialised (GCC 12 at -O3 did) */
    for (int j = NX; j < NX + NU; ++j)
        LANE(ROW(G, j), j) = 1.0;
    for (int i = 0; i < NX; ++i)
        x[i] = x0[i];
    double J = 0.0;
    for (int k = 0; k < N; ++k) {
        const double* u = z + block_of(k, n_ctr) * NU;
        for (int i = 0; i < NX; ++i) {
            row_zero(ROW(P, i));
            LANE(ROW(P, i), i) = 1.0;
        }
        row_zero(qv);
        if (hess)
            for (int i = 0; i < W; ++i)
                row_zero(ROW(Q, i));
        for (int s = 0; s < n_steps; ++s) {
            /* RK4 on (x, P): the slope of P at a stage is fx Pin + [0 fu]. It is needed by the
               next stage only, and the weighted sum K0 + 2 K1 + 2 K2 + K3 is formed as it goes,
               left to right: two slopes live at a time instead of four. */
            for (int st = 0; st < 4; ++st) {
                const double cs = kStage[st] * h;
                CROWP Pin = P;
                ROWP K = ROW(KP, (st & 1) * NX);
                rk4_stage_state(SWEEP_ARG xin, x, kv, cs, st);
                if (st > 0) {
                    CROWP Kprev = ROW(KP, ((st - 1) & 1) * NX);
                    for (int i = 0; i < NX; ++i)
                        row_sum_axpy(ROW(Ps, i), ROW(P, i), cs, ROW(Kprev, i));
                    Pin = Ps;
                }
                stage_jacobian(SWEEP_ARG xin, u, p, q, Pin, kv + st * NX, K);
                for (int i = 0; i < NX; ++i) {
                    if (st == 0)
                        row_copy(ROW(Ksum, i), ROW(K, i));
                    else if (st == 3)
                        row_add(ROW(Ksum, i), ROW(K, i));
                    else
                        row_axpy(ROW(Ksum, i), 2.0, ROW(K, i));
                }
            }
            rk4_advance(SWEEP_ARG x, kv, h);
            for (int i = 0; i < NX; ++i)
                row_axpy(ROW(P, i), h / 6.0, ROW(Ksum, i));
            /* at the end of the sub-step: q += w G' grad l, Q += w G' Hess(l) G, and the penalties */
            J += w * stage_cost_derivatives(SWEEP_ARG x, u, p, q, G, w, qv, Q, hess);
            if (NC)
                constraints_derivatives(SWEEP_ARG x, u, p, q, P, wc, &J, qv, Q, hess);
        }
        memcpy(stepP + k * PN, P, sizeof(double) * PN);
        memcpy(stepq + k * W, qv, sizeof(double) * W);
        if (hess)
            memcpy(stepQ + k * W * W, Q, sizeof(double) * W * W);
    }
    return J;
}

/* x_N and J without the terminal penalty, values only */
static double mpct_values(SWEEP_CTX const double* z, const double* x0, const double* p, const double* q,
                          const int* dims, const double* scalars, double* x)
{
    const int N = dims[0], n_ctr = dims[1], n_steps = dims[2];
    const double h = scalars[0], w = scalars[1], wc = scalars[2];
    DOUBLE_BUFFER(kv, 4 * NX, kv);
    DOUBLE_BUFFER(xin, NX, xin);
    for (int i = 0; i < NX; ++i)
        x[i] = x0[i];
    double J = 0.0;
    for (int k = 0; k < N; ++k) {
        const double* u = z + block_of(k, n_ctr) * NU;
        for (int s = 0; s < n_steps; ++s) {
            for (int st = 0; st < 4; ++st) {
                const double cs = kStage[st] * h;
                rk4_stage_state(SWEEP_ARG xin, x, kv, cs, st);
                stage_dynamics(SWEEP_ARG xin, u, p, q, kv + st * NX);
            }
            rk4_advance(SWEEP_ARG x, kv, h);
            J += w * stage_cost(SWEEP_ARG x, u, p, q);
            if (NC)
                constraints_penalty(SWEEP_ARG x, u, p, q, wc, &J);
        }
    }
    return J;
}

/* J(z) with the terminal penalty; scalars = {h, w, wc, rho_f} */
MPCT_API double mpct_cost(SWEEP_CTX const double* z, const double* x0, const double* p, const double* q,
                          const int* dims, const double* scalars, double* x)
{
    ZERO_CONTROLS(u0);
    const double J = mpct_values(SWEEP_ARG z, x0, p, q, dims, scalars, x);
    return J + scalars[3] * terminal_cost(SWEEP_ARG x, u0, p, q);
}

/* J(z), its gradient and, if hess, the condensed Gauss-Newton Hessian (column-major).
   dims = {N, n_ctr, n_steps, nz}; scalars = {h, w, wc, rho_f}; buffers stepP [N PN],
   stepq [N W], stepQ [N W W], S0, S1 [NX nzp]. */
MPCT_API double mpct_evaluate(SWEEP_CTX const double* z, const double* x0, const double* p, const double* q,
                              const int* dims, const double* scalars, double* grad, double* hess, double* x,
                              double* stepP, double* stepq, double* stepQ, double* S0, double* S1)
{
    ZERO_CONTROLS(u0);
    const int N = dims[0], n_ctr = dims[1], nz = dims[3];
    const double rho_f = scalars[3];
    const int fdims[4] = {N, n_ctr, dims[2], hess != 0};
    double J = mpct_forward(SWEEP_ARG z, x0, p, q, fdims, scalars, x, stepP, stepq, stepQ);
    DOUBLE_BUFFER(lam, NX, lam);
    DOUBLE_BUFFER(Wm, NX * NX, Wm);
    DOUBLE_BUFFER(psix, NX, psix);
    DOUBLE_BUFFER(psixx, NX * NX, psixx);
    J += rho_f * terminal_derivatives(SWEEP_ARG x, u0, p, q, psix, psixx);
    for (int i = 0; i < NX; ++i) {
        lam[i] = rho_f * psix[i];
        if (hess)
            for (int j = 0; j < NX; ++j)
                Wm[i * NX + j] = rho_f * psixx[i * NX + j];
    }

    /* backward: the adjoint gradient and the cost-to-go Hessian */
    for (int i = 0; i < nz; ++i)
        grad[i] = 0.0;
    for (int k = N - 1; k >= 0; --k) {
        const int bnu = block_of(k, n_ctr) * NU;
        CROWU Pk = CROWS_AT(stepP + k * PN);
        ROW_BUFFER(vt, 1, vt);
        row_copy(vt, CROWS_AT(stepq + k * W));
        for (int i = 0; i < NX; ++i)
            row_axpy(vt, lam[i], ROW(Pk, i));
        for (int j = 0; j < NU; ++j)
            grad[bnu + j] += LANE(vt, NX + j);
        for (int i = 0; i < NX; ++i)
            lam[i] = LANE(vt, i);
        if (!hess)
            continue;
        /* Q_k + P' Wm P, in place: it then holds [Wm_k M_k; M_k' R_k] */
        ROWU Qk = ROWS_AT(stepQ + k * W * W);
        ROW_BUFFER(T, NX, T);
        for (int i = 0; i < NX; ++i) {
            row_zero(ROW(T, i));
            for (int j = 0; j < NX; ++j)
                row_axpy(ROW(T, i), Wm[i * NX + j], ROW(Pk, j));
        }
        for (int i = 0; i < NX; ++i)
            for (int a = 0; a < W; ++a) {
                const double pa = LANE(ROW(Pk, i), a);
                if (pa == 0.0)
                    continue;
                row_axpy(ROW(Qk, a), pa, ROW(T, i));
            }
        for (int i = 0; i < NX; ++i)
            for (int j = 0; j < NX; ++j)
                Wm[i * NX + j] = LANE(ROW(Qk, i), j);
    }
    if (!hess)
        return J;

    /* forward: the condensed Hessian from S_k = d x_k / dz, rows padded to nzp (a multiple of 8)
       so that the sums run over whole blocks of columns; each sum over i or l in order. Columns
       at and beyond ncol are structurally zero: computing them only writes zeros. */
    for (int e = 0; e < nz * nz; ++e)
        hess[e] = 0.0;
    const int nzp = (nz + 7) & ~7;
    double* S = S0;
    double* Sn = S1;
    for (int e = 0; e < NX * nzp; ++e) {
        S[e] = 0.0;
        Sn[e] = 0.0;
    }
    DOUBLE_BUFFER(sums, (NU > 0 ? NU : 1) * nzp, sums); /* [NU x nzp] */
    for (int k = 0; k < N; ++k) {
        const int b = block_of(k, n_ctr), bnu = b * NU, ncol = (b + 1) * NU, ncolp = (ncol + 7) & ~7;
        const double* Pk = stepP + k * PN;
        const double* Qk = stepQ + k * W * W;
        if (k > 0) {
            for (int j = 0; j < NU; ++j)
                for (int c0 = 0; c0 < ncolp; c0 += 8) {
                    BLOCK(acc);
                    for (int i = 0; i < NX; ++i)
                        block_axpy(acc, S + i * nzp + c0, Qk[i * W + NX + j]);
                    block_store(sums + j * nzp + c0, acc);
                }
            for (int col = 0; col < ncol; ++col)
                for (int j = 0; j < NU; ++j) {
                    hess[col + (bnu + j) * nz] += sums[j * nzp + col];
                    hess[bnu + j + col * nz] += sums[j * nzp + col];
                }
        }
        for (int i = 0; i < NU; ++i)
            for (int j = 0; j < NU; ++j)
                hess[bnu + i + (bnu + j) * nz] += Qk[(NX + i) * W + NX + j];
        if (k == N - 1)
            break;
        for (int i = 0; i < NX; ++i) {
            double* Si = Sn + i * nzp;
            for (int c0 = 0; c0 < ncolp; c0 += 8) {
                BLOCK(acc);
                if (k > 0)
                    for (int l = 0; l < NX; ++l)
                        block_axpy(acc, S + l * nzp + c0, Pk[i * W + l]);
                block_store(Si + c0, acc);
            }
            for (int j = 0; j < NU; ++j)
                Si[bnu + j] += Pk[i * W + NX + j];
        }
        double* t = S;
        S = Sn;
        Sn = t;
    }
    return J;
}
