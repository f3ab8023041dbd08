#include "expr/GinacBridge.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

using namespace GiNaC;

namespace mpct::ginac {

std::mutex& ginacMutex()
{
    static std::mutex m;
    return m;
}

// ---- functions GiNaC lacks, with real-valued derivatives --------------------------------------

static ex rabs_eval(const ex& x)
{
    if (is_exactly_a<numeric>(x))
        return abs(ex_to<numeric>(x));
    return rabs(x).hold();
}
static ex rabs_deriv(const ex& x, unsigned) { return rsign(x); }

static ex rsign_eval(const ex& x)
{
    if (is_exactly_a<numeric>(x))
        return numeric(csgn(ex_to<numeric>(x)));
    return rsign(x).hold();
}
static ex zero_deriv(const ex&, unsigned) { return 0; }

static ex rstep_eval(const ex& x)
{
    if (is_exactly_a<numeric>(x)) {
        const numeric& n = ex_to<numeric>(x);
        return n.is_zero() ? ex(numeric(1, 2)) : ex(n.is_positive() ? 1 : 0);
    }
    return rstep(x).hold();
}

static ex rmin_eval(const ex& a, const ex& b)
{
    if (is_exactly_a<numeric>(a) && is_exactly_a<numeric>(b))
        return ex_to<numeric>(a) < ex_to<numeric>(b) ? a : b;
    return rmin(a, b).hold();
}
static ex rmin_deriv(const ex& a, const ex& b, unsigned p) { return p == 0 ? ex(rstep(b - a)) : ex(rstep(a - b)); }
static ex rmax_eval(const ex& a, const ex& b)
{
    if (is_exactly_a<numeric>(a) && is_exactly_a<numeric>(b))
        return ex_to<numeric>(a) < ex_to<numeric>(b) ? b : a;
    return rmax(a, b).hold();
}
static ex rmax_deriv(const ex& a, const ex& b, unsigned p) { return p == 0 ? ex(rstep(a - b)) : ex(rstep(b - a)); }

static ex rabs_evalf(const ex& x) { return rabs_eval(x.evalf()); }
static ex rsign_evalf(const ex& x) { return rsign_eval(x.evalf()); }
static ex rstep_evalf(const ex& x) { return rstep_eval(x.evalf()); }
static ex rmin_evalf(const ex& a, const ex& b) { return rmin_eval(a.evalf(), b.evalf()); }
static ex rmax_evalf(const ex& a, const ex& b) { return rmax_eval(a.evalf(), b.evalf()); }

REGISTER_FUNCTION(rabs, eval_func(rabs_eval).evalf_func(rabs_evalf).derivative_func(rabs_deriv))
REGISTER_FUNCTION(rsign, eval_func(rsign_eval).evalf_func(rsign_evalf).derivative_func(zero_deriv))
REGISTER_FUNCTION(rstep, eval_func(rstep_eval).evalf_func(rstep_evalf).derivative_func(zero_deriv))
REGISTER_FUNCTION(rmin, eval_func(rmin_eval).evalf_func(rmin_evalf).derivative_func(rmin_deriv))
REGISTER_FUNCTION(rmax, eval_func(rmax_eval).evalf_func(rmax_evalf).derivative_func(rmax_deriv))

// ---- AST -> GiNaC -----------------------------------------------------------------------------

/// The literal as an exact rational ("0.3" -> 3/10, "1e-3" -> 1/1000). GiNaC would otherwise
/// keep 0.3 as a CLN float and combine such coefficients in an order that follows its
/// address-seeded hashes, giving last-bit differences between runs; exact arithmetic makes
/// the compiled result independent of that order.
static ex numberToEx(const AstNode& n)
{
    const std::string& t = n.text;
    std::string digits;
    long exponent = 0;
    bool inFraction = false, ok = !t.empty();
    size_t i = 0;
    for (; i < t.size() && ok; ++i) {
        const char c = t[i];
        if (c >= '0' && c <= '9') {
            digits += c;
            if (inFraction)
                --exponent;
        } else if (c == '.' && !inFraction) {
            inFraction = true;
        } else if (c == 'e' || c == 'E') {
            try {
                exponent += std::stol(t.substr(i + 1));
            } catch (const std::exception&) {
                ok = false;
            }
            break;
        } else {
            ok = false;
        }
    }
    if (!ok || digits.empty() || std::labs(exponent) > 400)
        return numeric(n.value); // not a plain decimal literal: keep the double
    while (digits.size() > 1 && digits[0] == '0')
        digits.erase(0, 1);
    const numeric mantissa(digits.c_str());
    const numeric scale = GiNaC::pow(numeric(10), numeric(exponent));
    return mantissa * scale;
}

ex toGinac(const AstNode& n, const NameMap& names)
{
    using K = AstNode::Kind;
    auto arg = [&](size_t i) { return toGinac(n.args[i], names); };
    try {
        switch (n.kind) {
        case K::Number: return numberToEx(n);
        case K::Name: {
            if (n.name == "pi")
                return Pi;
            auto it = names.find(n.name);
            if (it == names.end())
                throw ConversionError("unknown name '" + n.name + "'", n.offset);
            return it->second;
        }
        case K::Neg: return -arg(0);
        case K::Add: {
            // One sum of all the terms: the same canonical GiNaC sum as adding them one by one,
            // in time linear rather than quadratic in the number of terms.
            exvector terms;
            terms.reserve(n.args.size());
            for (size_t i = 0; i < n.args.size(); ++i)
                terms.push_back(i > 0 && n.ops[i - 1].inverse ? -arg(i) : arg(i));
            return add(terms);
        }
        case K::Mul: {
            exvector factors;
            factors.reserve(n.args.size());
            for (size_t i = 0; i < n.args.size(); ++i)
                factors.push_back(i > 0 && n.ops[i - 1].inverse ? pow(arg(i), -1) : arg(i));
            try {
                return mul(factors);
            } catch (const std::exception&) {
                // Undefined for constant operands (a division by zero): find which operator, by
                // multiplying one factor after the other as written.
                ex acc = factors[0];
                for (size_t i = 1; i < factors.size(); ++i) {
                    try {
                        acc = n.ops[i - 1].inverse ? acc / arg(i) : acc * arg(i);
                    } catch (const std::exception& e) {
                        throw ConversionError(std::string("undefined value: ") + e.what(), n.ops[i - 1].offset);
                    }
                }
                throw;
            }
        }
        case K::Pow: return pow(arg(0), arg(1));
        case K::Call: {
            const std::string& f = n.name;
            if (f == "sin")
                return sin(arg(0));
            if (f == "cos")
                return cos(arg(0));
            if (f == "tan")
                return tan(arg(0));
            if (f == "asin")
                return asin(arg(0));
            if (f == "acos")
                return acos(arg(0));
            if (f == "atan")
                return atan(arg(0));
            if (f == "sinh")
                return sinh(arg(0));
            if (f == "cosh")
                return cosh(arg(0));
            if (f == "tanh")
                return tanh(arg(0));
            if (f == "exp")
                return exp(arg(0));
            if (f == "log")
                return log(arg(0));
            if (f == "sqrt")
                return sqrt(arg(0));
            if (f == "abs")
                return rabs(arg(0));
            if (f == "sign")
                return rsign(arg(0));
            if (f == "atan2")
                return atan2(arg(0), arg(1));
            if (f == "min")
                return rmin(arg(0), arg(1));
            if (f == "max")
                return rmax(arg(0), arg(1));
            if (f == "pow")
                return pow(arg(0), arg(1));
            throw ConversionError("unknown function '" + f + "'", n.offset);
        }
        }
    } catch (const ConversionError&) {
        throw;
    } catch (const std::exception& e) {
        // GiNaC evaluates constant sub-expressions eagerly: 1/0, log(0), ... fail here.
        throw ConversionError(std::string("undefined value: ") + e.what(), n.offset);
    }
    throw ConversionError("unsupported expression", n.offset);
}

// ---- lowering ---------------------------------------------------------------------------------

namespace {

class Lowerer {
public:
    explicit Lowerer(const std::vector<ex>& inputs) : m_numInputs(static_cast<int>(inputs.size()))
    {
        for (size_t i = 0; i < inputs.size(); ++i)
            m_symbols.emplace(inputs[i], static_cast<int>(i));
    }

    /// A hash of the expression's structure built from names and values only. GiNaC orders the
    /// operands of sums and products by hashes seeded from addresses, so its order changes from
    /// one process to the next (ASLR); sorting by this hash makes the emitted instruction order,
    /// and hence every floating-point result, the same in every run.
    std::uint64_t structure(const ex& e)
    {
        auto it = m_hash.find(e);
        if (it != m_hash.end())
            return it->second;
        auto text = [&](const std::string& s) {
            std::uint64_t h = 0xCBF29CE484222325ull;
            for (unsigned char c : s)
                h = (h ^ c) * 0x100000001B3ull;
            return h;
        };
        std::uint64_t h;
        if (is_a<symbol>(e)) {
            h = mix(1, text(ex_to<symbol>(e).get_name()));
        } else if (is_a<numeric>(e) || is_a<GiNaC::constant>(e)) {
            const double v = toDouble(e);
            std::uint64_t bits;
            std::memcpy(&bits, &v, sizeof bits);
            h = mix(2, bits);
        } else if (is_a<add>(e)) {
            // GiNaC may write the same sum with either overall sign ((y - r)^2 in one run,
            // (r - y)^2 in the next); both give bit-identical results, so the hash must not
            // tell them apart or the order of the enclosing sum would change.
            h = std::min(sumHash(e), sumHash(-e));
        } else if (is_a<mul>(e)) {
            // Likewise the sign of a product's coefficient (sin(-x) may come back as -sin(x)).
            std::vector<std::uint64_t> parts;
            for (size_t i = 0; i < e.nops(); ++i) {
                const ex f = e.op(i);
                parts.push_back(is_a<numeric>(f) ? structure(abs(ex_to<numeric>(f))) : structure(f));
            }
            std::sort(parts.begin(), parts.end()); // commutative: order-free
            h = 4;
            for (auto p : parts)
                h = mix(h, p);
        } else {
            h = is_a<power>(e) ? 5 : mix(6, is_a<function>(e) ? text(ex_to<function>(e).get_name()) : 0);
            for (size_t i = 0; i < e.nops(); ++i)
                h = mix(h, structure(e.op(i)));
        }
        m_hash.emplace(e, h);
        return h;
    }

    /// Order-free hash of a sum's terms.
    std::uint64_t sumHash(const ex& e)
    {
        std::vector<std::uint64_t> parts;
        for (size_t i = 0; i < e.nops(); ++i)
            parts.push_back(structure(e.op(i)));
        std::sort(parts.begin(), parts.end());
        std::uint64_t h = 3;
        for (auto p : parts)
            h = mix(h, p);
        return h;
    }

    static std::uint64_t mix(std::uint64_t h, std::uint64_t v)
    {
        h ^= v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
        return h * 0x100000001B3ull;
    }

    /// Operands of a sum or product in a process-independent order.
    std::vector<ex> sortedOps(const ex& e)
    {
        std::vector<ex> ops;
        for (size_t i = 0; i < e.nops(); ++i)
            ops.push_back(e.op(i));
        std::stable_sort(ops.begin(), ops.end(), [&](const ex& a, const ex& b) { return structure(a) < structure(b); });
        return ops;
    }

    int node(const ex& e)
    {
        auto it = m_memo.find(e);
        if (it != m_memo.end())
            return it->second;
        int r = build(e);
        m_memo.emplace(e, r);
        return r;
    }

    Tape finish(const std::vector<int>& outputs)
    {
        // Registers: inputs, constants, temporaries. Temporaries were numbered from 0 during
        // building; constants got negative ids -1, -2, ...; remap both now.
        const int nc = static_cast<int>(m_constants.size());
        auto map = [&](int id) {
            if (id >= kTemp)
                return m_numInputs + nc + (id - kTemp);
            if (id < 0)
                return m_numInputs + (-id - 1);
            return id;
        };
        std::vector<Instruction> code = m_code;
        for (auto& I : code) {
            I.dst = map(I.dst);
            I.a = map(I.a);
            I.b = map(I.b);
        }
        std::vector<std::int32_t> outs;
        for (int o : outputs)
            outs.push_back(map(o));
        return Tape(m_numInputs, m_constants, std::move(code), std::move(outs),
                    m_numInputs + nc + static_cast<int>(m_code.size()));
    }

private:
    static constexpr int kTemp = 1 << 28;

    int constant(double v)
    {
        auto it = m_constIndex.find(v);
        if (it != m_constIndex.end())
            return it->second;
        m_constants.push_back(v);
        int id = -static_cast<int>(m_constants.size());
        m_constIndex.emplace(v, id);
        return id;
    }

    int emit(Op op, int a, int b = 0, int n = 0)
    {
        // Instruction-level CSE catches equal operations GiNaC did not see as equal ex's.
        const auto key = std::make_tuple(static_cast<int>(op), a, b, n);
        auto it = m_instrIndex.find(key);
        if (it != m_instrIndex.end())
            return it->second;
        int dst = kTemp + static_cast<int>(m_code.size());
        m_code.push_back(Instruction{op, dst, a, b, n});
        m_instrIndex.emplace(key, dst);
        return dst;
    }

    double toDouble(const ex& e)
    {
        ex v = e.evalf();
        if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real())
            throw std::runtime_error("non-real constant in expression");
        return ex_to<numeric>(v).to_double();
    }

    int build(const ex& e)
    {
        if (is_a<symbol>(e)) {
            auto it = m_symbols.find(e);
            if (it == m_symbols.end())
                throw std::runtime_error("expression uses a symbol that is not an input of this function");
            return it->second;
        }
        if (is_a<numeric>(e) || is_a<GiNaC::constant>(e))
            return constant(toDouble(e));
        if (is_a<add>(e)) {
            int acc = 0;
            bool first = true;
            for (const ex& t : sortedOps(e)) {
                // a + (-1)*b  ->  a - b
                if (!first && is_a<mul>(t)) {
                    const ex& c = t.op(t.nops() - 1);
                    if (is_a<numeric>(c) && ex_to<numeric>(c).is_equal(-1)) {
                        acc = emit(Op::Sub, acc, node(-t));
                        continue;
                    }
                }
                int r = node(t);
                acc = first ? r : emit(Op::Add, acc, r);
                first = false;
            }
            return acc;
        }
        if (is_a<mul>(e)) {
            int acc = 0;
            bool first = true;
            bool negate = false;
            for (const ex& f : sortedOps(e)) {
                if (is_a<numeric>(f) && ex_to<numeric>(f).is_equal(-1)) {
                    negate = !negate;
                    continue;
                }
                // x * y^(-1)  ->  x / y
                if (!first && is_a<power>(f) && is_a<numeric>(f.op(1)) && ex_to<numeric>(f.op(1)).is_equal(-1)) {
                    acc = emit(Op::Div, acc, node(f.op(0)));
                    continue;
                }
                int r = node(f);
                acc = first ? r : emit(Op::Mul, acc, r);
                first = false;
            }
            if (first)
                acc = constant(1.0);
            return negate ? emit(Op::Neg, acc) : acc;
        }
        if (is_a<power>(e)) {
            const ex base = e.op(0), expo = e.op(1);
            if (is_a<numeric>(expo)) {
                const numeric& q = ex_to<numeric>(expo);
                if (q.is_integer() && abs(q) <= 64) {
                    int n = q.to_int();
                    if (n == -1)
                        return emit(Op::Div, constant(1.0), node(base));
                    return emit(Op::Powi, node(base), 0, n);
                }
                if (q.is_equal(numeric(1, 2)))
                    return emit(Op::Sqrt, node(base));
                if (q.is_equal(numeric(-1, 2)))
                    return emit(Op::Div, constant(1.0), emit(Op::Sqrt, node(base)));
            }
            return emit(Op::Pow, node(base), node(expo));
        }
        if (is_a<function>(e)) {
            const std::string name = ex_to<function>(e).get_name();
            static const std::pair<const char*, Op> unary[] = {
                {"sin", Op::Sin},   {"cos", Op::Cos},   {"tan", Op::Tan},    {"asin", Op::Asin},  {"acos", Op::Acos},
                {"atan", Op::Atan}, {"sinh", Op::Sinh}, {"cosh", Op::Cosh},  {"tanh", Op::Tanh},  {"exp", Op::Exp},
                {"log", Op::Log},   {"rabs", Op::Abs},  {"rsign", Op::Sign}, {"rstep", Op::Step},
            };
            for (const auto& [n, op] : unary)
                if (name == n)
                    return emit(op, node(e.op(0)));
            if (name == "atan2")
                return emit(Op::Atan2, node(e.op(0)), node(e.op(1)));
            if (name == "rmin")
                return emit(Op::Min, node(e.op(0)), node(e.op(1)));
            if (name == "rmax")
                return emit(Op::Max, node(e.op(0)), node(e.op(1)));
            throw std::runtime_error("cannot lower function '" + name + "'");
        }
        throw std::runtime_error(std::string("cannot lower expression of class ") + ex_to<basic>(e).class_name());
    }

    int m_numInputs;
    std::map<ex, int, ex_is_less> m_symbols;
    std::unordered_map<ex, int, std::hash<ex>, ex_is_equal> m_memo;
    std::unordered_map<ex, std::uint64_t, std::hash<ex>, ex_is_equal> m_hash;
    std::vector<double> m_constants;
    std::map<double, int> m_constIndex;
    std::vector<Instruction> m_code;
    std::map<std::tuple<int, int, int, int>, int> m_instrIndex;
};

} // namespace

Tape lower(const std::vector<ex>& outputs, const std::vector<ex>& inputs)
{
    Lowerer L(inputs);
    std::vector<int> regs;
    regs.reserve(outputs.size());
    for (const ex& e : outputs)
        regs.push_back(L.node(e));
    return L.finish(regs);
}

double evaluate(const ex& e, const std::vector<ex>& inputs, const std::vector<double>& values)
{
    exmap m;
    for (size_t i = 0; i < inputs.size(); ++i)
        m[inputs[i]] = numeric(values[i]);
    ex v = e.subs(m).evalf();
    if (!is_a<numeric>(v))
        throw std::runtime_error("evaluate: result is not numeric");
    return ex_to<numeric>(v).to_double();
}

} // namespace mpct::ginac
