#include "expr/ExpressionParser.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace mpct;

namespace {
NameResolver knows(std::vector<std::string> names)
{
    return [names](const std::string& n) -> std::string {
        for (const auto& k : names)
            if (k == n)
                return {};
        return "unknown name '" + n + "'";
    };
}
double value(const std::string& text)
{
    auto r = parseExpression(text, knows({}));
    EXPECT_TRUE(r) << text << ": " << (r.error ? r.error->message : "");
    return r ? evaluateConstant(*r.tree) : std::nan("");
}
} // namespace

TEST(ExpressionParser, PrecedenceAndAssociativity)
{
    EXPECT_DOUBLE_EQ(value("1 + 2*3"), 7);
    EXPECT_DOUBLE_EQ(value("2^3^2"), 512); // right associative
    EXPECT_DOUBLE_EQ(value("-2^2"), -4);   // unary minus binds looser than ^
    EXPECT_DOUBLE_EQ(value("2**3"), 8);    // ** is a synonym of ^
    EXPECT_DOUBLE_EQ(value("8/2/2"), 2);   // left associative
    EXPECT_DOUBLE_EQ(value("1 - 2 - 3"), -4);
    EXPECT_DOUBLE_EQ(value("2^-1"), 0.5);
    EXPECT_DOUBLE_EQ(value("max(1, min(5, 3))"), 3);
    EXPECT_DOUBLE_EQ(value("atan2(1, 1)*4"), M_PI);
    EXPECT_DOUBLE_EQ(value("1.5e-3*2E+3"), 3);
}

TEST(ExpressionParser, ErrorsCarryTheOffendingTokenAndOffset)
{
    struct Case {
        const char* text;
        int offset;
        const char* fragment;
    } cases[] = {
        {"x +* y", 3, "'*'"},
        {"sin(x", 5, "expected ',' or ')'"},
        {"x + y)", 5, "unexpected ')'"},
        {"foo(x)", 0, "unknown function 'foo'"},
        {"x y", 2, "unexpected 'y'"},
        {"x + zz", 4, "unknown name 'zz'"},
        {"atan2(x)", 0, "takes 2 arguments, got 1"},
        {"x # 2", 2, "unexpected character '#'"},
        {"sin + 1", 0, "needs arguments"},
        {"(x + 1", 6, "expected ')'"},
        {"", 0, "expected a number"},
    };
    for (const auto& c : cases) {
        auto r = parseExpression(c.text, knows({"x", "y"}));
        ASSERT_FALSE(r) << c.text;
        ASSERT_TRUE(r.error);
        EXPECT_EQ(r.error->offset, c.offset) << c.text << ": " << r.error->message;
        EXPECT_NE(r.error->message.find(c.fragment), std::string::npos) << c.text << ": " << r.error->message;
    }
}

TEST(ExpressionParser, CollectsNames)
{
    auto r = parseExpression("a*sin(b) + pi*a", knows({"a", "b"}));
    ASSERT_TRUE(r);
    std::vector<std::string> names;
    collectNames(*r.tree, names);
    EXPECT_EQ(names, (std::vector<std::string>{"a", "b", "pi", "a"}));
}

TEST(ExpressionParser, AnUnexpectedCharacterIsShownWhole)
{
    auto message = [](const std::string& text) {
        const auto r = parseExpression(text, [](const std::string&) { return std::string(); });
        return r.error ? r.error->message : std::string();
    };
    EXPECT_EQ(message("a + \xc3\xa9"), "unexpected character '\xc3\xa9'");         // é, not its lead byte
    EXPECT_EQ(message("a \xe2\x88\x92 b"), "unexpected character '\xe2\x88\x92'"); // U+2212, a minus sign
    EXPECT_EQ(message("a + \x01"), "unexpected character (the byte 0x01)");
    EXPECT_EQ(message("a + \xff"), "unexpected character (the byte 0xff)");
}
