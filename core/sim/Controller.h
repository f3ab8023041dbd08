#pragma once
/// \file Controller.h
/// The NMPC feedback of one setting pi: solve the OCP at the current state, apply the first
/// block, keep the solution shifted by one block as the next warm start. The control applied
/// is the controller's state too: the next instant's first move is measured from it
/// (Problem::moves, method.md §4).

#include "ocp/Ocp.h"
#include "solver/Solver.h"

#include <memory>
#include <vector>

namespace mpct {

struct Feedback {
    std::vector<double> u; ///< [nu] control to apply over the next updating period
    SolveResult solve;     ///< the full solve outcome (J_ol = solve.cost, t_solver = clockSeconds)
};

class Controller {
public:
    /// `solver`, its memory `mem` and `clock` must outlive the controller.
    Controller(std::shared_ptr<const OcpModel> model, const DesignVector& pi, const Solver& solver, SolverMemory& mem,
               const Clock& clock, SolverOptions options);

    /// Solves at state x [nx] with model parameters p [np] and task q [nq], warm-started from
    /// the previous solution shifted (or the first guess on the first call).
    Feedback feedback(const double* x, const double* p, const double* q);
    /// Forgets the warm start, and the last control (u_prev becomes Problem::firstUPrev).
    void reset();

    const Ocp& ocp() const { return m_ocp; }
    const SolverOptions& options() const { return m_options; }

private:
    Ocp m_ocp;
    const Solver& m_solver;
    SolverMemory& m_mem;
    const Clock& m_clock;
    SolverOptions m_options;
    std::unique_ptr<OcpWorkspace> m_ws;
    std::vector<double> m_warm, m_uPrev;
};

} // namespace mpct
