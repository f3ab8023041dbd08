#pragma once
/// \file Controller.h
/// The NMPC feedback of one setting pi: solve the OCP at the current state, apply the first
/// block, keep the solution shifted by one block as the next warm start. The control applied
/// is the controller's state too: the next instant's first move is measured from it
/// (Problem::moves, method.md §4).

#include "base/EnumNames.h"
#include "ocp/Ocp.h"
#include "solver/Solver.h"

#include <memory>
#include <vector>

namespace mpct {

/// When the control a solve computes is applied (method.md §5, "The loop as deployed").
enum class Delay {
    /// At the instant whose state it was computed from, as if the solve took no time (the paper's).
    None,
    /// At the next updating instant, the real-time scheme: the solve runs during [t_k, t_k+1]
    /// while the control committed at the last instant is applied. The controller compensates:
    /// it predicts the state at t_k+1 from the measurement and the committed control, and
    /// optimises from there.
    Update,
    /// At the next updating instant, optimised from the state measured at t_k (no compensation).
    UpdateUncompensated,
};
template <>
struct EnumNames<Delay> {
    static constexpr const char* what = "delay";
    static constexpr std::pair<Delay, const char*> names[] = {
        {Delay::None, "none"}, {Delay::Update, "update"}, {Delay::UpdateUncompensated, "update-uncompensated"}};
};

struct Feedback {
    /// [nu] the control this solve computed: applied over the next updating period, starting now
    /// (Delay::None) or at the next instant
    std::vector<double> u;
    SolveResult solve; ///< the full solve outcome (J_ol = solve.cost, t_solver = clockSeconds)
};

class Controller {
public:
    /// `solver`, its memory `mem` and `clock` must outlive the controller.
    Controller(std::shared_ptr<const OcpModel> model, const DesignVector& pi, const Solver& solver, SolverMemory& mem,
               const Clock& clock, SolverOptions options, Delay delay = Delay::None);

    /// Solves for the state x [nx] measured now, with model parameters p [np] and task q [nq],
    /// warm-started from the previous solution shifted (or the first guess on the first call).
    /// With Delay::Update it optimises from the state predicted at the next instant.
    Feedback feedback(const double* x, const double* p, const double* q);
    /// Forgets the warm start, and the last control (u_prev becomes Problem::firstUPrev).
    void reset();

    /// [nu] the control computed last (Problem::firstUPrev before the first solve): with a delay,
    /// the one applied until the next solve's control is ready.
    const std::vector<double>& committed() const { return m_uPrev; }
    Delay delay() const { return m_delay; }
    const Ocp& ocp() const { return m_ocp; }
    const SolverOptions& options() const { return m_options; }

private:
    Ocp m_ocp;
    const Solver& m_solver;
    SolverMemory& m_mem;
    const Clock& m_clock;
    SolverOptions m_options;
    Delay m_delay;
    std::unique_ptr<OcpWorkspace> m_ws;
    std::vector<double> m_warm, m_uPrev, m_xPredicted;
};

} // namespace mpct
