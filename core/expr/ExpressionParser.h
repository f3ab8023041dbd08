#pragma once
/// \file ExpressionParser.h
/// Recursive-descent parser for the expression language: `+ - * / ^` (and `**` as a synonym of
/// `^`), unary minus, parentheses, numeric literals, names and calls of the built-in functions.
/// Written here rather than using GiNaC's parser because that one reports neither the position
/// of a syntax error nor of an unknown name.

#include "expr/Ast.h"

#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace mpct {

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
