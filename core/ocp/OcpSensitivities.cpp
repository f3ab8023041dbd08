// Forward sensitivities S = dx/dz (and, for the exact Hessian, their second order) through
// the RK4 recursion: the direct formulas, O(nx^2 nz) per sub-step for S and O(nz^2) for the
// Hessian sums. Used for the exact Hessian and as the reference the stage-wise path is tested on.
#include "ocp/Ocp.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace mpct {

using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using ConstRowMap = Eigen::Map<const RowMat>;
using ConstVecMap = Eigen::Map<const Eigen::VectorXd>;

namespace {
void ensureSecondOrder(OcpWorkspace& ws, const Model& m, int nz)
{
    if (static_cast<int>(ws.T.size()) == m.nx() && (ws.T.empty() || ws.T[0].rows() == nz))
        return;
    auto init = [&](std::vector<Eigen::MatrixXd>& v) {
        v.assign(static_cast<size_t>(m.nx()), Eigen::MatrixXd::Zero(nz, nz));
    };
    init(ws.T);
    init(ws.Ts);
    for (auto& k : ws.KT)
        init(k);
    const int nxu = m.nx() + m.nu();
    ws.fHessOut.assign(static_cast<size_t>(m.nx() * nxu * nxu), 0.0);
    ws.cHessOut.assign(static_cast<size_t>(m.nc() * nxu * nxu), 0.0);
    ws.hessEntries.assign(std::max(m.dynamicsHessianEntries().size(), m.constraintsHessianEntries().size()), 0.0);
    ws.V.setZero(nz, nz);
}
/// The non-zero entries of the Hessians, in their dense places [n x nxu x nxu] (the others stay 0).
void scatter(const std::vector<HessianEntry>& entries, const std::vector<double>& values, int nxu,
             std::vector<double>& dense)
{
    for (size_t k = 0; k < entries.size(); ++k) {
        const HessianEntry& e = entries[k];
        dense[(static_cast<size_t>(e.function) * static_cast<size_t>(nxu) + static_cast<size_t>(e.row)) *
                  static_cast<size_t>(nxu) +
              static_cast<size_t>(e.col)] = values[k];
    }
}
} // namespace

double Ocp::exactHessian(const double* z, const OcpContext& c, OcpWorkspace& ws, double* grad, double* hess) const
{
    ensureSecondOrder(ws, *m_model, nz());
    return evaluateSensitivities(z, c, ws, grad, hess, true);
}

double Ocp::gaussNewtonBySensitivities(const double* z, const OcpContext& c, OcpWorkspace& ws, double* grad,
                                       double* hess) const
{
    return evaluateSensitivities(z, c, ws, grad, hess, false);
}

double Ocp::evaluateSensitivities(const double* z, const OcpContext& ctx, OcpWorkspace& ws, double* gradOut,
                                  double* hessOut, bool exact) const
{
    const Model& m = *m_model;
    const int nx = m.nx(), nu = m.nu(), np = m.np(), nq = m.nq(), nc = m.nc(), nz = this->nz();
    const bool sens = gradOut != nullptr;
    const double h = m_h, invN = 1.0 / m_pi.N_pred, rhoC = m_pi.rho_cstr;

    double* in = ws.in.data();
    double* work = ws.tape.data();
    std::copy(ctx.p, ctx.p + np, in + nx + nu);
    std::copy(ctx.q, ctx.q + nq, in + nx + nu + np);

    Eigen::Map<Eigen::VectorXd> grad(gradOut, sens ? nz : 0);
    Eigen::Map<Eigen::MatrixXd> hess(hessOut, hessOut ? nz : 0, hessOut ? nz : 0);
    if (sens)
        grad.setZero();
    if (hessOut)
        hess.setZero();

    ws.x = ConstVecMap(ctx.x0, nx);
    if (sens)
        ws.S.setZero();
    exact = exact && hessOut != nullptr;
    const int nxu = nx + nu;
    if (exact)
        for (auto& t : ws.T)
            t.setZero();

    // Slope of the ODE at (xs, u) and, with sensitivities, K = fx*Ss + fu*E_b.
    auto slope = [&](int stage, int b, int ncol) {
        std::copy(ws.xs.data(), ws.xs.data() + nx, in);
        if (!sens) {
            m.dynamics().eval(in, ws.k[stage].data(), work);
            return;
        }
        m.dynamicsJacobian().eval(in, ws.fOut.data(), work);
        ws.k[stage] = ConstVecMap(ws.fOut.data(), nx);
        ConstRowMap fx(ws.fOut.data() + nx, nx, nx), fu(ws.fOut.data() + nx + nx * nx, nx, nu);
        ws.K[stage].leftCols(ncol).noalias() = fx * ws.Ss.leftCols(ncol);
        ws.K[stage].middleCols(b * nu, nu) += fu;
        if (!exact)
            return;
        // d2 k_i = sum_j fx_ij d2 xs_j + Z' H_i Z with Z = [Ss; E_b]
        m.dynamicsHessians().eval(in, ws.hessEntries.data(), work);
        scatter(m.dynamicsHessianEntries(), ws.hessEntries, nxu, ws.fHessOut);
        ws.Z.topLeftCorner(nx, ncol) = ws.Ss.leftCols(ncol);
        ws.Z.bottomLeftCorner(nu, ncol).setZero();
        ws.Z.block(nx, b * nu, nu, nu).setIdentity();
        for (int i = 0; i < nx; ++i) {
            auto KT = ws.KT[stage][static_cast<size_t>(i)].topLeftCorner(ncol, ncol);
            KT.setZero();
            for (int j = 0; j < nx; ++j)
                if (fx(i, j) != 0.0)
                    KT += fx(i, j) * ws.Ts[static_cast<size_t>(j)].topLeftCorner(ncol, ncol);
            ConstRowMap Hi(ws.fHessOut.data() + i * nxu * nxu, nxu, nxu);
            ws.W.leftCols(ncol).noalias() = Hi * ws.Z.leftCols(ncol);
            KT.noalias() += ws.Z.leftCols(ncol).transpose() * ws.W.leftCols(ncol);
        }
    };

    double J = 0.0;
    for (int kstep = 0; kstep < m_pi.N_pred; ++kstep) {
        const int b = std::min(kstep, m_pi.n_ctr - 1);
        const int ncol = (b + 1) * nu; // columns of S that can be non-zero
        const double* u = z + b * nu;
        std::copy(u, u + nu, in + nx);
        for (int s = 0; s < m_nSteps; ++s) {
            // ---- RK4 sub-step with sensitivities --------------------------------------------
            const double cs[4] = {0.0, 0.5 * h, 0.5 * h, h};
            for (int st = 0; st < 4; ++st) {
                if (st == 0) {
                    ws.xs = ws.x;
                    if (sens)
                        ws.Ss.leftCols(ncol) = ws.S.leftCols(ncol);
                } else {
                    ws.xs = ws.x + cs[st] * ws.k[st - 1];
                    if (sens)
                        ws.Ss.leftCols(ncol) = ws.S.leftCols(ncol) + cs[st] * ws.K[st - 1].leftCols(ncol);
                }
                if (exact)
                    for (int j = 0; j < nx; ++j) {
                        const size_t J = static_cast<size_t>(j);
                        if (st == 0)
                            ws.Ts[J].topLeftCorner(ncol, ncol) = ws.T[J].topLeftCorner(ncol, ncol);
                        else
                            ws.Ts[J].topLeftCorner(ncol, ncol) =
                                ws.T[J].topLeftCorner(ncol, ncol) + cs[st] * ws.KT[st - 1][J].topLeftCorner(ncol, ncol);
                    }
                slope(st, b, ncol);
            }
            ws.x += (h / 6.0) * (ws.k[0] + 2.0 * ws.k[1] + 2.0 * ws.k[2] + ws.k[3]);
            if (sens)
                ws.S.leftCols(ncol) += (h / 6.0) * (ws.K[0].leftCols(ncol) + 2.0 * ws.K[1].leftCols(ncol) +
                                                    2.0 * ws.K[2].leftCols(ncol) + ws.K[3].leftCols(ncol));
            if (exact)
                for (size_t j = 0; j < static_cast<size_t>(nx); ++j)
                    ws.T[j].topLeftCorner(ncol, ncol) +=
                        (h / 6.0) *
                        (ws.KT[0][j].topLeftCorner(ncol, ncol) + 2.0 * ws.KT[1][j].topLeftCorner(ncol, ncol) +
                         2.0 * ws.KT[2][j].topLeftCorner(ncol, ncol) + ws.KT[3][j].topLeftCorner(ncol, ncol));

            // ---- stage cost and soft constraints at the end of the sub-step -----------------
            std::copy(ws.x.data(), ws.x.data() + nx, in);
            if (!sens) {
                m.stageCost().eval(in, ws.lOut.data(), work);
                J += invN * h * ws.lOut[0];
                if (nc) {
                    m.constraints().eval(in, ws.cOut.data(), work);
                    for (int i = 0; i < nc; ++i) {
                        const double v = ws.cOut[static_cast<size_t>(i)];
                        if (v > 0)
                            J += invN * rhoC * v * v;
                    }
                }
                continue;
            }
            m.stageCostDerivatives().eval(in, ws.lOut.data(), work);
            const double* L = ws.lOut.data();
            J += invN * h * L[0];
            ConstVecMap lx(L + 1, nx), lu(L + 1 + nx, nu);
            grad.head(ncol).noalias() += (invN * h) * (ws.S.leftCols(ncol).transpose() * lx);
            grad.segment(b * nu, nu) += (invN * h) * lu;
            if (hessOut) {
                ConstRowMap Lzz(L + 1 + nx + nu, nx + nu, nx + nu);
                ws.Z.topLeftCorner(nx, ncol) = ws.S.leftCols(ncol);
                ws.Z.bottomLeftCorner(nu, ncol).setZero();
                ws.Z.block(nx, b * nu, nu, nu).setIdentity();
                ws.W.leftCols(ncol).noalias() = Lzz * ws.Z.leftCols(ncol);
                hess.topLeftCorner(ncol, ncol).noalias() +=
                    (invN * h) * (ws.Z.leftCols(ncol).transpose() * ws.W.leftCols(ncol));
                if (exact)
                    for (int k = 0; k < nx; ++k)
                        hess.topLeftCorner(ncol, ncol) +=
                            (invN * h * lx[k]) * ws.T[static_cast<size_t>(k)].topLeftCorner(ncol, ncol);
            }
            if (nc) {
                m.constraintsJacobian().eval(in, ws.cOut.data(), work);
                if (exact) {
                    m.constraintsHessians().eval(in, ws.hessEntries.data(), work);
                    scatter(m.constraintsHessianEntries(), ws.hessEntries, nxu, ws.cHessOut);
                    // Z = [S; E_b] at the end of the sub-step (the stage-cost block may not have set it)
                    ws.Z.topLeftCorner(nx, ncol) = ws.S.leftCols(ncol);
                    ws.Z.bottomLeftCorner(nu, ncol).setZero();
                    ws.Z.block(nx, b * nu, nu, nu).setIdentity();
                }
                ConstRowMap cx(ws.cOut.data() + nc, nc, nx), cu(ws.cOut.data() + nc + nc * nx, nc, nu);
                for (int i = 0; i < nc; ++i) {
                    const double v = ws.cOut[static_cast<size_t>(i)];
                    if (v <= 0)
                        continue;
                    J += invN * rhoC * v * v;
                    // d(c_i)/dz = cx_i S + cu_i E_b
                    ws.row.head(ncol).noalias() = cx.row(i) * ws.S.leftCols(ncol);
                    ws.row.segment(b * nu, nu) += cu.row(i);
                    grad.head(ncol) += (2.0 * invN * rhoC * v) * ws.row.head(ncol).transpose();
                    if (hessOut)
                        hess.topLeftCorner(ncol, ncol).noalias() +=
                            (2.0 * invN * rhoC) * (ws.row.head(ncol).transpose() * ws.row.head(ncol));
                    if (exact) { // + 2 rho c_i d2 c_i
                        auto V = ws.V.topLeftCorner(ncol, ncol);
                        ConstRowMap Ci(ws.cHessOut.data() + i * nxu * nxu, nxu, nxu);
                        ws.W.leftCols(ncol).noalias() = Ci * ws.Z.leftCols(ncol);
                        V.noalias() = ws.Z.leftCols(ncol).transpose() * ws.W.leftCols(ncol);
                        for (int k = 0; k < nx; ++k)
                            if (cx(i, k) != 0.0)
                                V += cx(i, k) * ws.T[static_cast<size_t>(k)].topLeftCorner(ncol, ncol);
                        hess.topLeftCorner(ncol, ncol) += (2.0 * invN * rhoC * v) * V;
                    }
                }
            }
        }
    }

    // ---- terminal penalty ------------------------------------------------------------------
    std::copy(ws.x.data(), ws.x.data() + nx, in);
    if (!sens) {
        m.terminalCost().eval(in, ws.psiOut.data(), work);
        return J + m_pi.rho_f * ws.psiOut[0];
    }
    m.terminalCostDerivatives().eval(in, ws.psiOut.data(), work);
    J += m_pi.rho_f * ws.psiOut[0];
    ConstVecMap px(ws.psiOut.data() + 1, nx);
    grad.noalias() += m_pi.rho_f * (ws.S.transpose() * px);
    if (hessOut) {
        ConstRowMap pxx(ws.psiOut.data() + 1 + nx, nx, nx);
        ws.W.topRows(nx).noalias() = pxx * ws.S;
        hess.noalias() += m_pi.rho_f * (ws.S.transpose() * ws.W.topRows(nx));
        if (exact)
            for (int k = 0; k < nx; ++k)
                hess += (m_pi.rho_f * px[k]) * ws.T[static_cast<size_t>(k)];
    }
    return J;
}

} // namespace mpct
