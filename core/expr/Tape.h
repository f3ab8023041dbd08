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
    Add,
    Sub,
    Mul,
    Div,
    Neg,
    Powi,
    Pow,
    Sqrt,
    Sin,
    Cos,
    Tan,
    Asin,
    Acos,
    Atan,
    Sinh,
    Cosh,
    Tanh,
    Exp,
    Log,
    Abs,
    Sign,
    Step,
    Atan2,
    Min,
    Max,
    SinCos, ///< r[dst] = sin(r[a]), r[b] = cos(r[a]): one libm call for both (rotations need both)
};

/// What one operation computes, the interpreter's arithmetic (Tape::run) and the compiler's when
/// it folds constants (Symbolic): op(a, b) with Powi's exponent n. Not for SinCos.
double applyOp(Op op, double a, double b, int n);

/// `r[dst] = op(r[a], r[b])`; Powi keeps its integer exponent in `n`; SinCos writes two registers.
struct Instruction {
    Op op;
    std::int32_t dst;
    std::int32_t a;
    std::int32_t b;
    std::int32_t n;
};

/// Register layout: [inputs | constants | temporaries]. Outputs name registers. Every
/// temporary is written by exactly one instruction.
class Tape {
public:
    Tape() = default;
    Tape(int numInputs, std::vector<double> constants, std::vector<Instruction> code, std::vector<std::int32_t> outputs,
         int numRegisters);

    int numInputs() const { return m_numInputs; }
    int numOutputs() const { return static_cast<int>(m_outputs.size()); }
    int numInstructions() const { return static_cast<int>(m_code.size()); }
    /// Doubles of scratch `eval` needs.
    int workSize() const { return m_numRegisters; }

    /// in: [numInputs]; out: [numOutputs]; work: [workSize()] scratch owned by the caller.
    void eval(const double* in, double* out, double* work) const;

    /// The in-place form for hot loops (see TapeFrame): `r` [workSize()] already holds the inputs
    /// in its first numInputs() registers and the constants after them (`loadConstants`, once);
    /// results stay in the registers, read through outputRegister(). No copies at all.
    void run(double* r) const;
    void loadConstants(double* r) const;
    int outputRegister(int i) const { return m_outputs[static_cast<size_t>(i)]; }
    /// True if output i is the constant 0 whatever the inputs (a structural zero of a Jacobian
    /// or Hessian): the OCP skips those entries.
    bool isZeroOutput(int i) const;

    /// The program itself, for code generators (expr/CSource.h).
    const std::vector<double>& constants() const { return m_constants; }
    const std::vector<Instruction>& code() const { return m_code; }

    /// A readable listing of the instructions ("r7 = mul r2 r5"), for `mpctuner check --listing`.
    std::string listing() const;

    /// Convenience for tests and tools: allocates.
    std::vector<double> operator()(const std::vector<double>& in) const;

private:
    void fuseSinCos();

    int m_numInputs = 0;
    int m_numRegisters = 0;
    std::vector<double> m_constants;
    std::vector<Instruction> m_code;
    std::vector<std::int32_t> m_outputs;
};

/// A tape with its own register file: write the inputs, run, read the outputs in place. The
/// constants are loaded once, when the frame is made. Owned by one thread.
class TapeFrame {
public:
    TapeFrame() = default;
    explicit TapeFrame(const Tape& t) : m_tape(&t), m_r(static_cast<size_t>(t.workSize()), 0.0)
    {
        t.loadConstants(m_r.data());
    }
    double* inputs() { return m_r.data(); }
    void run() { m_tape->run(m_r.data()); }
    double out(int i) const { return m_r[static_cast<size_t>(m_tape->outputRegister(i))]; }
    /// The register file, for hot loops that read outputs through precomputed register indices
    /// (Tape::outputRegister, Ocp::Entry::reg).
    const double* registers() const { return m_r.data(); }

private:
    const Tape* m_tape = nullptr;
    std::vector<double> m_r;
};

} // namespace mpct
