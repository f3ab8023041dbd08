#include "sim/Controller.h"

namespace mpct {

Controller::Controller(std::shared_ptr<const OcpModel> model, const DesignVector& pi, const Solver& solver,
                       SolverMemory& mem, const Clock& clock, SolverOptions options, Delay delay)
    : m_ocp(std::move(model), pi), m_solver(solver), m_mem(mem), m_clock(clock), m_options(options), m_delay(delay),
      m_ws(m_ocp.makeWorkspace()), m_xPredicted(static_cast<size_t>(m_ocp.model().nx()))
{
    m_options.maxIter = pi.max_iter;
    reset();
}

void Controller::reset()
{
    m_warm = m_ocp.initialGuess();
    m_uPrev = m_ocp.model().problem().firstUPrev();
}

Feedback Controller::feedback(const double* x, const double* p, const double* q)
{
    Feedback fb;
    OcpContext ctx{x, p, q, m_uPrev.data()};
    if (m_delay == Delay::Update) {
        // The control solved for now applies at the next instant: optimise from the state there,
        // predicted as the OCP predicts (method.md §5).
        m_ocp.predict(m_uPrev.data(), ctx, *m_ws, m_xPredicted.data());
        ctx.x0 = m_xPredicted.data();
    }
    fb.solve = m_solver.solve(m_ocp, ctx, *m_ws, m_mem, m_warm, m_options, m_clock);
    const int nu = m_ocp.model().nu();
    fb.u.assign(fb.solve.z.begin(), fb.solve.z.begin() + nu);
    m_uPrev = fb.u;
    m_ocp.shift(fb.solve.z.data(), m_warm.data());
    return fb;
}

} // namespace mpct
