#pragma once
/// \file ExpressionParser.h
/// Recursive-descent parser for the expression language: `+ - * / ^` (and `**` as a synonym of
/// `^`), unary minus, parentheses, numeric literals, names and calls of the built-in functions.
/// Every error carries its position in the text.
///
/// Hostile input is bounded: the parser recurses only into nested parentheses, calls, signs and
/// exponents, at most kMaxNesting deep, and an expression has at most kMaxNodes operands and
/// operators; beyond either, a positioned error. It runs in time linear in the text.

#include "expr/Ast.h"

#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace mpct {

/// How deeply an expression may nest parentheses, function calls, signs and exponents (real
/// models: under 20).
constexpr int kMaxNesting = 100;
/// How many operands and operators an expression may have (real models: a few hundred).
constexpr int kMaxNodes = 100000;
/// How long a name may be.
constexpr int kMaxNameLength = 128;

/// True if `s` is a name of the language: a letter or `_`, then letters, digits and `_`, at most
/// kMaxNameLength characters.
bool isIdentifier(std::string_view s);
/// `s` as a message shows it: at most 40 characters, the rest elided.
std::string shortened(std::string_view s);

/// A parse failure: a message and the 0-based offset of the offending token in the text.
struct ExprError {
    std::string message;
    int offset = 0;
};

/// Result of parsing: either a tree or an error.
struct ParseResult {
    std::optional<AstNode> tree;
    std::optional<ExprError> error;
    explicit operator bool() const { return tree.has_value(); }
};

/// Decides whether a bare identifier is a known name. Returns an empty string when known, or
/// an explanation otherwise (so the caller can say *why*, e.g. "defined later").
using NameResolver = std::function<std::string(const std::string& name)>;

/// Parses `text`; every identifier that is not a function call is checked with `resolve`.
ParseResult parseExpression(std::string_view text, const NameResolver& resolve);

/// Collects the names an expression references (for dependency checks).
void collectNames(const AstNode& node, std::vector<std::string>& out);

} // namespace mpct

namespace mpct {
/// Evaluates a tree that contains no names other than built-in constants (used for numbers
/// written as expressions, e.g. distribution arguments such as `0.8*pi`). NaN when not constant.
double evaluateConstant(const AstNode& node);
/// Evaluates a tree with names looked up by `value` (NaN for unknown names).
double evaluate(const AstNode& node, const std::function<double(const std::string&)>& value);
} // namespace mpct
