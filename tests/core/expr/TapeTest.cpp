// Tapes against the expression graph's own evaluation, and their derivatives against central
// finite differences, for expressions that together use every function of the language.
#include "expr/ExpressionParser.h"
#include "expr/Symbolic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

using namespace mpct;

namespace {

const char* kExpressions[] = {
    "sin(a)*cos(b) + tan(c)",
    "asin(a) - acos(b)*atan(c)",
    "sinh(a)/cosh(b) + tanh(c)^2",
    "exp(-a*b)*log(c + 1)",
    "sqrt(a^2 + b^2 + c)",
    "abs(a - b)*sign(c - 0.5) + abs(c)",
    "atan2(a - 0.5, b + 0.1)",
    "min(a, b)*max(b, c) + min(c, 0.3)",
    "pow(a, 2.5) + pow(b, c)",
    "a^3 - 2*a^2*b + b^-2",
    "1/(1 + exp(-(a - b)/c))",
    "(a + b + c)^(-1/2)",
    "log(a)*a^b",
    "cos(a*b*c)^3 - sin(a + b)^2",
    "tanh(a)*sqrt(b)/(c + 2)",
    "exp(sin(a)) + log(cosh(b)) - atan(c^2)",
    "max(a*b, c^2) - min(a - b, c - a)",
    "a*b*c + a*b + b*c + a*c",
    "(a - 0.3)^4/(b + 0.1)^3",
    "sqrt(abs(a - c) + 0.1) * atan2(c, a)",
    "-a + -(-b) - c*(-1)",
    "asin(a*b) + acos(c*b)",
    "2^a + a^2 + pi*c",
    "sinh(a - b)*cosh(c) - tanh(a*b)",
};

AstNode parse(const std::string& text)
{
    auto r = parseExpression(text, [](const std::string&) { return std::string(); });
    if (!r)
        throw std::runtime_error(text + ": " + r.error->message);
    return *r.tree;
}

struct Compiled {
    std::unique_ptr<Symbolic> sym; // over a, b, c
    Symbolic::Expr f;
    std::vector<Symbolic::Expr> grad;
    std::vector<Symbolic::Expr> hess; // row-major 3x3
    Tape tape;                        // outputs: f, grad (3), hess (9)
};

Compiled compile(const std::string& text)
{
    Compiled c;
    c.sym = std::make_unique<Symbolic>(std::vector<std::string>{"a", "b", "c"});
    c.f = c.sym->build(parse(text));
    std::vector<Symbolic::Expr> out{c.f};
    for (int i = 0; i < 3; ++i)
        c.grad.push_back(c.sym->derivative(c.f, i));
    for (Symbolic::Expr g : c.grad)
        for (int i = 0; i < 3; ++i)
            c.hess.push_back(c.sym->derivative(g, i));
    out.insert(out.end(), c.grad.begin(), c.grad.end());
    out.insert(out.end(), c.hess.begin(), c.hess.end());
    c.tape = c.sym->lower(out);
    return c;
}

double relErr(double a, double b) { return std::fabs(a - b) / std::max(1.0, std::fabs(b)); }

} // namespace

TEST(Tape, EveryFunctionIsCovered)
{
    std::string all;
    for (const char* e : kExpressions)
        all += e;
    for (const auto& f : builtinFunctions())
        EXPECT_NE(all.find(std::string(f.name) + "("), std::string::npos) << f.name;
    EXPECT_GE(std::size(kExpressions), 20u);
}

TEST(Tape, MatchesTheGraphsOwnEvaluation)
{
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> U(0.2, 0.8);
    for (const char* text : kExpressions) {
        Compiled c = compile(text);
        for (int k = 0; k < 5; ++k) {
            std::vector<double> in{U(rng), U(rng), U(rng)};
            std::vector<double> out = c.tape(in);
            EXPECT_LE(relErr(out[0], c.sym->evaluate(c.f, in)), 1e-12) << text;
            for (int i = 0; i < 3; ++i)
                EXPECT_LE(relErr(out[1 + i], c.sym->evaluate(c.grad[static_cast<size_t>(i)], in)), 1e-12) << text;
            for (int i = 0; i < 9; ++i)
                EXPECT_LE(relErr(out[4 + i], c.sym->evaluate(c.hess[static_cast<size_t>(i)], in)), 1e-11) << text;
        }
    }
}

TEST(Tape, DerivativesMatchCentralFiniteDifferences)
{
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> U(0.2, 0.8);
    const double h = 1e-6;
    for (const char* text : kExpressions) {
        Compiled c = compile(text);
        for (int k = 0; k < 5; ++k) {
            std::vector<double> in{U(rng), U(rng), U(rng)};
            std::vector<double> out = c.tape(in);
            for (int j = 0; j < 3; ++j) {
                std::vector<double> ip = in, im = in;
                ip[j] += h;
                im[j] -= h;
                std::vector<double> op = c.tape(ip), om = c.tape(im);
                const double fd = (op[0] - om[0]) / (2 * h);
                EXPECT_NEAR(out[1 + j], fd, 1e-6 * std::max(1.0, std::fabs(fd))) << text << " d/d"
                                                                                 << "abc"[j];
                for (int i = 0; i < 3; ++i) {
                    const double fd2 = (op[1 + i] - om[1 + i]) / (2 * h);
                    EXPECT_NEAR(out[4 + 3 * i + j], fd2, 2e-5 * std::max(1.0, std::fabs(fd2))) << text << " d2/d"
                                                                                               << "abc"[i] << "d"
                                                                                               << "abc"[j];
                }
            }
        }
    }
}

TEST(Tape, SharesCommonSubexpressions)
{
    Symbolic sym({"a", "b"});
    const std::string text = "sin(a*b) + sin(a*b)^2 + cos(a*b)";
    const Symbolic::Expr f = sym.build(parse(text));
    // a*b, sin and cos (fused into one sincos), square and two additions: each subexpression once.
    Tape t = sym.lower({f});
    EXPECT_EQ(t.numInstructions(), 5);
    EXPECT_NE(t.listing().find("sincos"), std::string::npos) << t.listing();
    // Two outputs sharing everything but the last operation.
    Tape two = sym.lower({f, sym.build(parse("(" + text + ")*a"))});
    EXPECT_EQ(two.numInstructions(), 6);
    std::vector<double> out = two({0.3, 0.7});
    const double ab = 0.21;
    EXPECT_NEAR(out[0], std::sin(ab) + std::sin(ab) * std::sin(ab) + std::cos(ab), 1e-15);
    EXPECT_NEAR(out[1], 0.3 * out[0], 1e-15);
}

TEST(Tape, InPlaceFramesMatchEvalAndKnowStructuralZeros)
{
    // d/dc of a function of a and b is structurally zero; the frame gives eval's values in place.
    Compiled c = compile("a*sin(b) + cos(b)*a^2");
    const std::vector<double> in{0.4, -1.3, 2.0};
    const std::vector<double> out = c.tape(in);
    TapeFrame frame(c.tape);
    std::copy(in.begin(), in.end(), frame.inputs());
    frame.run();
    for (int i = 0; i < c.tape.numOutputs(); ++i)
        EXPECT_EQ(frame.out(i), out[static_cast<size_t>(i)]) << i;
    EXPECT_FALSE(c.tape.isZeroOutput(0));
    EXPECT_FALSE(c.tape.isZeroOutput(1)); // d/da
    EXPECT_FALSE(c.tape.isZeroOutput(2)); // d/db
    EXPECT_TRUE(c.tape.isZeroOutput(3));  // d/dc
    EXPECT_EQ(out[3], 0.0);
}

TEST(Tape, KinkFunctionsHaveRealDerivatives)
{
    // abs, min and max have real derivatives (sign and steps), not complex ones.
    Compiled c = compile("abs(a - b) + max(a, c) + min(b, c)");
    std::vector<double> out = c.tape({0.7, 0.2, 0.5});
    EXPECT_DOUBLE_EQ(out[0], 0.5 + 0.7 + 0.2);
    EXPECT_DOUBLE_EQ(out[1], 1.0 + 1.0);  // d/da: sign(a-b) + [a > c]
    EXPECT_DOUBLE_EQ(out[2], -1.0 + 1.0); // d/db: -sign(a-b) + [b < c]
    EXPECT_DOUBLE_EQ(out[3], 0.0);        // d/dc
}

TEST(Tape, CompiledModelsAreBitIdenticalAcrossProcesses)
{
    const std::string cmd = std::string(MPCT_BINARY_DIR) + "/tests/core/tape_digest " + MPCT_SOURCE_DIR +
                            "/resources/examples/pvtol.toml " + MPCT_SOURCE_DIR + "/resources/examples/cstr.toml";
    std::set<std::string> digests;
    for (int i = 0; i < 20; ++i) {
        FILE* p = ::popen(cmd.c_str(), "r");
        ASSERT_NE(p, nullptr);
        char buf[64] = {};
        ASSERT_NE(std::fgets(buf, sizeof buf, p), nullptr);
        ASSERT_EQ(::pclose(p), 0);
        digests.insert(buf);
    }
    EXPECT_EQ(digests.size(), 1u) << "the same document compiled to different tapes in different processes";
}
