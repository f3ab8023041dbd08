#include "expr/CSource.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace mpct {

std::string cLiteral(double v)
{
    if (std::isnan(v))
        return "NAN";
    if (std::isinf(v))
        return v > 0 ? "INFINITY" : "(-INFINITY)";
    char b[40];
    std::snprintf(b, sizeof b, "%a", v);
    return v < 0 ? std::string("(").append(b).append(")") : std::string(b);
}

CStatements emitC(const Tape& tape, const std::vector<std::string>& inputs, const std::string& prefix)
{
    if (static_cast<int>(inputs.size()) != tape.numInputs())
        throw std::invalid_argument("emitC: expected " + std::to_string(tape.numInputs()) + " input expressions");
    const int nIn = tape.numInputs(), nConst = static_cast<int>(tape.constants().size());
    auto reg = [&](int r) -> std::string {
        if (r < nIn)
            return inputs[static_cast<size_t>(r)];
        if (r < nIn + nConst)
            return cLiteral(tape.constants()[static_cast<size_t>(r - nIn)]);
        return prefix + std::to_string(r);
    };
    CStatements out;
    std::string& c = out.code;
    for (const Instruction& I : tape.code()) {
        const std::string a = reg(I.a), d = prefix + std::to_string(I.dst);
        std::string v;
        auto call = [&](const char* f) { return std::string(f) + "(" + a + ")"; };
        switch (I.op) {
        case Op::Add: v = a + " + " + reg(I.b); break;
        case Op::Sub: v = a + " - " + reg(I.b); break;
        case Op::Mul: v = a + " * " + reg(I.b); break;
        case Op::Div: v = a + " / " + reg(I.b); break;
        case Op::Neg: v = std::string("-") + a; break;
        case Op::Powi:
            v = I.n == 2 ? a + " * " + a : std::string("mpct_powi(") + a + ", " + std::to_string(I.n) + ")";
            break;
        case Op::Pow: v = std::string("pow(") + a + ", " + reg(I.b) + ")"; break;
        case Op::Sqrt: v = call("sqrt"); break;
        case Op::Sin: v = call("mpct_sin"); break;
        case Op::Cos: v = call("mpct_cos"); break;
        case Op::Tan: v = call("tan"); break;
        case Op::Asin: v = call("asin"); break;
        case Op::Acos: v = call("acos"); break;
        case Op::Atan: v = call("atan"); break;
        case Op::Sinh: v = call("sinh"); break;
        case Op::Cosh: v = call("cosh"); break;
        case Op::Tanh: v = call("tanh"); break;
        case Op::Exp: v = call("exp"); break;
        case Op::Log: v = call("log"); break;
        case Op::Abs: v = call("fabs"); break;
        case Op::Sign: v = std::string("(") + a + " > 0 ? 1.0 : (" + a + " < 0 ? -1.0 : 0.0))"; break;
        case Op::Step: v = std::string("(") + a + " > 0 ? 1.0 : (" + a + " < 0 ? 0.0 : 0.5))"; break;
        case Op::Atan2: v = std::string("atan2(") + a + ", " + reg(I.b) + ")"; break;
        // std::min(a, b) and std::max(a, b), NaN cases included
        case Op::Min: v = std::string("(") + reg(I.b) + " < " + a + " ? " + reg(I.b) + " : " + a + ")"; break;
        case Op::Max: v = std::string("(") + a + " < " + reg(I.b) + " ? " + reg(I.b) + " : " + a + ")"; break;
        case Op::SinCos: {
            const std::string cd = prefix + std::to_string(I.b);
            for (const std::string& piece :
                 {std::string("    double "), d, std::string(", "), cd, std::string(";\n    mpct_sincos("), a,
                  std::string(", &"), d, std::string(", &"), cd, std::string(");\n")})
                c += piece;
            continue;
        }
        default: throw std::logic_error("emitC: unknown instruction");
        }
        c += "    const double " + d + " = " + v + ";\n";
    }
    for (int i = 0; i < tape.numOutputs(); ++i)
        out.outputs.push_back(reg(tape.outputRegister(i)));
    return out;
}

} // namespace mpct
