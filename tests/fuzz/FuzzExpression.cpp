// libFuzzer harness: the expression parser, walking what it returns (evaluation, names), and the
// expression graph: the expression, its gradient and Hessian, lowered to a tape and run.
#include "expr/ExpressionParser.h"
#include "expr/Symbolic.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    const mpct::NameResolver known = [](const std::string& n) {
        return n == "x" || n == "y" || n == "u" ? std::string() : "unknown name '" + n + "'";
    };
    const mpct::ParseResult r = mpct::parseExpression(text, known);
    if (r.tree) {
        std::vector<std::string> names;
        mpct::collectNames(*r.tree, names);
        (void)mpct::evaluate(*r.tree, [](const std::string&) { return 0.5; });
        try {
            mpct::Symbolic sym({"x", "y", "u"}, 200000);
            const mpct::Symbolic::Expr e = sym.build(*r.tree);
            std::vector<mpct::Symbolic::Expr> out{e};
            for (int i = 0; i < 3; ++i) {
                const mpct::Symbolic::Expr d = sym.derivative(e, i);
                out.push_back(d);
                for (int j = 0; j < 3; ++j)
                    out.push_back(sym.derivative(d, j));
            }
            const mpct::Tape t = sym.lower(out);
            (void)t({0.3, -0.7, 1.1});
        } catch (const mpct::SymbolicError&) {
        }
    }
    return 0;
}
