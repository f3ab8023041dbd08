#pragma once
/// \file Ocp.h
/// The single-shooting optimal control problem of one NMPC setting (method.md §4):
///
///   J(z) = (1/N_pred) * sum over sub-steps [ l(x,u,p,q) h + rho_cstr sum_i max(0, c_i)^2 ]
///          + rho_f Psi(x_N, p, q),
///
/// z = n_ctr blocks of nu controls (block k applies on updating period k, the last one after),
/// N_pred prediction steps of n_steps RK4 sub-steps of h = tau_u / n_steps; stage cost and
/// constraints at the state reached at the end of each sub-step.
///
/// Derivatives are exact. The gradient and the Gauss-Newton Hessian (exact Hessians of l, Psi
/// and of the squared penalty in (x, u), second derivatives of the dynamics neglected) are
/// condensed stage by stage (ocp/mpct_sweeps.c): within one prediction step, sensitivities with
/// respect to (x_k, u) only (nx x (nx+nu), whatever nz) and the local Gauss-Newton model; then an
/// adjoint sweep for the gradient and a backward cost-to-go recursion for the Hessian, so that
/// the work per RK4 sub-step does not grow with nz, and the structural zeros of df/dx, df/du,
/// dc/dx and of the stage-cost Hessian are skipped. The exact Hessian keeps forward
/// sensitivities S = dx/dz and their second order (OcpSensitivities.cpp), which also give the
/// Gauss-Newton matrix the direct way, as a reference. The Ocp is immutable; all per-evaluation
/// state lives in an OcpWorkspace owned by the caller.

#include "ocp/DesignVector.h"
#include "ocp/OcpModel.h"

#include <Eigen/Core>

#include <array>
#include <memory>

namespace mpct {

/// The data that changes from one solve to the next.
struct OcpContext {
    const double* x0 = nullptr; ///< [nx] current state
    const double* p = nullptr;  ///< [np] model parameters the controller assumes
    const double* q = nullptr;  ///< [nq] task parameters
    /// [nu] the control applied at the last updating instant, which the first block's move is
    /// measured from (null: Problem::firstUPrev). Read only if the problem has moves.
    const double* uPrev = nullptr;
};

struct OcpWorkspace;
class NativeKernels;
} // namespace mpct
struct mpct_interpreted;
namespace mpct {

/// A structurally non-zero entry (row i, column j) of a tape's matrix output: its index among
/// the tape's outputs, and the register that holds it after the tape has run.
struct StageEntry {
    int i, j, output, reg;
};

/// The structural non-zeros the stage-wise sweeps use: df/dx, df/du, dc/dx, dc/du, and the
/// upper triangle (i <= j) of the stage-cost Hessian in (x, u).
struct StageSparsity {
    std::vector<StageEntry> fx, fu, cx, cu, lzz;
    static StageSparsity of(const Model& m);
};

/// Row length of the stage-wise (x, u) buffers: nx+nu padded to a power of two, at least 8, so
/// that the inner loops have a fixed length and the native code can hold a row in one vector
/// type.
inline int stageStride(int nx, int nu)
{
    int w = 8;
    while (w < nx + nu)
        w *= 2;
    return w;
}

/// Decision variables an OCP may have (n_ctr nu): its dense Hessian is nz^2 doubles.
constexpr int kMaxDecisionVariables = 2000;

class Ocp {
public:
    /// The OCP of setting `pi` for `model`; its sweeps run as the model says (OcpModel::backend).
    Ocp(std::shared_ptr<const OcpModel> model, const DesignVector& pi);

    const Model& model() const { return *m_model; }
    const DesignVector& setting() const { return m_pi; }
    int nz() const { return m_pi.n_ctr * m_model->nu(); }
    int nSteps() const { return m_nSteps; }
    /// Sub-steps of one prediction (N_pred * n_steps): the unit of work of one evaluation.
    int subSteps() const { return m_pi.N_pred * m_nSteps; }
    /// Prediction steps N_pred: the unit of work of the derivative sweeps.
    int steps() const { return m_pi.N_pred; }
    double h() const { return m_h; }
    double tauU() const { return m_tauU; }
    /// The sweeps' arguments (ocp/mpct_sweeps.c), for this program's evaluations and the exported
    /// controller's alike: {N_pred, n_ctr, n_steps, nz} and {h, h / N_pred, rho_cstr / N_pred, rho_f}.
    std::array<int, 4> sweepDims() const { return {m_pi.N_pred, m_pi.n_ctr, m_nSteps, nz()}; }
    std::array<double, 4> sweepScalars() const
    {
        return {m_h, m_h / m_pi.N_pred, m_pi.rho_cstr / m_pi.N_pred, m_pi.rho_f};
    }
    /// The sweeps' dims of one prediction step under one block, for Ocp::predict here and in the
    /// exported controller: {1, 1, n_steps, nu}.
    std::array<int, 4> predictDims() const { return {1, 1, m_nSteps, m_model->nu()}; }
    /// True if the sweeps run natively compiled code (OcpModel::native).
    bool isNative() const { return m_native != nullptr; }

    /// Simple bounds on z: the control bounds repeated per block. [nz]
    const std::vector<double>& zMin() const { return m_zMin; }
    const std::vector<double>& zMax() const { return m_zMax; }
    /// The first initial guess: u_nom per block if the problem has one, else mid-bounds.
    std::vector<double> initialGuess() const;
    /// Shifts a solution by one block (last block repeated): the next warm start.
    void shift(const double* z, double* out) const;

    std::unique_ptr<OcpWorkspace> makeWorkspace() const;

    /// x [nx]: the state one updating period after c.x0 with the control u [nu] held, integrated
    /// as the prediction integrates (n_steps RK4 sub-steps of h): where a controller whose control
    /// applies one period late optimises from (method.md §5). The values' sweep of one prediction
    /// step computes it, the same function as J's, so the exported controller gets the same bits;
    /// its cost is not used. Allocation-free.
    void predict(const double* u, const OcpContext& c, OcpWorkspace& ws, double* x) const;
    /// J(z). Allocation-free.
    double cost(const double* z, const OcpContext& c, OcpWorkspace& ws) const;
    /// J(z) and its gradient `grad` [nz].
    double costGradient(const double* z, const OcpContext& c, OcpWorkspace& ws, double* grad) const;
    /// J(z), gradient, and the Gauss-Newton Hessian `hess` [nz x nz], column-major, full.
    double gaussNewton(const double* z, const OcpContext& c, OcpWorkspace& ws, double* grad, double* hess) const;
    /// J(z), gradient and the exact Hessian [nz x nz] (second-order sensitivities through RK4,
    /// with the Hessians of f and c; several times the cost of gaussNewton).
    double exactHessian(const double* z, const OcpContext& c, OcpWorkspace& ws, double* grad, double* hess) const;
    /// The same Gauss-Newton matrix as gaussNewton, summed directly from the forward
    /// sensitivities dx/dz at every sub-step (O(nz^2) per sub-step): the reference of the tests.
    double gaussNewtonBySensitivities(const double* z, const OcpContext& c, OcpWorkspace& ws, double* grad,
                                      double* hess) const;

    /// True if J has the control moves' term (Problem::moves, method.md §4).
    bool hasMoves() const { return !m_moveLimit.empty(); }
    /// The moves' weights [nu] and limits rate_max tau_u [nu] (HUGE_VAL: none), empty without moves.
    const std::vector<double>& moveWeight() const { return m_moveWeight; }
    const std::vector<double>& moveLimit() const { return m_moveLimit; }
    /// The moves' term's scalars (ocp/mpct_moves.h), here and in the exported controller:
    /// {tau_u / N_pred, rho_cstr / N_pred}.
    std::array<double, 2> moveScalars() const { return {m_tauU / m_pi.N_pred, m_pi.rho_cstr / m_pi.N_pred}; }

private:
    /// J + the moves' term (ocp/mpct_moves.c), its gradient and Hessian added to grad and hess
    /// (each when not null): every evaluation's last step, whichever sweeps ran.
    double withMoves(const double* z, const OcpContext& c, double J, double* grad, double* hess) const;
    /// The values' sweep (mpct_cost) with `dims`: J without the moves' term, x_N in ws.xv.
    double evaluateValues(const double* z, const OcpContext& c, OcpWorkspace& ws, const std::array<int, 4>& dims) const;
    double evaluateStagewise(const double* z, const OcpContext& c, OcpWorkspace& ws, double* grad, double* hess) const;
    struct SweepTables;
    static std::shared_ptr<const SweepTables> sweepTables(const Model& m);
    /// The interpreted sweeps' context over this OCP's tables and the workspace `ws`, with the
    /// context's p and q loaded into the tapes that run: the derivatives' (mpct_evaluate) or
    /// the values' (mpct_cost).
    mpct_interpreted interpreted(const OcpContext& c, OcpWorkspace& ws, bool derivatives) const;
    double evaluateSensitivities(const double* z, const OcpContext& c, OcpWorkspace& ws, double* grad, double* hess,
                                 bool exact) const;

    std::shared_ptr<const OcpModel> m_ocpModel;
    const Model* m_model; ///< m_ocpModel's
    DesignVector m_pi;
    int m_nSteps;
    double m_tauU, m_h;
    std::vector<double> m_zMin, m_zMax;
    /// The moves' weights and limits rate_max tau_u [nu] (HUGE_VAL: none), empty without moves;
    /// u_prev when the context has none.
    std::vector<double> m_moveWeight, m_moveLimit, m_firstUPrev;
    const NativeKernels* m_native = nullptr;     ///< m_ocpModel's
    std::shared_ptr<const SweepTables> m_tables; ///< without native code
};

/// Scratch of one evaluation, sized for one Ocp. Not shared between threads.
struct OcpWorkspace {
    explicit OcpWorkspace(const Ocp& ocp);

    // ---- values and the stage-wise derivatives (row-major buffers) ---------------------------
    int stride;                                       ///< row length of the (x, u) buffers: stageStride(nx, nu)
    TapeFrame f, fJac, c, cJac, l, lDer, psi, psiDer; ///< one register file per tape
    std::vector<double> xv, kv;                       ///< state [nx], RK4 slopes [4 x nx]
    std::vector<double> G;                   ///< [(nx+nu) x (nx+nu)]: [P; 0 I], P = d x / d(x_k, u) in the step
    std::vector<double> Ps, KP;              ///< P at an RK4 stage [nx x (nx+nu)], two slopes of P [2 x nx x (nx+nu)]
    std::vector<double> q, Q, r;             ///< local gradient [nx+nu], Gauss-Newton matrix, a constraint row
    std::vector<double> stepP, stepq, stepQ; ///< per prediction step: P, q, Q (then the cost-to-go Q)
    std::vector<double> lam, vt, Wm, WP;     ///< adjoint [nx], [nx+nu], cost-to-go Hessian [nx x nx], W P
    std::vector<double> S0, S1; ///< d x_k / dz [nx x nzp], two buffers (rows padded to nzp, a multiple of 8)
    std::vector<double> Ksum, psix, psixx, sums, zeros; ///< the rest of the sweeps' scratch (mpct_interpreted)

    // ---- forward sensitivities (exact Hessian, reference Gauss-Newton) ----------------------
    std::vector<double> in;                       ///< [x | u | p | q] tape input
    std::vector<double> tape;                     ///< tape scratch
    std::vector<double> fOut, cOut, lOut, psiOut; ///< tape outputs
    Eigen::VectorXd x, xs, k[4];                  ///< [nx]
    Eigen::MatrixXd S, Ss, K[4];                  ///< [nx x nz] sensitivities dx/dz
    Eigen::MatrixXd Z, W;                         ///< [(nx+nu) x nz], for the stage Hessian
    Eigen::RowVectorXd row;                       ///< [nz]
    // exact Hessian only: second-order sensitivities d2 x_k / dz2, one [nz x nz] per state
    std::vector<Eigen::MatrixXd> T, Ts, KT[4];
    std::vector<double> fHessOut, cHessOut; ///< the Hessians of f and c, dense [n x nxu x nxu]
    std::vector<double> hessEntries;        ///< their non-zero entries, as the tapes give them
    Eigen::MatrixXd V;                      ///< [nz x nz] scratch
};

} // namespace mpct
