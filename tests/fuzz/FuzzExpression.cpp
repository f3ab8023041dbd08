// libFuzzer harness: the expression parser, and walking what it returns (evaluation, names).
#include "expr/ExpressionParser.h"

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
    }
    return 0;
}
