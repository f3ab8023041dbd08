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
    return withMoves(z, c, evaluateSensitivities(z, c, ws, grad, hess, true), grad, hess);
}

double Ocp::gaussNewtonBySensitivities(const double* z, const OcpContext& c, OcpWorkspace& ws, double* grad,
                                       double* hess) const
{
    return withMoves(z, c, evaluateSensitivities(z, c, ws, grad, hess, false), grad, hess);
}

namespace {

/// One evaluation of Ocp::evaluateSensitivities: the RK4 recursion with S = dx/dz (and, for the
/// exact Hessian, its second order T), the stage terms after each sub-step and the terminal
/// penalty, each sum taken in the order the reference formulas give.
class SensitivitySweep {
public:
    SensitivitySweep(const Model& model, const DesignVector& pi, double step, OcpWorkspace& workspace, double* gradOut,
                     double* hessOut, bool exactHessian, int nzz)
        : m(model), ws(workspace), nx(m.nx()), nu(m.nu()), nc(m.nc()), nz(nzz), nxu(nx + nu), sens(gradOut != nullptr),
          exact(exactHessian && hessOut != nullptr), hasHess(hessOut != nullptr), h(step), invN(1.0 / pi.N_pred),
          rhoC(pi.rho_cstr), rhoF(pi.rho_f), in(ws.in.data()), work(ws.tape.data()), grad(gradOut, sens ? nz : 0),
          hess(hessOut, hessOut ? nz : 0, hessOut ? nz : 0)
    {
    }
    /// Slope of the ODE at (xs, u) and, with sensitivities, K = fx*Ss + fu*E_b.
    void slope(int stage, int b, int ncol);
    /// One RK4 sub-step of x, S and T with control block b (ncol: the columns of S that can be non-zero).
    void subStep(int b, int ncol);
    /// The stage cost and the soft constraints at the end of the sub-step, into J, grad and hess.
    void stageTerms(int b, int ncol);
    /// Adds the terminal penalty; returns J.
    double terminal();

    const Model& m;
    OcpWorkspace& ws;
    const int nx, nu, nc, nz, nxu;
    const bool sens, exact, hasHess;
    const double h, invN, rhoC, rhoF;
    double* in;
    double* work;
    Eigen::Map<Eigen::VectorXd> grad;
    Eigen::Map<Eigen::MatrixXd> hess;
    double J = 0.0;
};

void SensitivitySweep::slope(int stage, int b, int ncol)
{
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
}

void SensitivitySweep::subStep(int b, int ncol)
{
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
                const size_t jj = static_cast<size_t>(j);
                if (st == 0)
                    ws.Ts[jj].topLeftCorner(ncol, ncol) = ws.T[jj].topLeftCorner(ncol, ncol);
                else
                    ws.Ts[jj].topLeftCorner(ncol, ncol) =
                        ws.T[jj].topLeftCorner(ncol, ncol) + cs[st] * ws.KT[st - 1][jj].topLeftCorner(ncol, ncol);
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
                (h / 6.0) * (ws.KT[0][j].topLeftCorner(ncol, ncol) + 2.0 * ws.KT[1][j].topLeftCorner(ncol, ncol) +
                             2.0 * ws.KT[2][j].topLeftCorner(ncol, ncol) + ws.KT[3][j].topLeftCorner(ncol, ncol));
}

void SensitivitySweep::stageTerms(int b, int ncol)
{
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
        return;
    }
    m.stageCostDerivatives().eval(in, ws.lOut.data(), work);
    const double* L = ws.lOut.data();
    J += invN * h * L[0];
    ConstVecMap lx(L + 1, nx), lu(L + 1 + nx, nu);
    grad.head(ncol).noalias() += (invN * h) * (ws.S.leftCols(ncol).transpose() * lx);
    grad.segment(b * nu, nu) += (invN * h) * lu;
    if (hasHess) {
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
            if (hasHess)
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

double SensitivitySweep::terminal()
{
    std::copy(ws.x.data(), ws.x.data() + nx, in);
    if (!sens) {
        m.terminalCost().eval(in, ws.psiOut.data(), work);
        return J + rhoF * ws.psiOut[0];
    }
    m.terminalCostDerivatives().eval(in, ws.psiOut.data(), work);
    J += rhoF * ws.psiOut[0];
    ConstVecMap px(ws.psiOut.data() + 1, nx);
    grad.noalias() += rhoF * (ws.S.transpose() * px);
    if (hasHess) {
        ConstRowMap pxx(ws.psiOut.data() + 1 + nx, nx, nx);
        ws.W.topRows(nx).noalias() = pxx * ws.S;
        hess.noalias() += rhoF * (ws.S.transpose() * ws.W.topRows(nx));
        if (exact)
            for (int k = 0; k < nx; ++k)
                hess += (rhoF * px[k]) * ws.T[static_cast<size_t>(k)];
    }
    return J;
}

} // namespace

double Ocp::evaluateSensitivities(const double* z, const OcpContext& ctx, OcpWorkspace& ws, double* gradOut,
                                  double* hessOut, bool exact) const
{
    const Model& m = *m_model;
    const int nx = m.nx(), nu = m.nu(), np = m.np(), nq = m.nq();
    SensitivitySweep sweep(m, m_pi, m_h, ws, gradOut, hessOut, exact, this->nz());
    std::copy(ctx.p, ctx.p + np, sweep.in + nx + nu);
    std::copy(ctx.q, ctx.q + nq, sweep.in + nx + nu + np);
    if (sweep.sens)
        sweep.grad.setZero();
    if (hessOut)
        sweep.hess.setZero();
    ws.x = ConstVecMap(ctx.x0, nx);
    if (sweep.sens)
        ws.S.setZero();
    if (sweep.exact)
        for (auto& t : ws.T)
            t.setZero();
    for (int kstep = 0; kstep < m_pi.N_pred; ++kstep) {
        const int b = std::min(kstep, m_pi.n_ctr - 1);
        const int ncol = (b + 1) * nu; // columns of S that can be non-zero
        const double* u = z + b * nu;
        std::copy(u, u + nu, sweep.in + nx);
        for (int s = 0; s < m_nSteps; ++s) {
            sweep.subStep(b, ncol);
            sweep.stageTerms(b, ncol);
        }
    }
    return sweep.terminal();
}

} // namespace mpct
