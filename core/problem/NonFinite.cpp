#include "problem/NonFinite.h"
#include "base/Phrase.h"

#include "expr/ExpressionParser.h"

#include <cmath>
#include <map>
#include <optional>
#include <sstream>

namespace mpct {

namespace {

std::string num(double v) { return shortNumber(v); }

/// The node as an expression again (the language's syntax, parenthesised where it must be). Built
/// by append: GCC 12 takes "literal" + std::string for an overlapping copy (-Wrestrict).
std::string text(const AstNode& n)
{
    using K = AstNode::Kind;
    std::string s;
    switch (n.kind) {
    case K::Number: return n.text.empty() ? num(n.value) : n.text;
    case K::Name: return n.name;
    case K::Neg: return s.append("-").append(text(n.args[0]));
    case K::Add:
    case K::Mul:
        s = text(n.args[0]);
        for (size_t i = 1; i < n.args.size(); ++i) {
            s.append(n.kind == K::Add ? (n.ops[i - 1].inverse ? " - " : " + ") : (n.ops[i - 1].inverse ? "/" : "*"));
            const bool group = n.args[i].kind == K::Add || (n.kind == K::Mul && n.args[i].kind == K::Mul);
            s.append(group ? "(" : "").append(text(n.args[i])).append(group ? ")" : "");
        }
        return s;
    case K::Pow: return s.append(text(n.args[0])).append("^").append(text(n.args[1]));
    case K::Call:
        s.append(n.name).append("(");
        for (size_t i = 0; i < n.args.size(); ++i)
            s.append(i ? ", " : "").append(text(n.args[i]));
        return s.append(")");
    }
    return s;
}

/// Walks an expression bottom-up: the value of every node, and the first operation whose value or
/// local derivative is not finite while its operands are.
class Walk {
public:
    explicit Walk(const std::map<std::string, double>& values) : m_values(values) {}

    double value(const AstNode& n)
    {
        using K = AstNode::Kind;
        std::vector<double> a;
        for (const AstNode& c : n.args)
            a.push_back(value(c));
        if (!m_found.empty())
            return NAN;
        // the operation on its operands' values: the subtrees are not evaluated again
        AstNode op;
        op.kind = n.kind;
        op.value = n.value;
        op.name = n.name;
        op.ops = n.ops;
        for (double v : a) {
            AstNode c;
            c.value = v;
            op.args.push_back(c);
        }
        const double v = evaluate(op, [&](const std::string& name) {
            const auto it = m_values.find(name);
            return it == m_values.end() ? NAN : it->second;
        });
        if (n.kind == K::Name || n.kind == K::Number)
            return v;
        std::string why;
        const std::string f = n.kind == K::Call ? n.name : n.kind == K::Pow ? "^" : "";
        if (n.kind == K::Mul)
            for (size_t i = 1; i < a.size(); ++i)
                if (n.ops[i - 1].inverse && a[i] == 0.0)
                    why = "a division by 0";
        if (!why.empty())
            ;
        else if (!std::isfinite(v))
            why = "its value is not finite";
        else if (f == "sqrt" && a[0] == 0.0)
            why = "the derivative of sqrt at 0 is not finite";
        else if ((f == "^" || f == "pow") && a[0] == 0.0 && a[1] < 1.0 && a[1] != 0.0)
            why = "the derivative of x^" + num(a[1]) + " at x = 0 is not finite";
        else if ((f == "^" || f == "pow") && a[0] == 0.0 && a[1] < 2.0 && a[1] != 1.0 && a[1] != 0.0)
            why = "the second derivative of x^" + num(a[1]) + " at x = 0 is not finite";
        else if ((f == "asin" || f == "acos") && std::fabs(a[0]) == 1.0)
            why = "the derivative of " + f + " at " + num(a[0]) + " is not finite";
        if (!why.empty()) {
            std::string args;
            for (size_t i = 0; i < a.size(); ++i)
                args += (i ? ", " : "") + num(a[i]);
            m_found = text(n) + (a.size() == 1 ? " at " + num(a[0]) : " at (" + args + ")") + ": " + why;
        }
        return v;
    }
    const std::string& found() const { return m_found; }

private:
    const std::map<std::string, double>& m_values;
    std::string m_found;
};

} // namespace

std::string explainNonFinite(const Problem& prob, const std::vector<double>& x, const std::vector<double>& u,
                             const std::vector<double>& p, const std::vector<double>& d, const std::vector<double>& q)
{
    std::map<std::string, double> values;
    auto put = [&](const std::vector<std::string>& names, const std::vector<double>& v) {
        for (size_t i = 0; i < names.size() && i < v.size(); ++i)
            values[names[i]] = v[i];
    };
    put(prob.x, x);
    put(prob.u, u);
    put(prob.p, p);
    put(prob.d, d);
    put(prob.q, q);
    std::string at;
    for (size_t i = 0; i < prob.x.size() && i < x.size(); ++i)
        at += (i ? ", " : "") + prob.x[i] + " = " + num(x[i]);
    for (size_t i = 0; i < prob.u.size() && i < u.size(); ++i)
        at += ", " + prob.u[i] + " = " + num(u[i]);
    auto check = [&](const std::string& field, const ExprText& e) -> std::string {
        const ParseResult r = parseExpression(e.text, nullptr);
        if (!r.tree)
            return {};
        Walk w(values);
        w.value(*r.tree);
        return w.found().empty() ? std::string() : field + ": " + w.found() + " (where " + at + ")";
    };
    // Helpers first, in order: each is a name the expressions after it see.
    for (const NamedExpr& h : prob.helpers) {
        if (std::string why = check("let." + h.name, h.expr); !why.empty())
            return why;
        const ParseResult r = parseExpression(h.expr.text, nullptr);
        if (r.tree)
            values[h.name] = Walk(values).value(*r.tree);
    }
    for (size_t i = 0; i < prob.ode.size(); ++i)
        if (std::string why = check("ode." + prob.x[i], prob.ode[i]); !why.empty())
            return why;
    if (std::string why = check("cost.stage", prob.stageCost); !why.empty())
        return why;
    for (const NamedExpr& c : prob.constraints)
        if (std::string why = check("constraints." + c.name, c.expr); !why.empty())
            return why;
    return check("cost.terminal", prob.terminalCost);
}

} // namespace mpct
