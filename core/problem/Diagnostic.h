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
        return file + ":" + std::to_string(pos.line) + ":" + std::to_string(pos.column) + ": " + message;
    }
};

using Diagnostics = std::vector<Diagnostic>;

/// One diagnostic per line.
inline std::string joinDiagnostics(const Diagnostics& d)
{
    std::string s;
    for (const auto& e : d)
        s.append(s.empty() ? "" : "\n").append(e.str());
    return s;
}

} // namespace mpct
