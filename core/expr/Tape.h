#pragma once
/// \file Tape.h
/// A compiled function: a flat, immutable list of instructions over a register file.
/// Evaluation touches only the caller's workspace, so one Tape can be shared read-only by any
/// number of threads, and evaluating allocates nothing.

#include <cstdint>
#include <string>
#include <vector>

namespace mpct {

enum class Op : std::uint8_t {
    Add, Sub, Mul, Div, Neg, Powi, Pow, Sqrt,
    Sin, Cos, Tan, Asin, Acos, Atan, Sinh, Cosh, Tanh, Exp, Log,
    Abs, Sign, Step, Atan2, Min, Max,
};

/// `r[dst] = op(r[a], r[b])`; Powi keeps its integer exponent in `n`.
struct Instruction {
    Op op;
    std::int32_t dst;
    std::int32_t a;
    std::int32_t b;
    std::int32_t n;
};

/// Register layout: [inputs | constants | temporaries]. Outputs name registers.
class Tape {
public:
    Tape() = default;
    Tape(int numInputs, std::vector<double> constants, std::vector<Instruction> code,
         std::vector<std::int32_t> outputs, int numRegisters);

    int numInputs() const { return m_numInputs; }
    int numOutputs() const { return static_cast<int>(m_outputs.size()); }
    int numInstructions() const { return static_cast<int>(m_code.size()); }
    /// Doubles of scratch `eval` needs.
    int workSize() const { return m_numRegisters; }

    /// in: [numInputs]; out: [numOutputs]; work: [workSize()] scratch owned by the caller.
    void eval(const double* in, double* out, double* work) const;

    /// A readable listing of the instructions ("r7 = mul r2 r5"), for `mpctuner check --listing`.
    std::string listing() const;

    /// Convenience for tests and tools: allocates.
    std::vector<double> operator()(const std::vector<double>& in) const;

private:
    int m_numInputs = 0;
    int m_numRegisters = 0;
    std::vector<double> m_constants;
    std::vector<Instruction> m_code;
    std::vector<std::int32_t> m_outputs;
};

} // namespace mpct
