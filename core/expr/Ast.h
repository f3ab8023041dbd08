#pragma once
/// \file Ast.h
/// The expression tree the problem language parses into. Qt-free, so that documents can be
/// validated on any thread; the compiler (Symbolic) turns it into an expression graph.

#include <string>
#include <vector>

namespace mpct {

/// One node of a parsed expression. `offset` is the 0-based character offset of the node's
/// first token in the expression text, used to place error messages.
///
/// A chain of additions and subtractions is one Add node, of multiplications and divisions one
/// Mul node, evaluated left to right (a - b + c is ((a - b) + c)): the tree is then only as deep
/// as the expression is nested, whatever its length, and walking it recursively is safe.
struct AstNode {
    enum class Kind { Number, Name, Neg, Add, Mul, Pow, Call };
    /// The operator in front of operand i + 1 of an Add or Mul: inverse is - or /.
    struct Op {
        bool inverse = false;
        int offset = 0; ///< of the operator token
    };
    Kind kind = Kind::Number;
    double value = 0.0;        ///< Number only
    std::string text;          ///< Number only: the literal as written (for exact rationals)
    std::string name;          ///< Name: the identifier; Call: the function name
    std::vector<AstNode> args; ///< operands (1 for Neg, 2 for Pow, n for Add, Mul and Call)
    std::vector<Op> ops;       ///< Add and Mul: [args.size() - 1]
    int offset = 0;
};

/// A function of the language: its name and number of arguments.
struct BuiltinFunction {
    const char* name;
    int arity;
};

/// Every function an expression may call.
const std::vector<BuiltinFunction>& builtinFunctions();
/// Named constants an expression may use without declaring them (`pi`).
/// The constants an expression may name (pi).
const std::vector<std::string>& builtinConstants();
bool isBuiltinConstant(const std::string& name);
/// Names a document may not declare: functions, constants and a few reserved literals (I, Pi, ...).
bool isReservedName(const std::string& name);

} // namespace mpct
