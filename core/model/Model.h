#pragma once
/// \file Model.h
/// A validated Problem compiled to Tapes: every function the OCP needs and its exact
/// derivatives. Immutable after `compile`, so one Model is shared read-only by all evaluations
/// (and threads) of a study.
///
/// Every tape takes the same input vector `[x (nx) | u (nu) | p (np) | q (nq)]`, where the
/// parameter block p holds the problem's model parameters and then its disturbances d (np() is
/// Problem::np() + Problem::nd(): the plant gives d its signal, the controller its nominal value).
/// Matrices are stored row-major; shapes are given in the comments.

#include "expr/Tape.h"
#include "problem/Diagnostic.h"
#include "problem/Problem.h"

#include <memory>
#include <stdexcept>

namespace mpct {

/// One structurally non-zero second derivative d2 g_function / d in_row d in_col of a vector
/// function g, row and col indexing (x, u).
struct HessianEntry {
    int function = 0, row = 0, col = 0;
    bool operator==(const HessianEntry&) const = default;
};

/// Compiling failed (e.g. a constant sub-expression such as 1/0); carries positions.
struct CompileError : std::runtime_error {
    explicit CompileError(Diagnostics d);
    Diagnostics diagnostics;
};

class Model {
public:
    /// Compiles `problem` (which must come from ProblemReader). Thread-safe, and the result is a
    /// function of the problem alone (nothing a process compiled before changes it). Throws
    /// CompileError.
    static std::shared_ptr<const Model> compile(const Problem& problem, const std::string& fileName = "problem");

    const Problem& problem() const { return m_problem; }
    int nx() const { return m_nx; }
    int nu() const { return m_nu; }
    int np() const { return m_np; }
    int nq() const { return m_nq; }
    int nc() const { return m_nc; }
    int numInputs() const { return m_nx + m_nu + m_np + m_nq; }
    /// Scratch doubles enough for evaluating any of the tapes.
    int workSize() const { return m_workSize; }

    const Tape& dynamics() const { return m_f; }               ///< -> f [nx]
    const Tape& dynamicsJacobian() const { return m_fJac; }    ///< -> f [nx], fx [nx x nx], fu [nx x nu]
    const Tape& constraints() const { return m_c; }            ///< -> c [nc]
    const Tape& constraintsJacobian() const { return m_cJac; } ///< -> c [nc], cx [nc x nx], cu [nc x nu]
    const Tape& stageCost() const { return m_l; }              ///< -> l
    /// -> l, lx [nx], lu [nu], Hessian of l in (x, u) [(nx+nu) x (nx+nu)]
    const Tape& stageCostDerivatives() const { return m_lDer; }
    /// -> the non-zero entries of the Hessians of the f_i in (x, u), as dynamicsHessianEntries()
    /// lists them (the exact-Hessian option). Sparse: a model of n states with few couplings has
    /// about n of them, not n (n + nu)^2.
    const Tape& dynamicsHessians() const { return m_fHess; }
    const std::vector<HessianEntry>& dynamicsHessianEntries() const { return m_fHessEntries; }
    /// -> the non-zero entries of the Hessians of the c_i in (x, u), as constraintsHessianEntries()
    const Tape& constraintsHessians() const { return m_cHess; }
    const std::vector<HessianEntry>& constraintsHessianEntries() const { return m_cHessEntries; }
    const Tape& terminalCost() const { return m_psi; }               ///< -> Psi
    const Tape& terminalCostDerivatives() const { return m_psiDer; } ///< -> Psi, Psix [nx], Psixx [nx x nx]

    /// 16 hex digits that change with what the OCP computes (names, helpers, dynamics,
    /// constraints, costs, control bounds), not with the document's layout, comments or
    /// scenario generator: what a device profile is calibrated for.
    const std::string& hash() const { return m_hash; }

private:
    Model() = default;
    Problem m_problem;
    int m_nx = 0, m_nu = 0, m_np = 0, m_nq = 0, m_nc = 0, m_workSize = 0;
    Tape m_f, m_fJac, m_c, m_cJac, m_l, m_lDer, m_psi, m_psiDer, m_fHess, m_cHess;
    std::vector<HessianEntry> m_fHessEntries, m_cHessEntries;
    std::string m_hash;
};

} // namespace mpct
