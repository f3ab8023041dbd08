#include "expr/Tape.h"
#include "expr/mpct_math.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <unordered_map>

namespace mpct {

Tape::Tape(int numInputs, std::vector<double> constants, std::vector<Instruction> code,
           std::vector<std::int32_t> outputs, int numRegisters)
    : m_numInputs(numInputs), m_numRegisters(numRegisters), m_constants(std::move(constants)), m_code(std::move(code)),
      m_outputs(std::move(outputs))
{
    if (m_numRegisters < m_numInputs + static_cast<int>(m_constants.size()))
        throw std::logic_error("Tape: register file smaller than inputs and constants");
    fuseSinCos();
}

void Tape::fuseSinCos()
{
    // sin(a) and cos(a) of the same register become one SinCos at the first of the two. Both
    // results then exist from that point on; temporaries are written once, so nothing between
    // the two positions can have changed r[a] or reused the second destination. One pass, with
    // the first unpaired sin and cos of each register remembered: a tape of a long chain of
    // helpers holds a sin and a cos of each link, far apart.
    std::unordered_map<std::int32_t, size_t> firstSin, firstCos; // operand register -> instruction
    std::vector<char> removed(m_code.size(), 0);
    for (size_t j = 0; j < m_code.size(); ++j) {
        const Instruction& J = m_code[j];
        if (J.op != Op::Sin && J.op != Op::Cos)
            continue;
        auto& mine = J.op == Op::Sin ? firstSin : firstCos;
        auto& other = J.op == Op::Sin ? firstCos : firstSin;
        const auto it = other.find(J.a);
        if (it == other.end()) {
            mine.emplace(J.a, j); // the first of its kind wins, as before
            continue;
        }
        Instruction& I = m_code[it->second];
        const std::int32_t sinDst = J.op == Op::Sin ? J.dst : I.dst;
        const std::int32_t cosDst = J.op == Op::Sin ? I.dst : J.dst;
        I = Instruction{Op::SinCos, sinDst, I.a, cosDst, 0};
        removed[j] = 1;
        other.erase(it);
    }
    size_t kept = 0;
    for (size_t j = 0; j < m_code.size(); ++j)
        if (!removed[j])
            m_code[kept++] = m_code[j];
    m_code.resize(kept);
}

bool Tape::isZeroOutput(int i) const
{
    const int reg = m_outputs[static_cast<size_t>(i)];
    const int c = reg - m_numInputs;
    return c >= 0 && c < static_cast<int>(m_constants.size()) && m_constants[static_cast<size_t>(c)] == 0.0;
}

void Tape::loadConstants(double* r) const { std::copy(m_constants.begin(), m_constants.end(), r + m_numInputs); }

void Tape::eval(const double* in, double* out, double* r) const
{
    std::memcpy(r, in, sizeof(double) * static_cast<size_t>(m_numInputs));
    loadConstants(r);
    run(r);
    for (size_t i = 0; i < m_outputs.size(); ++i)
        out[i] = r[m_outputs[i]];
}

namespace {
// Inline in both users: run()'s switch is the hot loop of every interpreted evaluation.
inline double apply(Op op, double a, double b, int n)
{
    switch (op) {
    case Op::Add: return a + b;
    case Op::Sub: return a - b;
    case Op::Mul: return a * b;
    case Op::Div: return a / b;
    case Op::Neg: return -a;
    case Op::Powi: return n == 2 ? a * a : mpct_powi(a, n);
    case Op::Pow: return std::pow(a, b);
    case Op::Sqrt: return std::sqrt(a);
    case Op::Sin: return mpct_sin(a);
    case Op::Cos: return mpct_cos(a);
    case Op::Tan: return std::tan(a);
    case Op::Asin: return std::asin(a);
    case Op::Acos: return std::acos(a);
    case Op::Atan: return std::atan(a);
    case Op::Sinh: return std::sinh(a);
    case Op::Cosh: return std::cosh(a);
    case Op::Tanh: return std::tanh(a);
    case Op::Exp: return std::exp(a);
    case Op::Log: return std::log(a);
    case Op::Abs: return std::fabs(a);
    case Op::Sign: return a > 0 ? 1.0 : (a < 0 ? -1.0 : 0.0);
    case Op::Step: return a > 0 ? 1.0 : (a < 0 ? 0.0 : 0.5);
    case Op::Atan2: return std::atan2(a, b);
    case Op::Min: return std::min(a, b);
    case Op::Max: return std::max(a, b);
    case Op::SinCos: break;
    }
    return std::nan("");
}
} // namespace

double applyOp(Op op, double a, double b, int n) { return apply(op, a, b, n); }

void Tape::run(double* r) const
{
    for (const Instruction& I : m_code) {
        if (I.op == Op::SinCos) {
            mpct_sincos(r[I.a], &r[I.dst], &r[I.b]);
            continue;
        }
        r[I.dst] = apply(I.op, r[I.a], r[I.b], I.n); // a unary operation's b names a valid register, unused
    }
}

std::string Tape::listing() const
{
    static const char* names[] = {"add", "sub", "mul",  "div",  "neg",   "powi", "pow",  "sqrt",  "sin",
                                  "cos", "tan", "asin", "acos", "atan",  "sinh", "cosh", "tanh",  "exp",
                                  "log", "abs", "sign", "step", "atan2", "min",  "max",  "sincos"};
    std::string out;
    for (size_t i = 0; i < m_constants.size(); ++i) {
        char b[64];
        std::snprintf(b, sizeof b, "r%zu = %.17g\n", m_numInputs + i, m_constants[i]);
        out += b;
    }
    for (const Instruction& I : m_code) {
        char b[96];
        const bool binary = I.op == Op::Add || I.op == Op::Sub || I.op == Op::Mul || I.op == Op::Div ||
                            I.op == Op::Pow || I.op == Op::Atan2 || I.op == Op::Min || I.op == Op::Max;
        if (binary)
            std::snprintf(b, sizeof b, "r%d = %s r%d r%d\n", I.dst, names[static_cast<int>(I.op)], I.a, I.b);
        else if (I.op == Op::SinCos)
            std::snprintf(b, sizeof b, "r%d, r%d = sincos r%d\n", I.dst, I.b, I.a);
        else if (I.op == Op::Powi)
            std::snprintf(b, sizeof b, "r%d = powi r%d %d\n", I.dst, I.a, I.n);
        else
            std::snprintf(b, sizeof b, "r%d = %s r%d\n", I.dst, names[static_cast<int>(I.op)], I.a);
        out += b;
    }
    out += "outputs:";
    for (auto o : m_outputs)
        out += " r" + std::to_string(o);
    return out + "\n";
}

std::vector<double> Tape::operator()(const std::vector<double>& in) const
{
    if (static_cast<int>(in.size()) != m_numInputs)
        throw std::invalid_argument("Tape: expected " + std::to_string(m_numInputs) + " inputs");
    std::vector<double> work(static_cast<size_t>(m_numRegisters));
    std::vector<double> out(m_outputs.size());
    eval(in.data(), out.data(), work.data());
    return out;
}

} // namespace mpct
