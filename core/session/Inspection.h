#pragma once
/// \file Inspection.h
/// A problem's compiled model as `mpctuner check` shows it: the size of each function's tape and
/// its outputs that are not structurally zero (the derivative sweeps skip those), how the OCP's
/// sweeps run, and on request each tape's instructions and the native source.

#include "model/Model.h"
#include "ocp/OcpBackend.h"

#include <string>
#include <vector>

namespace mpct {

struct ModelInspection {
    struct Function {
        std::string name; ///< "f", "f, df/dx, df/du", ...
        int instructions = 0, outputs = 0, nonzero = 0;
        std::string listing; ///< its instructions, when asked for
    };
    std::vector<Function> functions;
    std::string sweeps;       ///< how the OCP sweeps run (compiled now if not in the cache yet)
    std::string nativeSource; ///< the C text of the model's sweeps, when asked for
};

/// Compiles `problem` and inspects it. Throws CompileError.
ModelInspection inspectModel(const Problem& problem, const std::string& file, OcpBackend backend, bool listing,
                             bool nativeSource);

} // namespace mpct
