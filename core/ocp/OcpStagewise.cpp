// J(z) and its stage-wise condensed derivatives (see Ocp.h): the sweeps of ocp/mpct_sweeps.c,
// natively compiled for the model (ocp/OcpNative.h) or interpreted over its tapes
// (ocp/mpct_sweeps_interpreted.c). All buffers are the workspace's: nothing is allocated here.
#include "ocp/Ocp.h"
#include "ocp/OcpNative.h"
#include "ocp/mpct_sweeps_interpreted.h"

#include <algorithm>

extern "C" void mpct_tape_run(const void* tape, double* registers)
{
    static_cast<const mpct::Tape*>(tape)->run(registers);
}

namespace mpct {

/// The interpreted sweeps' view of a model: its structural non-zeros and output registers.
struct Ocp::SweepTables {
    std::vector<mpct_entry> fx, fu, cx, cu, lzz;
    /// The tapes in mpct_interpreted's order: f, fJac, l, lDer, c, cJac, psi, psiDer (the values'
    /// at even places, the derivatives' at odd ones), and the register of each one's outputs.
    std::array<const Tape*, 8> tapes;
    std::array<std::vector<int>, 8> out;
    explicit SweepTables(const Model& m);
};

std::shared_ptr<const Ocp::SweepTables> Ocp::sweepTables(const Model& m)
{
    return std::make_shared<const SweepTables>(m);
}

Ocp::SweepTables::SweepTables(const Model& m)
{
    const StageSparsity sp = StageSparsity::of(m);
    auto entries = [](const std::vector<StageEntry>& v) {
        std::vector<mpct_entry> c;
        for (const StageEntry& e : v)
            c.push_back(mpct_entry{e.i, e.j, e.reg});
        return c;
    };
    fx = entries(sp.fx);
    fu = entries(sp.fu);
    cx = entries(sp.cx);
    cu = entries(sp.cu);
    lzz = entries(sp.lzz);
    tapes = {&m.dynamics(),    &m.dynamicsJacobian(),    &m.stageCost(),    &m.stageCostDerivatives(),
             &m.constraints(), &m.constraintsJacobian(), &m.terminalCost(), &m.terminalCostDerivatives()};
    for (size_t t = 0; t < tapes.size(); ++t)
        for (int i = 0; i < tapes[t]->numOutputs(); ++i)
            out[t].push_back(tapes[t]->outputRegister(i));
}

mpct_interpreted Ocp::interpreted(const OcpContext& ctx, OcpWorkspace& ws, bool derivatives) const
{
    const Model& m = *m_model;
    const SweepTables& t = *m_tables;
    mpct_interpreted c{};
    c.nx = m.nx();
    c.nu = m.nu();
    c.nc = m.nc();
    c.np = m.np();
    c.nq = m.nq();
    c.w = ws.stride;
    TapeFrame* frames[8] = {&ws.f, &ws.fJac, &ws.l, &ws.lDer, &ws.c, &ws.cJac, &ws.psi, &ws.psiDer};
    mpct_tape* slots[8] = {&c.f, &c.fJac, &c.l, &c.lDer, &c.c, &c.cJac, &c.psi, &c.psiDer};
    for (size_t i = derivatives ? 1 : 0; i < 8; i += 2) {
        double* in = frames[i]->inputs();
        // p and q once per evaluation, after x and u; the sweeps load x and u
        std::copy(ctx.p, ctx.p + c.np, in + c.nx + c.nu);
        std::copy(ctx.q, ctx.q + c.nq, in + c.nx + c.nu + c.np);
        *slots[i] = mpct_tape{t.tapes[i], in, t.out[i].data(), nullptr};
    }
    // The RK4 stages write x where the dynamics tape reads it.
    c.xin = derivatives ? ws.fJac.inputs() : ws.f.inputs();
    c.fx = t.fx.data();
    c.fu = t.fu.data();
    c.cx = t.cx.data();
    c.cu = t.cu.data();
    c.lzz = t.lzz.data();
    c.nfx = static_cast<int>(t.fx.size());
    c.nfu = static_cast<int>(t.fu.size());
    c.ncx = static_cast<int>(t.cx.size());
    c.ncu = static_cast<int>(t.cu.size());
    c.nlzz = static_cast<int>(t.lzz.size());
    c.G = ws.G.data();
    c.Ps = ws.Ps.data();
    c.KP = ws.KP.data();
    c.Ksum = ws.Ksum.data();
    c.qv = ws.q.data();
    c.Q = ws.Q.data();
    c.vt = ws.vt.data();
    c.T = ws.WP.data();
    c.row = ws.r.data();
    c.kv = ws.kv.data();
    c.lam = ws.lam.data();
    c.Wm = ws.Wm.data();
    c.psix = ws.psix.data();
    c.psixx = ws.psixx.data();
    c.sums = ws.sums.data();
    c.zeros = ws.zeros.data();
    return c;
}

double Ocp::evaluateValues(const double* z, const OcpContext& ctx, OcpWorkspace& ws,
                           const std::array<int, 4>& dims) const
{
    const std::array<double, 4> scalars = sweepScalars();
    if (m_native)
        return m_native->cost(z, ctx.x0, ctx.p, ctx.q, dims.data(), scalars.data(), ws.xv.data());
    mpct_interpreted c = interpreted(ctx, ws, false);
    auto cost = ws.stride == 8    ? mpct_interpreted_cost_w8
                : ws.stride == 16 ? mpct_interpreted_cost_w16
                                  : mpct_interpreted_cost;
    return cost(&c, z, ctx.x0, ctx.p, ctx.q, dims.data(), scalars.data(), ws.xv.data());
}

double Ocp::evaluateStagewise(const double* z, const OcpContext& ctx, OcpWorkspace& ws, double* grad,
                              double* hess) const
{
    const std::array<int, 4> dims = sweepDims();
    const std::array<double, 4> scalars = sweepScalars();
    if (m_native)
        return m_native->evaluate(z, ctx.x0, ctx.p, ctx.q, dims.data(), scalars.data(), grad, hess, ws.xv.data(),
                                  ws.stepP.data(), ws.stepq.data(), ws.stepQ.data(), ws.S0.data(), ws.S1.data());
    mpct_interpreted c = interpreted(ctx, ws, true);
    auto evaluate = ws.stride == 8    ? mpct_interpreted_evaluate_w8
                    : ws.stride == 16 ? mpct_interpreted_evaluate_w16
                                      : mpct_interpreted_evaluate;
    return evaluate(&c, z, ctx.x0, ctx.p, ctx.q, dims.data(), scalars.data(), grad, hess, ws.xv.data(), ws.stepP.data(),
                    ws.stepq.data(), ws.stepQ.data(), ws.S0.data(), ws.S1.data());
}

} // namespace mpct
