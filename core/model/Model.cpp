#include "model/Model.h"

#include "base/Machine.h"
#include "expr/ExpressionParser.h"
#include "expr/Symbolic.h"

#include <algorithm>
#include <cstdio>
#include <optional>

namespace mpct {

CompileError::CompileError(Diagnostics d) : std::runtime_error(joinDiagnostics(d)), diagnostics(std::move(d)) {}

std::string modelHash(const Problem& problem)
{
    // Of what the OCP computes, as written: names, helpers, dynamics, constraints, costs and
    // control bounds (not the scenario generator, the name or the comments).
    unsigned long long h = 14695981039346656037ull;
    auto add = [&](const std::string& s) { h = fnv1a64(s + '\x1f', h); };
    for (const auto* names : {&problem.x, &problem.u, &problem.p, &problem.q}) {
        for (const auto& n : *names)
            add(n);
        add("|");
    }
    for (const auto& e : problem.helpers)
        add(e.name + "=" + e.expr.text);
    for (const auto& e : problem.ode)
        add(e.text);
    for (const auto& e : problem.constraints)
        add(e.name + "=" + e.expr.text);
    add(problem.stageCost.text);
    add(problem.terminalCost.text);
    for (const auto* v : {&problem.uMin, &problem.uMax})
        for (double d : *v) {
            char b[32];
            std::snprintf(b, sizeof b, "%.17g", d);
            add(b);
        }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", h);
    return hex;
}

std::shared_ptr<const Model> Model::compile(const Problem& problem, const std::string& fileName)
{
    std::shared_ptr<Model> m(new Model());
    m->m_problem = problem;
    m->m_nx = problem.nx();
    m->m_nu = problem.nu();
    m->m_np = problem.np();
    m->m_nq = problem.nq();
    m->m_nc = problem.nc();

    std::vector<std::string> inputs = problem.x;
    for (const auto* names : {&problem.u, &problem.p, &problem.q})
        inputs.insert(inputs.end(), names->begin(), names->end());
    Symbolic sym(inputs);
    using Expr = Symbolic::Expr;
    const int nx = m->m_nx, nxu = m->m_nx + m->m_nu;

    Diagnostics errors;
    auto tree = [&](const ExprText& e, const std::string& field) -> std::optional<AstNode> {
        ParseResult r = parseExpression(e.text, nullptr);
        if (!r.tree)
            errors.push_back({fileName, SourcePos{e.pos.line, e.pos.column + (r.error ? r.error->offset : 0)},
                              field + ": " + (r.error ? r.error->message : std::string("parse error"))});
        return r.tree;
    };
    auto fail = [&](const ExprText& e, const std::string& field, const SymbolicError& c) {
        errors.push_back({fileName, SourcePos{e.pos.line, e.pos.column + c.offset}, field + ": " + c.what()});
    };
    auto build = [&](const ExprText& e, const std::string& field) -> Expr {
        if (auto t = tree(e, field)) {
            try {
                return sym.build(*t);
            } catch (const SymbolicError& c) {
                fail(e, field, c);
            }
        }
        return Expr{};
    };
    AstNode zero; // what a helper that failed stands for, so that its users add no errors of their own
    zero.text = "0";
    for (const auto& h : problem.helpers) {
        std::optional<AstNode> t = tree(h.expr, "let." + h.name);
        try {
            sym.define(h.name, t ? *t : zero);
        } catch (const SymbolicError& c) {
            fail(h.expr, "let." + h.name, c);
            sym.define(h.name, zero);
        }
    }

    std::vector<Expr> f, c;
    for (int i = 0; i < m->m_nx; ++i)
        f.push_back(build(problem.ode[static_cast<size_t>(i)], "ode." + problem.x[static_cast<size_t>(i)]));
    for (const auto& k : problem.constraints)
        c.push_back(build(k.expr, "constraints." + k.name));
    const Expr l = build(problem.stageCost, "cost.stage");
    const Expr psi = build(problem.terminalCost, "cost.terminal");
    if (!errors.empty())
        throw CompileError(errors);

    // Where each function comes from, for an error found while differentiating it (the graph's
    // size limit).
    std::vector<std::pair<const ExprText*, std::string>> fFrom, cFrom;
    for (int i = 0; i < nx; ++i)
        fFrom.emplace_back(&problem.ode[static_cast<size_t>(i)], "ode." + problem.x[static_cast<size_t>(i)]);
    for (const auto& k : problem.constraints)
        cFrom.emplace_back(&k.expr, "constraints." + k.name);
    std::pair<const ExprText*, std::string> where{nullptr, ""};
    try {
        // Jacobians, row-major: row = output, column = input in [first, first + count).
        auto jacobian = [&](const std::vector<Expr>& fs, int first, int count,
                            const std::vector<std::pair<const ExprText*, std::string>>& from) {
            std::vector<Expr> J;
            for (size_t i = 0; i < fs.size(); ++i) {
                where = from[std::min(i, from.size() - 1)];
                for (int v = first; v < first + count; ++v)
                    J.push_back(sym.derivative(fs[i], v));
            }
            return J;
        };
        auto concat = [](std::vector<Expr> a, const std::vector<Expr>& b) {
            a.insert(a.end(), b.begin(), b.end());
            return a;
        };
        // The non-zero entries of each function's Hessian in (x, u), both triangles, row-major:
        // found from the non-zero first derivatives, so the work follows the couplings.
        auto hessians = [&](const std::vector<Expr>& fs,
                            const std::vector<std::pair<const ExprText*, std::string>>& from,
                            std::vector<HessianEntry>& entries) {
            std::vector<Expr> out;
            for (size_t i = 0; i < fs.size(); ++i) {
                where = from[i];
                const auto first = sym.gradient(fs[i]); // a copy: gradient() may grow the graph
                for (const auto& [a, da] : first) {
                    if (a >= nxu)
                        continue;
                    const auto second = sym.gradient(da);
                    for (const auto& [b, dab] : second)
                        if (b < nxu) {
                            entries.push_back(HessianEntry{static_cast<int>(i), a, b});
                            out.push_back(dab);
                        }
                }
            }
            return out;
        };
        const std::vector<std::pair<const ExprText*, std::string>> lFrom{{&problem.stageCost, "cost.stage"}},
            psiFrom{{&problem.terminalCost, "cost.terminal"}};

        m->m_f = sym.lower(f);
        m->m_fJac = sym.lower(concat(concat(f, jacobian(f, 0, nx, fFrom)), jacobian(f, nx, m->m_nu, fFrom)));
        m->m_c = sym.lower(c);
        m->m_cJac = sym.lower(concat(concat(c, jacobian(c, 0, nx, cFrom)), jacobian(c, nx, m->m_nu, cFrom)));
        m->m_fHess = sym.lower(hessians(f, fFrom, m->m_fHessEntries));
        m->m_cHess = sym.lower(hessians(c, cFrom, m->m_cHessEntries));
        const std::vector<Expr> lgrad = jacobian({l}, 0, nxu, lFrom);
        m->m_l = sym.lower({l});
        m->m_lDer = sym.lower(concat(concat({l}, lgrad), jacobian(lgrad, 0, nxu, lFrom)));

        where = psiFrom.front();
        for (int j = nx; j < nxu; ++j)
            if (!sym.isZero(sym.derivative(psi, j)))
                throw std::runtime_error("the terminal penalty depends on a control");
        const std::vector<Expr> pgrad = jacobian({psi}, 0, nx, psiFrom);
        m->m_psi = sym.lower({psi});
        m->m_psiDer = sym.lower(concat(concat({psi}, pgrad), jacobian(pgrad, 0, nx, psiFrom)));
    } catch (const std::exception& e) {
        const SourcePos pos = where.first ? where.first->pos : SourcePos{1, 1};
        const std::string field = where.first ? where.second + ": " : std::string();
        throw CompileError({{fileName, pos, field + "compiling the model: " + e.what()}});
    }

    for (const Tape* t : {&m->m_f, &m->m_fJac, &m->m_c, &m->m_cJac, &m->m_l, &m->m_lDer, &m->m_psi, &m->m_psiDer,
                          &m->m_fHess, &m->m_cHess})
        m->m_workSize = std::max(m->m_workSize, t->workSize());
    m->m_hash = modelHash(problem);
    return m;
}

} // namespace mpct
