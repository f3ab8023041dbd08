#pragma once
/// \file Symbolic.h
/// Expressions over a fixed list of named inputs, differentiated exactly and lowered to Tapes.
///
/// An expression is a node of a directed acyclic graph that each Symbolic owns: every node is
/// made once (hash-consing), so a subexpression used twice, a helper used by every equation or a
/// derivative that repeats a factor is one node, and a chain of helpers stays as long as it was
/// written. Construction simplifies locally (constants fold, x + 0, x * 1, x * 0, x - x, -(-x)) and
/// orders the operands of commutative operations by node number. Derivatives are taken by
/// reverse accumulation on the graph, once per expression, and are graph nodes themselves.
///
/// Node numbers follow the order of construction, and nothing depends on addresses, hashes of
/// pointers or any state outside the Symbolic: the same calls give the same graph, and lowering
/// (in node order) the same tape, bit for bit, whatever else the process has compiled.

#include "expr/Ast.h"
#include "expr/Tape.h"

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace mpct {

/// An expression could not be built: an unknown name, a constant operation that is undefined or
/// not finite (1/0, log(0), asin(2), exp(1000)), or a model past the size limit; `offset` is where
/// in the expression text (AstNode::offset).
struct SymbolicError : std::runtime_error {
    SymbolicError(const std::string& message, int off) : std::runtime_error(message), offset(off) {}
    int offset;
};

class Symbolic {
public:
    /// A handle to an expression of this Symbolic (valid while it lives).
    struct Expr {
        int id = -1;
        bool operator==(const Expr&) const = default;
    };

    /// Graph nodes a Symbolic may hold (a document's expressions and all their derivatives): far
    /// above real models (PVTOL needs a few hundred), small enough to refuse a runaway in seconds.
    static constexpr int kMaxNodes = 4'000'000;

    /// The inputs, in the order of the tapes' input vector; at most `maxNodes` nodes.
    explicit Symbolic(const std::vector<std::string>& inputs, int maxNodes = kMaxNodes);
    ~Symbolic();
    Symbolic(const Symbolic&) = delete;
    Symbolic& operator=(const Symbolic&) = delete;

    /// `name` stands for `tree` in later expressions (a helper definition). Throws SymbolicError.
    void define(const std::string& name, const AstNode& tree);
    /// The expression of `tree`; names are inputs, helpers or built-in constants. Throws SymbolicError.
    Expr build(const AstNode& tree);
    /// d e / d input[i].
    Expr derivative(Expr e, int input);
    /// The non-zero partial derivatives of `e`: (input, d e / d input), inputs ascending.
    const std::vector<std::pair<int, Expr>>& gradient(Expr e);
    /// True if `e` is identically zero.
    bool isZero(Expr e) const;
    /// One tape computing `outputs`, sharing common sub-expressions across all of them.
    Tape lower(const std::vector<Expr>& outputs) const;
    /// e at inputs = values, by evaluating the graph node by node (the reference of tests).
    double evaluate(Expr e, const std::vector<double>& values) const;
    /// Nodes made so far.
    int size() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace mpct
