// The expression graph: constants that are not finite refused where they are, chains of helpers
// and their derivatives as long as they were written, the size limit, local simplifications.
#include "expr/Symbolic.h"
#include "expr/ExpressionParser.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace mpct;

namespace {
AstNode parse(const std::string& text)
{
    auto r = parseExpression(text, [](const std::string&) { return std::string(); });
    if (!r)
        throw std::runtime_error(text + ": " + r.error->message);
    return *r.tree;
}
/// "h" and i, appended (GCC 12 warns, wrongly, about "h" + std::string: -Wrestrict).
std::string h(int i)
{
    std::string s = "h";
    s.append(std::to_string(i));
    return s;
}

/// The offset and message of the error building `text` over inputs a and b, or (-1, "").
std::pair<int, std::string> refusal(const std::string& text)
{
    Symbolic sym({"a", "b"});
    try {
        sym.build(parse(text));
    } catch (const SymbolicError& e) {
        return {e.offset, e.what()};
    }
    return {-1, ""};
}
} // namespace

TEST(Symbolic, ConstantsThatAreNotFiniteAreRefusedWhereTheyAre)
{
    const std::pair<const char*, const char*> cases[] = {
        // the text, and where the error points (the operator or function that gives the value)
        {"a + asin(2)", "asin"}, {"a*(-8)^(1/3)", "^"},     {"1e300*1e300 + a", "*"},   {"exp(1000)*b", "exp"},
        {"9^9^9 - a", "^"},      {"a + 2^1000000000", "^"}, {"10^(10^10)", "^"},        {"a/0", "/"},
        {"log(0) + a", "log"},   {"sqrt(-1) + a", "sqrt"},  {"b*(1/(a - a) + 1)", "/"}, {"-(1e308*10)", "*"},
    };
    for (const auto& [text, at] : cases) {
        const auto [offset, message] = refusal(text);
        const std::string t = text;
        EXPECT_EQ(offset, static_cast<int>(t.find(at))) << text << ": " << message;
        EXPECT_NE(message.find("a model's constants must be finite"), std::string::npos) << text << ": " << message;
    }
    EXPECT_EQ(refusal("a^(1/3) + 2^b + log(2)").first, -1) << "finite, and not constant";
    // 9^9^9 is 9^(9^9): the inner power is finite, the outer one is not (the first caret).
    EXPECT_NE(refusal("9^9^9").second.find("inf"), std::string::npos);
    EXPECT_NE(refusal("asin(2)").second.find("nan"), std::string::npos);
}

TEST(Symbolic, AChainOfHelpersAndItsDerivativesStayAsLongAsWritten)
{
    // h_i = sin(h_{i-1}): its value is n sines, its derivative n cosines and n products, its second
    // derivative a few times more; expanded as trees they would grow with the square of n.
    for (int n : {10, 1000, 20000}) {
        Symbolic sym({"a"});
        sym.define("h0", parse("a"));
        for (int i = 1; i <= n; ++i)
            sym.define(h(i), parse("sin(" + h(i - 1) + ")"));
        const Symbolic::Expr f = sym.build(parse(h(n) + " + a"));
        const Symbolic::Expr d = sym.derivative(f, 0);
        const Symbolic::Expr dd = sym.derivative(d, 0);
        EXPECT_EQ(sym.lower({f}).numInstructions(), n + 1) << n;
        EXPECT_LE(sym.lower({f, d}).numInstructions(), 3 * n + 3) << n; // sin and cos fused
        EXPECT_LE(sym.size(), 12 * n + 20) << n;
        // d/da sin(sin(a)) + a = cos(sin(a)) cos(a) + 1, by hand for n = 10 at a = 0.3
        if (n == 10) {
            double v = 0.3, dv = 1.0;
            for (int i = 0; i < n; ++i) {
                dv *= std::cos(v);
                v = std::sin(v);
            }
            EXPECT_NEAR(sym.evaluate(d, {0.3}), dv + 1.0, 1e-15);
            EXPECT_NE(sym.evaluate(dd, {0.3}), 0.0);
        }
    }
}

TEST(Symbolic, AGraphPastItsLimitIsRefusedSayingWhichLimit)
{
    Symbolic sym({"a"}, 200);
    sym.define("h0", parse("a"));
    try {
        for (int i = 1; i <= 300; ++i)
            sym.define(h(i), parse("sin(" + h(i - 1) + ")"));
        FAIL() << "300 sines in a graph of at most 200 nodes";
    } catch (const SymbolicError& e) {
        EXPECT_NE(std::string(e.what()).find("the model is too large: more than 200 operations"), std::string::npos)
            << e.what();
    }
}

TEST(Symbolic, LocalSimplificationsAndSharing)
{
    Symbolic sym({"a", "b"});
    const auto e = [&](const char* t) { return sym.build(parse(t)); };
    EXPECT_TRUE(sym.isZero(e("a - a")));
    EXPECT_TRUE(sym.isZero(e("sin(a)*0 + b - b")));
    EXPECT_EQ(e("-(-a)"), e("a"));
    EXPECT_EQ(e("a*b"), e("b*a")) << "commutative operands in one order";
    EXPECT_EQ(e("sin(a) + 0"), e("sin(a)"));
    EXPECT_EQ(e("2*(3*a)"), e("6*a")) << "constant factors fold";
    EXPECT_EQ(e("a^2"), e("a*a"));
    EXPECT_EQ(sym.lower({e("2*(3*a)")}).numInstructions(), 1);
    // The same calls make the same graph: node numbers, and so the tape, follow the calls alone.
    Symbolic other({"a", "b"});
    for (const char* t : {"a - a", "sin(a)*0 + b - b", "-(-a)", "a", "a*b", "b*a", "sin(a) + 0", "sin(a)", "2*(3*a)",
                          "6*a", "a^2", "a*a", "2*(3*a)"})
        other.build(parse(t));
    EXPECT_EQ(other.size(), sym.size());
    const Symbolic::Expr f = e("exp(a*b)/(1 + b^2)");
    const Symbolic::Expr g = other.build(parse("exp(a*b)/(1 + b^2)"));
    EXPECT_EQ(f, g);
    EXPECT_EQ(sym.lower({f, sym.derivative(f, 1)}).listing(), other.lower({g, other.derivative(g, 1)}).listing());
}
