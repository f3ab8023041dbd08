#include "solver/Solver.h"

namespace mpct {

double evaluateWithHessian(const Ocp& ocp, HessianMode mode, const double* z, const OcpContext& ctx, OcpWorkspace& ws,
                           double* grad, double* hess)
{
    return mode == HessianMode::Exact ? ocp.exactHessian(z, ctx, ws, grad, hess)
                                      : ocp.gaussNewton(z, ctx, ws, grad, hess);
}

} // namespace mpct
