#include "ocp/Ocp.h"

#include "ocp/mpct_moves.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mpct {

Ocp::Ocp(std::shared_ptr<const OcpModel> model, const DesignVector& pi)
    : m_ocpModel(std::move(model)), m_model(&m_ocpModel->model()), m_pi(pi)
{
    m_pi.validate();
    if (nz() > kMaxDecisionVariables)
        throw std::invalid_argument("setting: n_ctr x nu = " + std::to_string(nz()) + " decision variables, at most " +
                                    std::to_string(kMaxDecisionVariables) + " (the dense Hessian would not fit)");
    m_nSteps = m_pi.nSteps();
    m_tauU = m_pi.tauU(m_model->problem().tau);
    m_h = m_tauU / m_nSteps;
    const Problem& p = m_model->problem();
    for (int b = 0; b < m_pi.n_ctr; ++b)
        for (int j = 0; j < m_model->nu(); ++j) {
            m_zMin.push_back(p.uMin[static_cast<size_t>(j)]);
            m_zMax.push_back(p.uMax[static_cast<size_t>(j)]);
        }

    if (p.moves.any()) {
        const size_t nu = static_cast<size_t>(m_model->nu());
        m_moveWeight = p.moves.weight.empty() ? std::vector<double>(nu, 0.0) : p.moves.weight;
        m_moveLimit.assign(nu, HUGE_VAL);
        for (size_t j = 0; j < p.moves.rateMax.size(); ++j)
            if (std::isfinite(p.moves.rateMax[j]))
                m_moveLimit[j] = p.moves.rateMax[j] * m_tauU;
        m_firstUPrev = p.firstUPrev();
    }

    m_native = m_ocpModel->native();
    if (!m_native)
        m_tables = sweepTables(*m_model);
}

double Ocp::withMoves(const double* z, const OcpContext& c, double J, double* grad, double* hess) const
{
    if (!hasMoves())
        return J;
    const std::array<double, 2> s = moveScalars();
    return J + mpct_moves(z, c.uPrev ? c.uPrev : m_firstUPrev.data(), m_pi.n_ctr, m_model->nu(), m_moveWeight.data(),
                          m_moveLimit.data(), s[0], s[1], grad, hess);
}

StageSparsity StageSparsity::of(const Model& m)
{
    const int nx = m.nx(), nu = m.nu(), nc = m.nc(), nxu = nx + nu;
    auto collect = [](const Tape& t, int offset, int rows, int cols, bool upperOnly) {
        std::vector<StageEntry> v;
        for (int i = 0; i < rows; ++i)
            for (int j = upperOnly ? i : 0; j < cols; ++j) {
                const int out = offset + i * cols + j;
                if (!t.isZeroOutput(out))
                    v.push_back(StageEntry{i, j, out, t.outputRegister(out)});
            }
        return v;
    };
    StageSparsity s;
    s.fx = collect(m.dynamicsJacobian(), nx, nx, nx, false);
    s.fu = collect(m.dynamicsJacobian(), nx + nx * nx, nx, nu, false);
    s.cx = collect(m.constraintsJacobian(), nc, nc, nx, false);
    s.cu = collect(m.constraintsJacobian(), nc + nc * nx, nc, nu, false);
    s.lzz = collect(m.stageCostDerivatives(), 1 + nxu, nxu, nxu, true);
    return s;
}

std::vector<double> Ocp::initialGuess() const
{
    const std::vector<double> u = m_model->problem().nominalU();
    std::vector<double> z;
    for (int b = 0; b < m_pi.n_ctr; ++b)
        z.insert(z.end(), u.begin(), u.end());
    return z;
}

void Ocp::shift(const double* z, double* out) const
{
    const int nu = m_model->nu(), n = m_pi.n_ctr;
    for (int b = 0; b < n; ++b) {
        const int src = std::min(b + 1, n - 1);
        std::copy(z + src * nu, z + (src + 1) * nu, out + b * nu);
    }
}

std::unique_ptr<OcpWorkspace> Ocp::makeWorkspace() const { return std::make_unique<OcpWorkspace>(*this); }

OcpWorkspace::OcpWorkspace(const Ocp& ocp)
    : f(ocp.model().dynamics()), fJac(ocp.model().dynamicsJacobian()), c(ocp.model().constraints()),
      cJac(ocp.model().constraintsJacobian()), l(ocp.model().stageCost()), lDer(ocp.model().stageCostDerivatives()),
      psi(ocp.model().terminalCost()), psiDer(ocp.model().terminalCostDerivatives())
{
    const Model& m = ocp.model();
    const int nx = m.nx(), nu = m.nu(), nz = ocp.nz();
    stride = stageStride(nx, nu);
    const size_t nxu = static_cast<size_t>(stride), NX = static_cast<size_t>(nx),
                 N = static_cast<size_t>(ocp.setting().N_pred);
    xv.assign(NX, 0.0);
    kv.assign(4 * NX, 0.0);
    G.assign(nxu * nxu, 0.0);
    for (size_t j = NX; j < static_cast<size_t>(nx + nu); ++j)
        G[j * nxu + j] = 1.0; // the bottom rows [0 I] never change
    Ps.assign(NX * nxu, 0.0);
    KP.assign(2 * NX * nxu, 0.0);
    q.assign(nxu, 0.0);
    Q.assign(nxu * nxu, 0.0);
    r.assign(nxu, 0.0);
    stepP.assign(N * NX * nxu, 0.0);
    stepq.assign(N * nxu, 0.0);
    stepQ.assign(N * nxu * nxu, 0.0);
    lam.assign(NX, 0.0);
    vt.assign(nxu, 0.0);
    Wm.assign(NX * NX, 0.0);
    WP.assign(NX * nxu, 0.0);
    // rows padded to a multiple of 8 columns, so that the sweeps sum whole blocks of them
    const size_t nzPadded = (static_cast<size_t>(nz) + 7) / 8 * 8, NU = static_cast<size_t>(std::max(nu, 1));
    S0.assign(NX * nzPadded, 0.0);
    S1.assign(NX * nzPadded, 0.0);
    Ksum.assign(NX * nxu, 0.0);
    psix.assign(NX, 0.0);
    psixx.assign(NX * NX, 0.0);
    sums.assign(NU * nzPadded, 0.0);
    zeros.assign(NU, 0.0);

    in.assign(static_cast<size_t>(m.numInputs()), 0.0);
    tape.assign(static_cast<size_t>(m.workSize()), 0.0);
    fOut.assign(static_cast<size_t>(nx + nx * nx + nx * nu), 0.0);
    cOut.assign(static_cast<size_t>(m.nc() * (1 + nx + nu)), 0.0);
    lOut.assign(static_cast<size_t>(1 + (nx + nu) * (1 + nx + nu)), 0.0);
    psiOut.assign(static_cast<size_t>(1 + nx * (1 + nx)), 0.0);
    x.setZero(nx);
    xs.setZero(nx);
    S.setZero(nx, nz);
    Ss.setZero(nx, nz);
    for (int i = 0; i < 4; ++i) {
        k[i].setZero(nx);
        K[i].setZero(nx, nz);
    }
    Z.setZero(nx + nu, nz);
    W.setZero(nx + nu, nz);
    row.setZero(nz);
    // Second-order buffers are sized lazily, on the first exact-Hessian evaluation.
}

double Ocp::cost(const double* z, const OcpContext& c, OcpWorkspace& ws) const
{
    return withMoves(z, c, evaluateValues(z, c, ws, sweepDims()), nullptr, nullptr);
}

void Ocp::predict(const double* u, const OcpContext& c, OcpWorkspace& ws, double* x) const
{
    evaluateValues(u, c, ws, predictDims());
    std::copy(ws.xv.begin(), ws.xv.end(), x);
}

double Ocp::costGradient(const double* z, const OcpContext& c, OcpWorkspace& ws, double* grad) const
{
    return withMoves(z, c, evaluateStagewise(z, c, ws, grad, nullptr), grad, nullptr);
}

double Ocp::gaussNewton(const double* z, const OcpContext& c, OcpWorkspace& ws, double* grad, double* hess) const
{
    return withMoves(z, c, evaluateStagewise(z, c, ws, grad, hess), grad, hess);
}

} // namespace mpct
