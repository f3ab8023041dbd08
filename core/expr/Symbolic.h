#pragma once
/// \file Symbolic.h
/// Expressions over a fixed list of named inputs, differentiated exactly and lowered to Tapes.
/// This is the expression layer's whole interface to GiNaC, which stays a private dependency:
/// no GiNaC type appears here, so nothing above this layer compiles against it.
///
/// GiNaC keeps global, unsynchronised state, so a Symbolic holds GiNaC's process-wide lock from
/// construction to destruction: one Symbolic at a time per thread, and others wait.

#include "expr/Ast.h"
#include "expr/Tape.h"

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace mpct {

/// An expression could not be built: an unknown name, or an operation undefined for constant
/// operands (1/0, log(0)); `offset` is where in the expression text (AstNode::offset).
struct SymbolicError : std::runtime_error {
    SymbolicError(const std::string& message, int off) : std::runtime_error(message), offset(off) {}
    int offset;
};

class Symbolic {
public:
    /// A handle to an expression of this Symbolic (valid while it lives).
    struct Expr {
        int id = -1;
    };

    /// The inputs, in the order of the tapes' input vector.
    explicit Symbolic(const std::vector<std::string>& inputs);
    ~Symbolic();
    Symbolic(const Symbolic&) = delete;
    Symbolic& operator=(const Symbolic&) = delete;

    /// `name` stands for `tree` in later expressions (a helper definition). Throws SymbolicError.
    void define(const std::string& name, const AstNode& tree);
    /// The expression of `tree`; names are inputs, helpers or built-in constants. Throws SymbolicError.
    Expr build(const AstNode& tree);
    /// d e / d input[i].
    Expr derivative(Expr e, int input);
    /// True if `e` is identically zero.
    bool isZero(Expr e) const;
    /// One tape computing `outputs`, sharing common sub-expressions across all of them.
    Tape lower(const std::vector<Expr>& outputs) const;
    /// e at inputs = values, by GiNaC's own arithmetic (slow; the reference of tests).
    double evaluate(Expr e, const std::vector<double>& values) const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace mpct
