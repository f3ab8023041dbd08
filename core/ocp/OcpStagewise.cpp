// J(z) and its stage-wise condensed derivatives (see Ocp.h).
//
// Prediction step k applies block b(k) = min(k, n_ctr - 1) and maps x_k to x_{k+1} through
// n_steps RK4 sub-steps. Within the step we carry P = d x / d(x_k, u) [nx x (nx+nu)] and sum the
// local Gauss-Newton model of the step's stage costs and penalties in (x_k, u):
//     q_k = sum_s G_s' grad(l_s),   Q_k = sum_s G_s' Hess(l_s) G_s  (+ the penalty rows),
// with G_s = [P_s; 0 I]. With A_k, B_k the two blocks of P at the step's end, the terminal
// Psi and (lambda, W) the gradient and Gauss-Newton Hessian of the cost-to-go in x:
//     lambda_N = rho_f Psi_x,   W_N = rho_f Psi_xx,
//     [W_k M_k; M_k' R_k] = Q_k + P_k' W_{k+1} P_k,   lambda_k = q_k,x + A_k' lambda_{k+1},
//     dJ/du_b += q_k,u + B_k' lambda_{k+1}.
// Telescoping sum_k S_k' Q_k,xx S_k with S_{k+1} = A_k S_k + B_k E_b (S_k = d x_k / dz) gives
// the condensed Hessian
//     H = sum_k E_b' R_k E_b + S_k' M_k E_b + E_b' M_k' S_k,
// so only the final forward sweep touches nz, once per prediction step.
//
// All buffers are row-major and preallocated in the workspace: nothing is allocated here.
#include "ocp/Ocp.h"
#include "ocp/OcpNative.h"

#include <algorithm>
#include <cmath>

namespace mpct {

namespace {

/// Writes p and q after x and u in a frame's inputs.
void loadParameters(TapeFrame& fr, const Model& m, const OcpContext& ctx)
{
    double* in = fr.inputs() + m.nx() + m.nu();
    std::copy(ctx.p, ctx.p + m.np(), in);
    std::copy(ctx.q, ctx.q + m.nq(), in + m.np());
}

void loadControls(TapeFrame& fr, const Model& m, const double* u) { std::copy(u, u + m.nu(), fr.inputs() + m.nx()); }

void loadState(TapeFrame& fr, const double* x, int nx) { std::copy(x, x + nx, fr.inputs()); }

/// Q (n x n) += v (a b' + b a') / (1 + [a == b]) for rows a, b: the symmetric contribution
/// of one upper-triangle entry of a Hessian.
inline void addSymmetric(double* Q, const double* a, const double* b, double v, bool same, int n)
{
    for (int i = 0; i < n; ++i) {
        const double ai = a[i], bi = b[i];
        if (same) {
            if (ai == 0.0)
                continue;
            const double w = v * ai;
            for (int j = 0; j < n; ++j)
                Q[i * n + j] += w * a[j];
        } else {
            if (ai == 0.0 && bi == 0.0)
                continue;
            for (int j = 0; j < n; ++j)
                Q[i * n + j] += v * (ai * b[j] + bi * a[j]);
        }
    }
}

/// x += h/6 (k1 + 2 k2 + 2 k3 + k4), the slopes stored one after the other in kv [4 x nx].
inline void rk4Advance(double* x, const double* kv, int nx, double h)
{
    for (int i = 0; i < nx; ++i)
        x[i] += (h / 6.0) * (kv[i] + 2.0 * kv[nx + i] + 2.0 * kv[2 * nx + i] + kv[3 * nx + i]);
}

constexpr double kRk4Stage[4] = {0.0, 0.5, 0.5, 1.0};  // stage offsets, in units of h
constexpr double kRk4Weight[4] = {1.0, 2.0, 2.0, 1.0}; // weights, in units of h / 6

} // namespace

double Ocp::evaluateValues(const double* z, const OcpContext& ctx, OcpWorkspace& ws) const
{
    const Model& m = *m_model;
    const int nx = m.nx(), nu = m.nu(), nc = m.nc();
    const double h = m_h, w = h / m_pi.N_pred, wc = m_pi.rho_cstr / m_pi.N_pred;
    double* x = ws.xv.data();
    if (m_native) {
        const int dims[4] = {m_pi.N_pred, m_pi.n_ctr, m_nSteps, nz()};
        const double scalars[4] = {h, w, wc, m_pi.rho_f};
        return m_native->cost(z, ctx.x0, ctx.p, ctx.q, dims, scalars, x);
    }
    loadParameters(ws.psi, m, ctx);
    for (TapeFrame* fr : {&ws.f, &ws.l, &ws.c})
        loadParameters(*fr, m, ctx);
    double* kv = ws.kv.data();
    std::copy(ctx.x0, ctx.x0 + nx, x);

    double J = 0.0;
    for (int k = 0; k < m_pi.N_pred; ++k) {
        const double* u = z + std::min(k, m_pi.n_ctr - 1) * nu;
        loadControls(ws.f, m, u);
        loadControls(ws.l, m, u);
        if (nc)
            loadControls(ws.c, m, u);
        for (int s = 0; s < m_nSteps; ++s) {
            for (int st = 0; st < 4; ++st) {
                double* xin = ws.f.inputs();
                const double cs = kRk4Stage[st] * h;
                for (int i = 0; i < nx; ++i)
                    xin[i] = st == 0 ? x[i] : x[i] + cs * kv[(st - 1) * nx + i];
                ws.f.run();
                for (int i = 0; i < nx; ++i)
                    kv[st * nx + i] = ws.f.out(i);
            }
            rk4Advance(x, kv, nx, h);
            loadState(ws.l, x, nx);
            ws.l.run();
            J += w * ws.l.out(0);
            if (nc) {
                loadState(ws.c, x, nx);
                ws.c.run();
                for (int i = 0; i < nc; ++i) {
                    const double v = ws.c.out(i);
                    if (v > 0)
                        J += wc * v * v;
                }
            }
        }
    }
    loadState(ws.psi, x, nx);
    ws.psi.run();
    return J + m_pi.rho_f * ws.psi.out(0);
}

double Ocp::evaluateStagewise(const double* z, const OcpContext& ctx, OcpWorkspace& ws, double* grad,
                              double* hess) const
{
    // Rows of the (x, u) matrices are padded to a compile-time width where they fit, so that the
    // inner loops have fixed length (unrolled and vectorised); padding entries stay zero.
    if (m_native) {
        const int N = m_pi.N_pred;
        const int dims[4] = {N, m_pi.n_ctr, m_nSteps, nz()};
        const double scalars[4] = {m_h, m_h / N, m_pi.rho_cstr / N, m_pi.rho_f};
        return m_native->evaluate(z, ctx.x0, ctx.p, ctx.q, dims, scalars, grad, hess, ws.xv.data(), ws.stepP.data(),
                                  ws.stepq.data(), ws.stepQ.data(), ws.S0.data(), ws.S1.data());
    }
    switch (ws.stride) {
    case 8: return stagewise<8>(z, ctx, ws, grad, hess);
    case 16: return stagewise<16>(z, ctx, ws, grad, hess);
    default: return stagewise<0>(z, ctx, ws, grad, hess);
    }
}

template <int Width>
void Ocp::rk4WithSensitivities(OcpWorkspace& ws) const
{
    const int nx = m_model->nx(), nxu = Width > 0 ? Width : ws.stride, PN = nx * nxu;
    const double h = m_h;
    const double* fReg = ws.fJac.registers();
    const Tape& fTape = m_model->dynamicsJacobian();
    double* x = ws.xv.data();
    double* kv = ws.kv.data();
    double* P = ws.G.data(); // the top nx rows of G = [P; 0 I]
    double* Ps = ws.Ps.data();
    // RK4 on (x, P): the slope of P at a stage is fx Ps + [0 fu].
    for (int st = 0; st < 4; ++st) {
        double* xin = ws.fJac.inputs();
        const double cs = kRk4Stage[st] * h;
        const double* Pin = P;
        if (st == 0) {
            std::copy(x, x + nx, xin);
        } else {
            const double* kPrev = ws.KP.data() + (st - 1) * PN;
            for (int i = 0; i < nx; ++i)
                xin[i] = x[i] + cs * kv[(st - 1) * nx + i];
            for (int e = 0; e < PN; ++e)
                Ps[e] = P[e] + cs * kPrev[e];
            Pin = Ps;
        }
        ws.fJac.run();
        for (int i = 0; i < nx; ++i)
            kv[st * nx + i] = fReg[fTape.outputRegister(i)];
        double* K = ws.KP.data() + st * PN;
        std::fill(K, K + PN, 0.0);
        for (const StageEntry& e : m_sp.fx) {
            const double v = fReg[e.reg];
            const double* src = Pin + e.j * nxu;
            double* dst = K + e.i * nxu;
            for (int c = 0; c < nxu; ++c)
                dst[c] += v * src[c];
        }
        for (const StageEntry& e : m_sp.fu)
            K[e.i * nxu + nx + e.j] += fReg[e.reg];
    }
    rk4Advance(x, kv, nx, h);
    const double* K0 = ws.KP.data();
    for (int e = 0; e < PN; ++e)
        P[e] += (h / 6.0) * (K0[e] + kRk4Weight[1] * K0[PN + e] + kRk4Weight[2] * K0[2 * PN + e] + K0[3 * PN + e]);
}

template <int Width>
void Ocp::addStageCost(OcpWorkspace& ws, double w, bool hess, double& J) const
{
    // At the end of the sub-step: q += w G' grad l, Q += w G' Hess(l) G.
    const Model& m = *m_model;
    const int nx = m.nx(), nu = m.nu(), nxu = Width > 0 ? Width : ws.stride;
    const double* lReg = ws.lDer.registers();
    const Tape& lTape = m.stageCostDerivatives();
    const double* P = ws.G.data();
    double* q = ws.q.data();
    loadState(ws.lDer, ws.xv.data(), nx);
    ws.lDer.run();
    J += w * lReg[lTape.outputRegister(0)];
    for (int i = 0; i < nx; ++i) {
        const double v = w * lReg[lTape.outputRegister(1 + i)];
        for (int c = 0; c < nxu; ++c)
            q[c] += v * P[i * nxu + c];
    }
    for (int j = 0; j < nu; ++j)
        q[nx + j] += w * lReg[lTape.outputRegister(1 + nx + j)];
    if (hess)
        for (const StageEntry& e : m_sp.lzz)
            addSymmetric(ws.Q.data(), ws.G.data() + e.i * nxu, ws.G.data() + e.j * nxu, w * lReg[e.reg], e.i == e.j,
                         nxu);
}

template <int Width>
void Ocp::addConstraints(OcpWorkspace& ws, double wc, bool hess, double& J) const
{
    // rho_cstr max(0, c_i)^2, with the row dc_i/d(x_k, u) = cx_i P + [0 cu_i].
    const Model& m = *m_model;
    const int nx = m.nx(), nc = m.nc(), nxu = Width > 0 ? Width : ws.stride;
    const double* cReg = ws.cJac.registers();
    const Tape& cTape = m.constraintsJacobian();
    const double* P = ws.G.data();
    double* q = ws.q.data();
    double* row = ws.r.data();
    loadState(ws.cJac, ws.xv.data(), nx);
    ws.cJac.run();
    for (int ci = 0; ci < nc; ++ci) {
        const double v = cReg[cTape.outputRegister(ci)];
        if (!(v > 0))
            continue;
        J += wc * v * v;
        std::fill(row, row + nxu, 0.0);
        for (const StageEntry& e : m_sp.cx)
            if (e.i == ci) {
                const double a = cReg[e.reg];
                for (int c = 0; c < nxu; ++c)
                    row[c] += a * P[e.j * nxu + c];
            }
        for (const StageEntry& e : m_sp.cu)
            if (e.i == ci)
                row[nx + e.j] += cReg[e.reg];
        for (int c = 0; c < nxu; ++c)
            q[c] += 2.0 * wc * v * row[c];
        if (hess)
            addSymmetric(ws.Q.data(), row, row, 2.0 * wc, true, nxu);
    }
}

template <int Width>
double Ocp::forwardSweep(const double* z, const OcpContext& ctx, OcpWorkspace& ws, bool hess) const
{
    const Model& m = *m_model;
    const int nx = m.nx(), nu = m.nu(), nc = m.nc(), N = m_pi.N_pred;
    const int nxu = Width > 0 ? Width : ws.stride; // row stride of every (x, u) buffer
    const int PN = nx * nxu;                       // entries of P
    const double w = m_h / N, wc = m_pi.rho_cstr / N;
    for (TapeFrame* fr : {&ws.fJac, &ws.lDer, &ws.cJac})
        loadParameters(*fr, m, ctx);
    double* P = ws.G.data(); // the top nx rows of G = [P; 0 I]
    double* q = ws.q.data();
    double* Q = ws.Q.data();
    std::copy(ctx.x0, ctx.x0 + nx, ws.xv.data());

    // Simulate, and per step P, q_k, Q_k.
    double J = 0.0;
    for (int k = 0; k < N; ++k) {
        const double* u = z + std::min(k, m_pi.n_ctr - 1) * nu;
        loadControls(ws.fJac, m, u);
        loadControls(ws.lDer, m, u);
        if (nc)
            loadControls(ws.cJac, m, u);
        std::fill(P, P + PN, 0.0);
        for (int i = 0; i < nx; ++i)
            P[i * nxu + i] = 1.0;
        std::fill(q, q + nxu, 0.0);
        if (hess)
            std::fill(Q, Q + nxu * nxu, 0.0);
        for (int s = 0; s < m_nSteps; ++s) {
            rk4WithSensitivities<Width>(ws);
            addStageCost<Width>(ws, w, hess, J);
            if (nc)
                addConstraints<Width>(ws, wc, hess, J);
        }
        std::copy(P, P + PN, ws.stepP.data() + k * PN);
        std::copy(q, q + nxu, ws.stepq.data() + k * nxu);
        if (hess)
            std::copy(Q, Q + nxu * nxu, ws.stepQ.data() + k * nxu * nxu);
    }
    return J;
}

template <int Width>
double Ocp::stagewise(const double* z, const OcpContext& ctx, OcpWorkspace& ws, double* grad, double* hess) const
{
    const Model& m = *m_model;
    const int nx = m.nx(), nu = m.nu(), nz = this->nz(), N = m_pi.N_pred;
    const int nxu = Width > 0 ? Width : ws.stride;
    const int PN = nx * nxu;
    double J = forwardSweep<Width>(z, ctx, ws, hess != nullptr);
    const double* x = ws.xv.data();
    loadParameters(ws.psiDer, m, ctx);

    // ---- terminal penalty -------------------------------------------------------------------
    loadState(ws.psiDer, x, nx);
    ws.psiDer.run();
    J += m_pi.rho_f * ws.psiDer.out(0);
    if (!grad)
        return J;
    double* lam = ws.lam.data();
    double* W = ws.Wm.data();
    for (int i = 0; i < nx; ++i) {
        lam[i] = m_pi.rho_f * ws.psiDer.out(1 + i);
        if (hess)
            for (int j = 0; j < nx; ++j)
                W[i * nx + j] = m_pi.rho_f * ws.psiDer.out(1 + nx + i * nx + j);
    }

    // ---- backward: adjoint gradient and cost-to-go Hessian ----------------------------------
    std::fill(grad, grad + nz, 0.0);
    double* vt = ws.vt.data();
    double* T = ws.WP.data();
    for (int k = N - 1; k >= 0; --k) {
        const int bnu = std::min(k, m_pi.n_ctr - 1) * nu;
        const double* Pk = ws.stepP.data() + k * PN;
        const double* qk = ws.stepq.data() + k * nxu;
        std::copy(qk, qk + nxu, vt);
        for (int i = 0; i < nx; ++i)
            for (int c = 0; c < nxu; ++c)
                vt[c] += Pk[i * nxu + c] * lam[i];
        for (int j = 0; j < nu; ++j)
            grad[bnu + j] += vt[nx + j];
        std::copy(vt, vt + nx, lam);
        if (!hess)
            continue;
        // Q_k + P' W P, in place: it then holds [W_k M_k; M_k' R_k].
        double* Qk = ws.stepQ.data() + k * nxu * nxu;
        std::fill(T, T + nx * nxu, 0.0);
        for (int i = 0; i < nx; ++i)
            for (int j = 0; j < nx; ++j) {
                const double wij = W[i * nx + j];
                for (int c = 0; c < nxu; ++c)
                    T[i * nxu + c] += wij * Pk[j * nxu + c];
            }
        for (int i = 0; i < nx; ++i)
            for (int a = 0; a < nxu; ++a) {
                const double pa = Pk[i * nxu + a];
                if (pa == 0.0)
                    continue;
                for (int c = 0; c < nxu; ++c)
                    Qk[a * nxu + c] += pa * T[i * nxu + c];
            }
        for (int i = 0; i < nx; ++i)
            for (int j = 0; j < nx; ++j)
                W[i * nx + j] = Qk[i * nxu + j];
    }
    if (!hess)
        return J;

    // ---- forward: condensed Hessian from S_k = d x_k / dz -----------------------------------
    std::fill(hess, hess + nz * nz, 0.0);
    double* S = ws.S0.data();
    double* Sn = ws.S1.data();
    std::fill(S, S + nx * nz, 0.0);
    std::fill(Sn, Sn + nx * nz, 0.0);
    auto H = [&](int r, int c) -> double& { return hess[r + c * nz]; }; // column-major
    for (int k = 0; k < N; ++k) {
        const int b = std::min(k, m_pi.n_ctr - 1), bnu = b * nu, ncol = (b + 1) * nu;
        const double* Pk = ws.stepP.data() + k * PN;
        const double* Qk = ws.stepQ.data() + k * nxu * nxu;
        if (k > 0)
            for (int col = 0; col < ncol; ++col)
                for (int j = 0; j < nu; ++j) {
                    double sum = 0.0;
                    for (int i = 0; i < nx; ++i)
                        sum += S[i * nz + col] * Qk[i * nxu + nx + j];
                    H(col, bnu + j) += sum;
                    H(bnu + j, col) += sum;
                }
        for (int i = 0; i < nu; ++i)
            for (int j = 0; j < nu; ++j)
                H(bnu + i, bnu + j) += Qk[(nx + i) * nxu + nx + j];
        if (k == N - 1)
            break;
        for (int i = 0; i < nx; ++i) {
            for (int col = 0; col < ncol; ++col) {
                double sum = 0.0;
                if (k > 0)
                    for (int l = 0; l < nx; ++l)
                        sum += Pk[i * nxu + l] * S[l * nz + col];
                Sn[i * nz + col] = sum;
            }
            for (int j = 0; j < nu; ++j)
                Sn[i * nz + bnu + j] += Pk[i * nxu + nx + j];
        }
        std::swap(S, Sn);
    }
    return J;
}

} // namespace mpct
