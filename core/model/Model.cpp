#include "model/Model.h"

#include "expr/ExpressionParser.h"
#include "expr/GinacBridge.h"

#include <algorithm>

using namespace GiNaC;

namespace mpct {

namespace {
std::string joinMessages(const Diagnostics& d)
{
    std::string s;
    for (const auto& e : d)
        s.append(s.empty() ? "" : "\n").append(e.str());
    return s;
}
} // namespace

CompileError::CompileError(Diagnostics d) : std::runtime_error(joinMessages(d)), diagnostics(std::move(d)) {}

std::shared_ptr<const Model> Model::compile(const Problem& problem, const std::string& fileName)
{
    std::lock_guard<std::mutex> lock(ginac::ginacMutex());

    std::shared_ptr<Model> m(new Model());
    m->m_problem = problem;
    m->m_nx = problem.nx();
    m->m_nu = problem.nu();
    m->m_np = problem.np();
    m->m_nq = problem.nq();
    m->m_nc = problem.nc();

    std::vector<ex> in;
    ginac::NameMap names;
    auto addSymbols = [&](const std::vector<std::string>& v) {
        for (const auto& n : v) {
            realsymbol s(n);
            in.push_back(s);
            names[n] = s;
        }
    };
    addSymbols(problem.x);
    addSymbols(problem.u);
    addSymbols(problem.p);
    addSymbols(problem.q);
    const std::vector<ex> xs(in.begin(), in.begin() + m->m_nx);
    const std::vector<ex> us(in.begin() + m->m_nx, in.begin() + m->m_nx + m->m_nu);

    Diagnostics errors;
    auto build = [&](const ExprText& e, const std::string& field) -> ex {
        ParseResult r = parseExpression(e.text, nullptr);
        try {
            if (!r.tree)
                throw ginac::ConversionError(r.error ? r.error->message : "parse error", r.error ? r.error->offset : 0);
            return ginac::toGinac(*r.tree, names);
        } catch (const ginac::ConversionError& c) {
            errors.push_back({fileName, SourcePos{e.pos.line, e.pos.column + c.offset}, field + ": " + c.what()});
            return ex(0);
        }
    };
    for (const auto& h : problem.helpers)
        names[h.name] = build(h.expr, "let." + h.name);

    std::vector<ex> f, c;
    for (int i = 0; i < m->m_nx; ++i)
        f.push_back(build(problem.ode[static_cast<size_t>(i)], "ode." + problem.x[static_cast<size_t>(i)]));
    for (const auto& k : problem.constraints)
        c.push_back(build(k.expr, "constraints." + k.name));
    const ex l = build(problem.stageCost, "cost.stage");
    const ex psi = build(problem.terminalCost, "cost.terminal");
    if (!errors.empty())
        throw CompileError(errors);

    try {
        // Jacobians, row-major: row = output, column = variable.
        auto jacobian = [&](const std::vector<ex>& fs, const std::vector<ex>& vars) {
            std::vector<ex> J;
            for (const ex& fi : fs)
                for (const ex& v : vars)
                    J.push_back(fi.diff(ex_to<symbol>(v)));
            return J;
        };
        auto concat = [](std::vector<ex> a, const std::vector<ex>& b) {
            a.insert(a.end(), b.begin(), b.end());
            return a;
        };

        m->m_f = ginac::lower(f, in);
        m->m_fJac = ginac::lower(concat(concat(f, jacobian(f, xs)), jacobian(f, us)), in);
        m->m_c = ginac::lower(c, in);
        m->m_cJac = ginac::lower(concat(concat(c, jacobian(c, xs)), jacobian(c, us)), in);

        std::vector<ex> xu = xs;
        xu.insert(xu.end(), us.begin(), us.end());
        auto hessians = [&](const std::vector<ex>& fs) {
            std::vector<ex> out;
            for (const ex& fi : fs)
                for (const ex& a : xu) {
                    const ex da = fi.diff(ex_to<symbol>(a));
                    for (const ex& b : xu)
                        out.push_back(da.diff(ex_to<symbol>(b)));
                }
            return out;
        };
        m->m_fHess = ginac::lower(hessians(f), in);
        m->m_cHess = ginac::lower(hessians(c), in);
        std::vector<ex> lgrad = jacobian({l}, xu);
        std::vector<ex> lDer = concat({l}, lgrad);
        lDer = concat(lDer, jacobian(lgrad, xu));
        m->m_l = ginac::lower({l}, in);
        m->m_lDer = ginac::lower(lDer, in);

        for (const ex& uS : us)
            if (!psi.diff(ex_to<symbol>(uS)).is_zero())
                throw std::runtime_error("the terminal penalty depends on a control");
        std::vector<ex> pgrad = jacobian({psi}, xs);
        m->m_psi = ginac::lower({psi}, in);
        m->m_psiDer = ginac::lower(concat(concat({psi}, pgrad), jacobian(pgrad, xs)), in);
    } catch (const std::exception& e) {
        throw CompileError({{fileName, SourcePos{1, 1}, std::string("compiling the model: ") + e.what()}});
    }

    for (const Tape* t : {&m->m_f, &m->m_fJac, &m->m_c, &m->m_cJac, &m->m_l, &m->m_lDer, &m->m_psi, &m->m_psiDer,
                          &m->m_fHess, &m->m_cHess})
        m->m_workSize = std::max(m->m_workSize, t->workSize());
    return m;
}

} // namespace mpct
