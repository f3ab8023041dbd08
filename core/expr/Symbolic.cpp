#include "expr/Symbolic.h"

#include "expr/GinacBridge.h"

namespace mpct {

using GiNaC::ex;

struct Symbolic::Impl {
    // Declared first: taken before any GiNaC object exists, released after the last is gone.
    std::unique_lock<std::mutex> lock{ginac::ginacMutex()};
    std::vector<ex> inputs;
    ginac::NameMap names;
    std::vector<ex> exprs;

    Expr add(ex e)
    {
        exprs.push_back(std::move(e));
        return Expr{static_cast<int>(exprs.size()) - 1};
    }
    const ex& at(Expr e) const { return exprs.at(static_cast<size_t>(e.id)); }
    ex convert(const AstNode& tree) const
    {
        try {
            return ginac::toGinac(tree, names);
        } catch (const ginac::ConversionError& c) {
            throw SymbolicError(c.what(), c.offset);
        }
    }
};

Symbolic::Symbolic(const std::vector<std::string>& inputs) : m_impl(std::make_unique<Impl>())
{
    for (const std::string& n : inputs) {
        GiNaC::realsymbol s(n);
        m_impl->inputs.push_back(s);
        m_impl->names[n] = s;
    }
}

Symbolic::~Symbolic() = default;

void Symbolic::define(const std::string& name, const AstNode& tree) { m_impl->names[name] = m_impl->convert(tree); }

Symbolic::Expr Symbolic::build(const AstNode& tree) { return m_impl->add(m_impl->convert(tree)); }

Symbolic::Expr Symbolic::derivative(Expr e, int input)
{
    return m_impl->add(m_impl->at(e).diff(GiNaC::ex_to<GiNaC::symbol>(m_impl->inputs.at(static_cast<size_t>(input)))));
}

bool Symbolic::isZero(Expr e) const { return m_impl->at(e).is_zero(); }

Tape Symbolic::lower(const std::vector<Expr>& outputs) const
{
    std::vector<ex> out;
    out.reserve(outputs.size());
    for (Expr e : outputs)
        out.push_back(m_impl->at(e));
    return ginac::lower(out, m_impl->inputs);
}

double Symbolic::evaluate(Expr e, const std::vector<double>& values) const
{
    return ginac::evaluate(m_impl->at(e), m_impl->inputs, values);
}

} // namespace mpct
