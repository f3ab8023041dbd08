#pragma once
/// \file CSource.h
/// A Tape written out as straight-line C, for the native kernels (ocp/OcpNative.h). The C
/// statements perform exactly the interpreter's operations in its order (Tape::run), so with
/// floating-point contraction off the compiled code gives the same bits as the interpreter.

#include "expr/Tape.h"

#include <string>
#include <vector>

namespace mpct {

/// C helpers the emitted statements may call: the text of expr/mpct_math.h (the integer power,
/// sin and cos the interpreter computes, bit for bit). Put once at the top of a translation unit.
extern const char* const kCPrelude;

/// A double as an exact C literal (hexadecimal floating point; INFINITY or NAN if need be).
std::string cLiteral(double v);

struct CStatements {
    std::string code;                 ///< declarations `const double <prefix>N = ...;`, one per instruction
    std::vector<std::string> outputs; ///< a C expression per tape output: a local or a literal
};

/// `inputs[i]` is the C expression of tape input i (for example "x[2]"); temporaries are named
/// prefix + register number.
CStatements emitC(const Tape& tape, const std::vector<std::string>& inputs, const std::string& prefix);

} // namespace mpct
