#include "expr/Tape.h"
#include "expr/mpct_math.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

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
    // the two positions can have changed r[a] or reused the second destination.
    for (size_t i = 0; i < m_code.size(); ++i) {
        Instruction& I = m_code[i];
        if (I.op != Op::Sin && I.op != Op::Cos)
            continue;
        const Op other = I.op == Op::Sin ? Op::Cos : Op::Sin;
        for (size_t j = i + 1; j < m_code.size(); ++j) {
            if (m_code[j].op != other || m_code[j].a != I.a)
                continue;
            const std::int32_t sinDst = I.op == Op::Sin ? I.dst : m_code[j].dst;
            const std::int32_t cosDst = I.op == Op::Sin ? m_code[j].dst : I.dst;
            I = Instruction{Op::SinCos, sinDst, I.a, cosDst, 0};
            m_code.erase(m_code.begin() + static_cast<std::ptrdiff_t>(j));
            break;
        }
    }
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

void Tape::run(double* r) const
{
    for (const Instruction& I : m_code) {
        const double a = r[I.a];
        double v;
        switch (I.op) {
        case Op::Add: v = a + r[I.b]; break;
        case Op::Sub: v = a - r[I.b]; break;
        case Op::Mul: v = a * r[I.b]; break;
        case Op::Div: v = a / r[I.b]; break;
        case Op::Neg: v = -a; break;
        case Op::Powi: v = I.n == 2 ? a * a : mpct_powi(a, I.n); break;
        case Op::Pow: v = std::pow(a, r[I.b]); break;
        case Op::Sqrt: v = std::sqrt(a); break;
        case Op::Sin: v = mpct_sin(a); break;
        case Op::Cos: v = mpct_cos(a); break;
        case Op::Tan: v = std::tan(a); break;
        case Op::Asin: v = std::asin(a); break;
        case Op::Acos: v = std::acos(a); break;
        case Op::Atan: v = std::atan(a); break;
        case Op::Sinh: v = std::sinh(a); break;
        case Op::Cosh: v = std::cosh(a); break;
        case Op::Tanh: v = std::tanh(a); break;
        case Op::Exp: v = std::exp(a); break;
        case Op::Log: v = std::log(a); break;
        case Op::Abs: v = std::fabs(a); break;
        case Op::Sign: v = a > 0 ? 1.0 : (a < 0 ? -1.0 : 0.0); break;
        case Op::Step: v = a > 0 ? 1.0 : (a < 0 ? 0.0 : 0.5); break;
        case Op::Atan2: v = std::atan2(a, r[I.b]); break;
        case Op::Min: v = std::min(a, r[I.b]); break;
        case Op::Max: v = std::max(a, r[I.b]); break;
        case Op::SinCos: mpct_sincos(a, &v, &r[I.b]); break;
        default: v = std::nan(""); break;
        }
        r[I.dst] = v;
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
