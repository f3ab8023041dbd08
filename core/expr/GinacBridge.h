#pragma once
/// \file GinacBridge.h
/// The one place that talks to GiNaC: AST -> GiNaC expression, the functions GiNaC lacks
/// (min, max, a real abs and sign with usable derivatives), and lowering of differentiated
/// expressions to Tapes. Include only from compile-time code: GiNaC is not thread-safe, and
/// every call into it must hold `ginacMutex()`.

#include "expr/Ast.h"
#include "expr/Tape.h"

#include <ginac/ginac.h>

#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace mpct::ginac {

/// GiNaC keeps global, unsynchronised state (its function registry, reference counts of shared
/// constants). Two threads using it crash, so all use is serialised through this lock; it is the
/// only process-wide mutable object in the core and exists because of that library.
std::mutex& ginacMutex();

DECLARE_FUNCTION_1P(rabs)  ///< |x| for real x; derivative rsign(x)
DECLARE_FUNCTION_1P(rsign) ///< sign(x); derivative 0
DECLARE_FUNCTION_1P(rstep) ///< Heaviside step (1/2 at 0); derivative 0
DECLARE_FUNCTION_2P(rmin)  ///< min(a, b); derivative via rstep
DECLARE_FUNCTION_2P(rmax)  ///< max(a, b); derivative via rstep

/// Thrown by toGinac when an operation is undefined for constant operands (e.g. 1/0).
struct ConversionError : std::runtime_error {
    ConversionError(const std::string& m, int off) : std::runtime_error(m), offset(off) {}
    int offset;
};

using NameMap = std::map<std::string, GiNaC::ex>;

/// Builds the GiNaC expression of `node`; names are looked up in `names` (symbols for
/// variables, whole expressions for helper definitions).
GiNaC::ex toGinac(const AstNode& node, const NameMap& names);

/// Lowers `outputs` (functions of the symbols `inputs` only) to one Tape with common subexpressions shared
/// across all outputs.
Tape lower(const std::vector<GiNaC::ex>& outputs, const std::vector<GiNaC::ex>& inputs);

/// Numeric value of `e` with `inputs` set to `values` (GiNaC's own evaluation; slow, for tests).
double evaluate(const GiNaC::ex& e, const std::vector<GiNaC::ex>& inputs, const std::vector<double>& values);

} // namespace mpct::ginac
