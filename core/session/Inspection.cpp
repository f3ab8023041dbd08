#include "session/Inspection.h"

#include "ocp/OcpModel.h"
#include "ocp/OcpNative.h"

#include <utility>

namespace mpct {

ModelInspection inspectModel(const Problem& problem, const std::string& file, OcpBackend backend, bool listing,
                             bool nativeSource)
{
    const auto om = OcpModel::compile(problem, file, backend);
    const Model& m = om->model();
    const std::pair<const char*, const Tape*> tapes[] = {
        {"f", &m.dynamics()},       {"f, df/dx, df/du", &m.dynamicsJacobian()},
        {"c", &m.constraints()},    {"c, dc/dx, dc/du", &m.constraintsJacobian()},
        {"l", &m.stageCost()},      {"l, grad, Hess", &m.stageCostDerivatives()},
        {"Psi", &m.terminalCost()}, {"Psi, grad, Hess", &m.terminalCostDerivatives()},
    };
    ModelInspection out;
    for (const auto& [name, t] : tapes) {
        ModelInspection::Function f;
        f.name = name;
        f.instructions = t->numInstructions();
        f.outputs = t->numOutputs();
        for (int i = 0; i < t->numOutputs(); ++i)
            f.nonzero += !t->isZeroOutput(i);
        if (listing)
            f.listing = t->listing();
        out.functions.push_back(std::move(f));
    }
    out.sweeps = om->nativeStatus();
    if (nativeSource)
        out.nativeSource = NativeKernels::source(m);
    return out;
}

} // namespace mpct
