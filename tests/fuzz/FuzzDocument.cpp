// libFuzzer harness, structure-aware: the input steers a generator of problem documents of the
// shapes that once took minutes or the stack (chains and DAGs of helpers, towers of constant
// powers, deep nesting of arrays and inline tables, long dotted keys, sparse models of many
// states), which random bytes almost never reach, then reads and compiles them as `check` does.
#include "model/Model.h"
#include "problem/ProblemReader.h"

#include <fuzzer/FuzzedDataProvider.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace {

const char* kFunctions[] = {"sin", "cos", "tan", "exp", "log", "sqrt", "abs", "tanh", "atan", "sinh"};
const char* kOperators[] = {" + ", " - ", "*", "/", "^"};

/// A small expression over `names` (helpers so far, and the inputs).
std::string expression(FuzzedDataProvider& in, const std::vector<std::string>& names, int depth)
{
    const int kind = in.ConsumeIntegralInRange(0, depth > 0 ? 4 : 1);
    switch (kind) {
    case 0: return names[in.ConsumeIntegralInRange<size_t>(0, names.size() - 1)];
    case 1: {
        // a constant, sometimes one that does not fit a double
        const double v = in.ConsumeFloatingPointInRange(-1e3, 1e3);
        return in.ConsumeBool() ? std::to_string(v) : std::to_string(in.ConsumeIntegralInRange(-10, 1000000000));
    }
    case 2:
        return std::string(kFunctions[in.ConsumeIntegralInRange<size_t>(0, std::size(kFunctions) - 1)]) + "(" +
               expression(in, names, depth - 1) + ")";
    case 3:
        return "(" + expression(in, names, depth - 1) + kOperators[in.ConsumeIntegralInRange<size_t>(0, 4)] +
               expression(in, names, depth - 1) + ")";
    default: {
        // a tower of powers of constants: 9^9^9, 2^1000000000, 10^(10^10)
        std::string t = std::to_string(in.ConsumeIntegralInRange(2, 10));
        for (int i = in.ConsumeIntegralInRange(1, 4); i > 0; --i)
            t = std::to_string(in.ConsumeIntegralInRange(2, 1000000000)) + "^" + (in.ConsumeBool() ? "(" + t + ")" : t);
        return t;
    }
    }
}

std::string nested(FuzzedDataProvider& in)
{
    const int depth = in.ConsumeIntegralInRange(0, 20000);
    if (in.ConsumeBool())
        return std::string(static_cast<size_t>(depth), '[') + std::string(static_cast<size_t>(depth), ']');
    std::string s;
    for (int i = 0; i < depth; ++i)
        s += "{a=";
    return s + "1" + std::string(static_cast<size_t>(depth), '}');
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    FuzzedDataProvider in(data, size);
    const int states = in.ConsumeIntegralInRange(1, in.ConsumeBool() ? 400 : 4);
    std::string x, ode, x0, cost;
    std::vector<std::string> names;
    for (int i = 0; i < states; ++i) {
        const std::string n = "x" + std::to_string(i);
        x += (i ? ", \"" : "\"") + n + "\"";
        names.push_back(n);
    }
    names.push_back("u");
    // Helpers: a chain (each uses the one before), or a DAG (each uses two earlier ones).
    std::string let;
    const int helpers = in.ConsumeIntegralInRange(0, in.ConsumeBool() ? 3000 : 30);
    const bool dag = in.ConsumeBool();
    for (int i = 0; i < helpers; ++i) {
        const std::string h = "h" + std::to_string(i);
        std::string e;
        if (i > 0 && in.ConsumeBool()) {
            const std::string prev = "h" + std::to_string(i - 1);
            const std::string other = dag ? "h" + std::to_string(in.ConsumeIntegralInRange(0, i - 1)) : prev;
            e = std::string(kFunctions[in.ConsumeIntegralInRange<size_t>(0, std::size(kFunctions) - 1)]) + "(" + prev +
                ")" + kOperators[in.ConsumeIntegralInRange<size_t>(0, 3)] + other;
        } else {
            e = expression(in, names, 3);
        }
        let += h + " = \"" + e + "\"\n";
        names.push_back(h);
    }
    for (int i = 0; i < states; ++i) {
        // sparse: each state sees its neighbour and, now and then, a helper
        std::string rhs = "-x" + std::to_string(i);
        if (i > 0)
            rhs += " + 0.5*x" + std::to_string(i - 1);
        if (i == 0)
            rhs += " + u";
        if (helpers > 0 && in.ConsumeBool())
            rhs += " + 0.01*h" + std::to_string(in.ConsumeIntegralInRange(0, helpers - 1));
        ode += "x" + std::to_string(i) + " = \"" + rhs + "\"\n";
        x0 += "x" + std::to_string(i) + " = \"uniform(-1, 1)\"\n";
        cost += (i ? " + x" : "x") + std::to_string(i) + "^2";
    }
    std::string extra;
    if (in.ConsumeBool()) { // a key toml11 would recurse on, or split part by part
        if (in.ConsumeBool()) {
            extra = "z = " + nested(in) + "\n";
        } else {
            extra = "k";
            for (int i = in.ConsumeIntegralInRange(0, 50000); i > 0; --i)
                extra += ".k";
            extra += " = 1\n";
        }
    }
    const std::string text = extra + "name = \"fuzz\"\ntau = 0.05\n[variables]\nx = [" + x +
                             "]\nu = [\"u\"]\n[controls]\nmin = [-1]\nmax = [1]\n[let]\n" + let + "[ode]\n" + ode +
                             "[cost]\nstage = \"" + cost + " + 0.1*u^2 + " + expression(in, names, 4) +
                             "\"\n[scenario.x0]\n" + x0;
    const mpct::ReadResult r = mpct::readProblem(text, "fuzz.toml");
    if (r.problem) {
        try {
            mpct::Model::compile(*r.problem, "fuzz.toml");
        } catch (const mpct::CompileError&) {
        }
    }
    return 0;
}
