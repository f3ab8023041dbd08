#pragma once
/// \file Diagnostic.h
/// One error found in a problem document, printed as `FILE:LINE:COL: message`.

#include "problem/Problem.h"

#include <string>
#include <vector>

namespace mpct {

struct Diagnostic {
    std::string file;
    SourcePos pos;
    std::string message; ///< names the field first, e.g. "ode.theta: unknown name 'thta'"

    std::string str() const
    {
        return file + ":" + std::to_string(pos.line) + ":" + std::to_string(pos.column) + ": " +
               message;
    }
};

using Diagnostics = std::vector<Diagnostic>;

} // namespace mpct
