#include "model/Model.h"

#include "base/Machine.h"
#include "expr/ExpressionParser.h"
#include "expr/Symbolic.h"

#include <algorithm>
#include <cstdio>
#include <optional>

namespace mpct {

CompileError::CompileError(Diagnostics d) : std::runtime_error(joinDiagnostics(d)), diagnostics(std::move(d)) {}

namespace {

using Expr = Symbolic::Expr;

/// Where a function comes from in the document, for an error found while differentiating it.
using Origin = std::pair<const ExprText*, std::string>;

/// The functions of the OCP as expressions of the inputs (helpers defined), with every error of
/// the document at its position.
struct ModelFunctions {
    std::vector<Expr> f, c;
    Expr l, psi;
    std::vector<Origin> fFrom, cFrom, lFrom, psiFrom;
};

ModelFunctions buildFunctions(const Problem& problem, const std::string& fileName, Symbolic& sym)
{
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

    ModelFunctions m;
    for (size_t i = 0; i < problem.x.size(); ++i) {
        m.fFrom.emplace_back(&problem.ode[i], "ode." + problem.x[i]);
        m.f.push_back(build(problem.ode[i], m.fFrom.back().second));
    }
    const size_t fromDocument = problem.constraints.size() - static_cast<size_t>(problem.boundConstraints());
    for (const auto& k : problem.constraints) {
        const bool bound = static_cast<size_t>(&k - problem.constraints.data()) >= fromDocument;
        m.cFrom.emplace_back(&k.expr, (bound ? "states." : "constraints.") + k.name);
        m.c.push_back(build(k.expr, m.cFrom.back().second));
    }
    m.lFrom = {{&problem.stageCost, "cost.stage"}};
    m.psiFrom = {{&problem.terminalCost, "cost.terminal"}};
    m.l = build(problem.stageCost, "cost.stage");
    m.psi = build(problem.terminalCost, "cost.terminal");
    if (!errors.empty())
        throw CompileError(errors);
    return m;
}

/// Derivatives of the model's functions, remembering which function it is working on so that
/// an error (the graph's size limit) names it.
class Derivatives {
public:
    Derivatives(Symbolic& sym, int nxu) : m_sym(sym), m_nxu(nxu) {}

    /// Row-major: row = output, column = input in [first, first + count).
    std::vector<Expr> jacobian(const std::vector<Expr>& fs, int first, int count, const std::vector<Origin>& from)
    {
        std::vector<Expr> J;
        for (size_t i = 0; i < fs.size(); ++i) {
            where = from[std::min(i, from.size() - 1)];
            for (int v = first; v < first + count; ++v)
                J.push_back(m_sym.derivative(fs[i], v));
        }
        return J;
    }

    /// The non-zero entries of each function's Hessian in (x, u), both triangles, row-major:
    /// found from the non-zero first derivatives, so the work follows the couplings.
    std::vector<Expr> hessians(const std::vector<Expr>& fs, const std::vector<Origin>& from,
                               std::vector<HessianEntry>& entries)
    {
        std::vector<Expr> out;
        for (size_t i = 0; i < fs.size(); ++i) {
            where = from[i];
            const auto first = m_sym.gradient(fs[i]); // a copy: gradient() may grow the graph
            for (const auto& [a, da] : first) {
                if (a >= m_nxu)
                    continue;
                const auto second = m_sym.gradient(da);
                for (const auto& [b, dab] : second)
                    if (b < m_nxu) {
                        entries.push_back(HessianEntry{static_cast<int>(i), a, b});
                        out.push_back(dab);
                    }
            }
        }
        return out;
    }

    Origin where{nullptr, ""};

private:
    Symbolic& m_sym;
    const int m_nxu;
};

std::vector<Expr> concat(std::vector<Expr> a, const std::vector<Expr>& b)
{
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

} // namespace

std::shared_ptr<const Model> Model::compile(const Problem& problem, const std::string& fileName)
{
    std::shared_ptr<Model> m(new Model());
    m->m_problem = problem;
    m->m_nx = problem.nx();
    m->m_nu = problem.nu();
    m->m_np = problem.np() + problem.nd(); // the parameter block: p, then d
    m->m_nq = problem.nq();
    m->m_nc = problem.nc();

    std::vector<std::string> inputs = problem.x;
    for (const auto* names : {&problem.u, &problem.p, &problem.d, &problem.q})
        inputs.insert(inputs.end(), names->begin(), names->end());
    Symbolic sym(inputs);
    const ModelFunctions fn = buildFunctions(problem, fileName, sym);
    const int nx = m->m_nx, nu = m->m_nu, nxu = nx + nu;
    Derivatives d(sym, nxu);
    try {
        m->m_f = sym.lower(fn.f);
        m->m_fJac =
            sym.lower(concat(concat(fn.f, d.jacobian(fn.f, 0, nx, fn.fFrom)), d.jacobian(fn.f, nx, nu, fn.fFrom)));
        m->m_c = sym.lower(fn.c);
        m->m_cJac =
            sym.lower(concat(concat(fn.c, d.jacobian(fn.c, 0, nx, fn.cFrom)), d.jacobian(fn.c, nx, nu, fn.cFrom)));
        m->m_fHess = sym.lower(d.hessians(fn.f, fn.fFrom, m->m_fHessEntries));
        m->m_cHess = sym.lower(d.hessians(fn.c, fn.cFrom, m->m_cHessEntries));
        const std::vector<Expr> lgrad = d.jacobian({fn.l}, 0, nxu, fn.lFrom);
        m->m_l = sym.lower({fn.l});
        m->m_lDer = sym.lower(concat(concat({fn.l}, lgrad), d.jacobian(lgrad, 0, nxu, fn.lFrom)));

        d.where = fn.psiFrom.front();
        for (int j = nx; j < nxu; ++j)
            if (!sym.isZero(sym.derivative(fn.psi, j)))
                throw std::runtime_error("the terminal penalty depends on a control");
        const std::vector<Expr> pgrad = d.jacobian({fn.psi}, 0, nx, fn.psiFrom);
        m->m_psi = sym.lower({fn.psi});
        m->m_psiDer = sym.lower(concat(concat({fn.psi}, pgrad), d.jacobian(pgrad, 0, nx, fn.psiFrom)));
    } catch (const std::exception& e) {
        const SourcePos pos = d.where.first ? d.where.first->pos : SourcePos{1, 1};
        const std::string field = d.where.first ? d.where.second + ": " : std::string();
        throw CompileError({{fileName, pos, field + "compiling the model: " + e.what()}});
    }

    for (const Tape* t : {&m->m_f, &m->m_fJac, &m->m_c, &m->m_cJac, &m->m_l, &m->m_lDer, &m->m_psi, &m->m_psiDer,
                          &m->m_fHess, &m->m_cHess})
        m->m_workSize = std::max(m->m_workSize, t->workSize());
    m->m_hash = modelHash(problem);
    return m;
}

} // namespace mpct
