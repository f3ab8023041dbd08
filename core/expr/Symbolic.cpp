#include "expr/Symbolic.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <optional>
#include <unordered_map>

namespace mpct {

namespace {

enum class Kind : std::uint8_t { Input, Const, Apply };

/// One node: an input (n = its index), a constant, or an operation on earlier nodes a and b (b = -1
/// for a unary one; Powi's exponent in n). Operands always have smaller numbers than the node.
struct Node {
    Kind kind;
    Op op;
    int a, b, n;
    double value;
};

struct Key {
    Kind kind;
    Op op;
    int a, b, n;
    std::uint64_t bits;
    bool operator==(const Key&) const = default;
};
struct KeyHash {
    size_t operator()(const Key& k) const
    {
        std::uint64_t h = 0xCBF29CE484222325ull;
        for (std::uint64_t v : {static_cast<std::uint64_t>(k.kind), static_cast<std::uint64_t>(k.op),
                                static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.a)),
                                static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.b)),
                                static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.n)), k.bits})
            h = (h ^ v) * 0x100000001B3ull;
        return static_cast<size_t>(h ^ (h >> 29));
    }
};

bool binary(Op op)
{
    switch (op) {
    case Op::Add:
    case Op::Sub:
    case Op::Mul:
    case Op::Div:
    case Op::Pow:
    case Op::Atan2:
    case Op::Min:
    case Op::Max: return true;
    default: return false;
    }
}
bool commutative(Op op) { return op == Op::Add || op == Op::Mul || op == Op::Min || op == Op::Max; }

/// A constant operation whose value is not finite: where it is depends on the caller.
struct NotFinite {
    double value;
};

constexpr int kMaxPowi = 64; ///< integer powers up to this are Powi (square-and-multiply), as the tape runs them

} // namespace

struct Symbolic::Impl {
    std::vector<Node> nodes;
    std::unordered_map<Key, int, KeyHash> index;
    std::map<std::string, int> names; // inputs and helpers
    int numInputs = 0;
    int maxNodes = kMaxNodes;
    std::unordered_map<int, std::vector<std::pair<int, Expr>>> gradients; // by node
    int zero = -1, one = -1;

    // ---- making nodes ----------------------------------------------------------------------
    int insert(const Node& n)
    {
        std::uint64_t bits = 0;
        std::memcpy(&bits, &n.value, sizeof bits);
        const Key k{n.kind, n.op, n.a, n.b, n.n, bits};
        const auto it = index.find(k);
        if (it != index.end())
            return it->second;
        if (static_cast<int>(nodes.size()) >= maxNodes)
            throw SymbolicError("the model is too large: more than " + std::to_string(maxNodes) +
                                    " operations with its derivatives (a chain of helpers that each use the one "
                                    "before several times grows like that)",
                                0);
        nodes.push_back(n);
        const int id = static_cast<int>(nodes.size()) - 1;
        index.emplace(k, id);
        return id;
    }
    int constant(double v)
    {
        if (!std::isfinite(v))
            throw NotFinite{v};
        return insert(Node{Kind::Const, Op::Add, -1, -1, 0, v == 0.0 ? 0.0 : v}); // one zero, not two
    }
    int input(int i) { return insert(Node{Kind::Input, Op::Add, -1, -1, i, 0.0}); }
    bool isConst(int id) const { return nodes[static_cast<size_t>(id)].kind == Kind::Const; }
    bool isConst(int id, double v) const { return isConst(id) && nodes[static_cast<size_t>(id)].value == v; }
    double value(int id) const { return nodes[static_cast<size_t>(id)].value; }
    bool is(int id, Op op) const
    {
        const Node& n = nodes[static_cast<size_t>(id)];
        return n.kind == Kind::Apply && n.op == op;
    }
    int operandA(int id) const { return nodes[static_cast<size_t>(id)].a; }
    int operandB(int id) const { return nodes[static_cast<size_t>(id)].b; }

    /// op(a, b) (b = -1: unary), simplified. Throws NotFinite for a constant result that is not finite.
    int apply(Op op, int a, int b = -1, int n = 0)
    {
        if (isConst(a) && (b < 0 || isConst(b)))
            return constant(applyOp(op, value(a), b < 0 ? 0.0 : value(b), n));
        if (const std::optional<int> s = simplify(op, a, b, n))
            return *s;
        // Commutative operands in one order: a constant first (the rules above look for it
        // there), otherwise by node number.
        if (commutative(op) && (isConst(b) != isConst(a) ? isConst(b) : a > b))
            std::swap(a, b);
        return insert(Node{Kind::Apply, op, a, b, n, 0.0});
    }
    int add(int a, int b) { return apply(Op::Add, a, b); }
    int sub(int a, int b) { return apply(Op::Sub, a, b); }
    int mul(int a, int b) { return apply(Op::Mul, a, b); }
    int div(int a, int b) { return apply(Op::Div, a, b); }
    int neg(int a) { return apply(Op::Neg, a); }
    int powi(int a, int n) { return apply(Op::Powi, a, -1, n); }
    int c(double v) { return constant(v); }

    std::optional<int> simplify(Op op, int a, int b, int n)
    {
        switch (op) {
        case Op::Add:
            if (isConst(a, 0.0))
                return b;
            if (isConst(b, 0.0))
                return a;
            if (a == b) {
                const int two = c(2.0);
                return mul(two, a);
            }
            if (is(b, Op::Neg))
                return sub(a, operandA(b));
            if (is(a, Op::Neg))
                return sub(b, operandA(a));
            break;
        case Op::Sub:
            if (isConst(b, 0.0))
                return a;
            if (isConst(a, 0.0))
                return neg(b);
            if (a == b)
                return zero;
            if (is(b, Op::Neg))
                return add(a, operandA(b));
            break;
        case Op::Mul:
            if (isConst(a, 0.0) || isConst(b, 0.0))
                return zero;
            if (isConst(a, 1.0))
                return b;
            if (isConst(b, 1.0))
                return a;
            if (isConst(a, -1.0))
                return neg(b);
            if (isConst(b, -1.0))
                return neg(a);
            if (a == b)
                return powi(a, 2);
            if (isConst(b))
                std::swap(a, b); // the constant first
            if (isConst(a) && is(b, Op::Mul) && isConst(operandA(b))) {
                const int x = operandB(b);
                return mul(c(value(a) * value(operandA(b))), x); // c1 (c2 x) = (c1 c2) x
            }
            if (isConst(a) && is(b, Op::Neg)) {
                const int x = operandA(b);
                return mul(c(-value(a)), x);
            }
            if (is(a, Op::Neg))
                return neg(mul(operandA(a), b));
            if (is(b, Op::Neg))
                return neg(mul(a, operandA(b)));
            break;
        case Op::Div:
            if (isConst(b, 0.0))
                throw NotFinite{INFINITY}; // x / 0
            if (isConst(b, 1.0))
                return a;
            if (isConst(a, 0.0))
                return zero;
            if (a == b)
                return one;
            break;
        case Op::Neg:
            if (is(a, Op::Neg))
                return operandA(a);
            if (is(a, Op::Sub))
                return sub(operandB(a), operandA(a));
            break;
        case Op::Powi:
            if (n == 0)
                return one;
            if (n == 1)
                return a;
            if (is(a, Op::Powi)) {
                const long m = static_cast<long>(nodes[static_cast<size_t>(a)].n) * n;
                if (std::labs(m) <= kMaxPowi)
                    return powi(operandA(a), static_cast<int>(m));
            }
            break;
        case Op::Pow:
            if (isConst(b)) {
                const double e = value(b);
                if (e == std::floor(e) && std::fabs(e) <= kMaxPowi)
                    return e == -1 ? div(one, a) : powi(a, static_cast<int>(e));
                if (e == 0.5)
                    return apply(Op::Sqrt, a);
                if (e == -0.5)
                    return div(one, apply(Op::Sqrt, a));
            }
            break;
        case Op::Min:
        case Op::Max:
            if (a == b)
                return a;
            break;
        default: break;
        }
        return std::nullopt;
    }

    // ---- from the AST ------------------------------------------------------------------------
    /// Runs `make`, turning a constant that is not finite into an error at `offset`.
    template <class F>
    int at(int offset, F&& make)
    {
        try {
            return make();
        } catch (const NotFinite& e) {
            const std::string v = std::isnan(e.value) ? "nan (undefined)" : e.value > 0 ? "inf" : "-inf";
            throw SymbolicError("this constant evaluates to " + v + ": a model's constants must be finite", offset);
        }
    }

    int convert(const AstNode& n)
    {
        using K = AstNode::Kind;
        switch (n.kind) {
        case K::Number: return at(n.offset, [&] { return c(n.value); });
        case K::Name: {
            if (n.name == "pi")
                return c(M_PI);
            const auto it = names.find(n.name);
            if (it == names.end())
                throw SymbolicError("unknown name '" + n.name + "'", n.offset);
            return it->second;
        }
        case K::Neg: {
            const int a = convert(n.args[0]);
            return at(n.offset, [&] { return neg(a); });
        }
        case K::Add:
        case K::Mul: {
            int acc = convert(n.args[0]);
            for (size_t i = 1; i < n.args.size(); ++i) {
                const int r = convert(n.args[i]);
                const bool inverse = n.ops[i - 1].inverse;
                const Op op = n.kind == K::Add ? (inverse ? Op::Sub : Op::Add) : (inverse ? Op::Div : Op::Mul);
                acc = at(n.ops[i - 1].offset, [&] { return apply(op, acc, r); });
            }
            return acc;
        }
        case K::Pow: {
            const int a = convert(n.args[0]), b = convert(n.args[1]);
            return at(n.offset, [&] { return apply(Op::Pow, a, b); });
        }
        case K::Call: {
            std::vector<int> args;
            for (const AstNode& a : n.args)
                args.push_back(convert(a));
            return at(n.offset, [&] { return call(n.name, args, n.offset); });
        }
        }
        throw SymbolicError("unsupported expression", n.offset);
    }

    int call(const std::string& f, const std::vector<int>& x, int offset)
    {
        static const std::pair<const char*, Op> unary[] = {
            {"sin", Op::Sin},   {"cos", Op::Cos},   {"tan", Op::Tan},   {"asin", Op::Asin}, {"acos", Op::Acos},
            {"atan", Op::Atan}, {"sinh", Op::Sinh}, {"cosh", Op::Cosh}, {"tanh", Op::Tanh}, {"exp", Op::Exp},
            {"log", Op::Log},   {"sqrt", Op::Sqrt}, {"abs", Op::Abs},   {"sign", Op::Sign},
        };
        for (const auto& [name, op] : unary)
            if (f == name)
                return apply(op, x.at(0));
        static const std::pair<const char*, Op> pair[] = {
            {"atan2", Op::Atan2}, {"min", Op::Min}, {"max", Op::Max}, {"pow", Op::Pow}};
        for (const auto& [name, op] : pair)
            if (f == name)
                return apply(op, x.at(0), x.at(1));
        throw SymbolicError("unknown function '" + f + "'", offset);
    }

    // ---- derivatives -----------------------------------------------------------------------
    // Each statement below makes at most one new node before the next: C++ leaves the order of
    // a call's arguments open, and node numbers (so the sums of adjoints) must not depend on the
    // compiler.
    int square(int x) { return powi(x, 2); }
    int oneMinusSquare(int x)
    {
        const int sq = square(x);
        return sub(one, sq);
    }
    int onePlusSquare(int x)
    {
        const int sq = square(x);
        return add(one, sq);
    }

    /// d node / d (its operand `which`: 0 for a, 1 for b), as a node.
    int partial(int id, int which)
    {
        const Node n = nodes[static_cast<size_t>(id)];
        const int a = n.a, b = n.b;
        switch (n.op) {
        case Op::Add: return one;
        case Op::Sub: return which == 0 ? one : c(-1.0);
        case Op::Mul: return which == 0 ? b : a;
        case Op::Div: return which == 0 ? div(one, b) : neg(div(id, b));
        case Op::Neg: return c(-1.0);
        case Op::Powi: {
            const int lower = powi(a, n.n - 1);
            const int k = c(n.n);
            return mul(k, lower);
        }
        case Op::Pow: {
            if (which == 1)
                return mul(id, apply(Op::Log, a));
            const int e = sub(b, one);
            return mul(b, apply(Op::Pow, a, e));
        }
        case Op::Sqrt: return div(c(0.5), id);
        case Op::Sin: return apply(Op::Cos, a);
        case Op::Cos: return neg(apply(Op::Sin, a));
        case Op::Tan: return onePlusSquare(id);
        case Op::Asin: return div(one, apply(Op::Sqrt, oneMinusSquare(a)));
        case Op::Acos: return neg(div(one, apply(Op::Sqrt, oneMinusSquare(a))));
        case Op::Atan: return div(one, onePlusSquare(a));
        case Op::Sinh: return apply(Op::Cosh, a);
        case Op::Cosh: return apply(Op::Sinh, a);
        case Op::Tanh: return oneMinusSquare(id);
        case Op::Exp: return id;
        case Op::Log: return div(one, a);
        case Op::Abs: return apply(Op::Sign, a);
        case Op::Sign:
        case Op::Step: return zero;
        case Op::Atan2: { // atan2(y, x): d/dy = x / (x^2 + y^2), d/dx = -y / (x^2 + y^2)
            const int y2 = square(a);
            const int x2 = square(b);
            const int r2 = add(x2, y2);
            return which == 0 ? div(b, r2) : neg(div(a, r2));
        }
        case Op::Min: return which == 0 ? apply(Op::Step, sub(b, a)) : apply(Op::Step, sub(a, b));
        case Op::Max: return which == 0 ? apply(Op::Step, sub(a, b)) : apply(Op::Step, sub(b, a));
        case Op::SinCos: break;
        }
        throw std::logic_error("Symbolic: no derivative for this operation");
    }

    /// Reverse accumulation over the nodes `root` depends on, in decreasing node order (each
    /// node's users come before it), then the adjoints of the inputs.
    const std::vector<std::pair<int, Expr>>& gradient(int root)
    {
        if (const auto it = gradients.find(root); it != gradients.end())
            return it->second;
        std::vector<int> cone;
        {
            std::vector<char> seen(nodes.size(), 0);
            std::vector<int> stack{root};
            seen[static_cast<size_t>(root)] = 1;
            while (!stack.empty()) {
                const int id = stack.back();
                stack.pop_back();
                cone.push_back(id);
                const Node& n = nodes[static_cast<size_t>(id)];
                if (n.kind != Kind::Apply)
                    continue;
                for (int o : {n.a, n.b})
                    if (o >= 0 && !seen[static_cast<size_t>(o)]) {
                        seen[static_cast<size_t>(o)] = 1;
                        stack.push_back(o);
                    }
            }
        }
        std::sort(cone.begin(), cone.end(), std::greater<int>());
        std::unordered_map<int, int> adjoint{{root, one}};
        std::vector<std::pair<int, Expr>> out;
        for (const int id : cone) {
            const auto it = adjoint.find(id);
            if (it == adjoint.end())
                continue;
            const int adj = it->second;
            const Node n = nodes[static_cast<size_t>(id)];
            if (n.kind == Kind::Input) {
                if (!isConst(adj, 0.0))
                    out.emplace_back(n.n, Expr{adj});
                continue;
            }
            if (n.kind == Kind::Const)
                continue;
            const int operands[2] = {n.a, binary(n.op) ? n.b : -1};
            for (int w = 0; w < 2; ++w) {
                const int o = operands[w];
                if (o < 0 || isConst(o))
                    continue;
                const int contribution = mul(adj, partial(id, w));
                const auto prev = adjoint.find(o);
                if (prev == adjoint.end())
                    adjoint.emplace(o, contribution);
                else
                    prev->second = add(prev->second, contribution);
            }
        }
        std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
        return gradients.emplace(root, std::move(out)).first->second;
    }
};

Symbolic::Symbolic(const std::vector<std::string>& inputs, int maxNodes) : m_impl(std::make_unique<Impl>())
{
    m_impl->numInputs = static_cast<int>(inputs.size());
    m_impl->maxNodes = maxNodes;
    for (size_t i = 0; i < inputs.size(); ++i)
        m_impl->names[inputs[i]] = m_impl->input(static_cast<int>(i));
    m_impl->zero = m_impl->c(0.0);
    m_impl->one = m_impl->c(1.0);
}

Symbolic::~Symbolic() = default;

void Symbolic::define(const std::string& name, const AstNode& tree) { m_impl->names[name] = m_impl->convert(tree); }

Symbolic::Expr Symbolic::build(const AstNode& tree) { return Expr{m_impl->convert(tree)}; }

const std::vector<std::pair<int, Symbolic::Expr>>& Symbolic::gradient(Expr e)
{
    try {
        return m_impl->gradient(e.id);
    } catch (const NotFinite&) {
        // Constants of the document are finite; their products in a derivative may not be.
        throw SymbolicError("a derivative has a constant factor beyond the double range", 0);
    }
}

Symbolic::Expr Symbolic::derivative(Expr e, int input)
{
    const auto& g = gradient(e);
    const auto it = std::lower_bound(g.begin(), g.end(), input, [](const auto& p, int i) { return p.first < i; });
    return it != g.end() && it->first == input ? it->second : Expr{m_impl->zero};
}

bool Symbolic::isZero(Expr e) const { return m_impl->isConst(e.id, 0.0); }

int Symbolic::size() const { return static_cast<int>(m_impl->nodes.size()); }

Tape Symbolic::lower(const std::vector<Expr>& outputs) const
{
    const auto& nodes = m_impl->nodes;
    const int numInputs = m_impl->numInputs;
    // The nodes the outputs need, emitted in node order (operands first): the order of
    // construction, the same in every run.
    std::vector<char> needed(nodes.size(), 0);
    std::vector<int> stack;
    for (Expr e : outputs)
        if (!needed[static_cast<size_t>(e.id)]) {
            needed[static_cast<size_t>(e.id)] = 1;
            stack.push_back(e.id);
        }
    while (!stack.empty()) {
        const Node& n = nodes[static_cast<size_t>(stack.back())];
        stack.pop_back();
        if (n.kind != Kind::Apply)
            continue;
        for (int o : {n.a, n.b})
            if (o >= 0 && !needed[static_cast<size_t>(o)]) {
                needed[static_cast<size_t>(o)] = 1;
                stack.push_back(o);
            }
    }
    std::vector<double> constants;
    std::vector<int> reg(nodes.size(), -1);
    int numConstants = 0;
    for (size_t i = 0; i < nodes.size(); ++i)
        if (needed[i] && nodes[i].kind == Kind::Const)
            ++numConstants;
    std::vector<Instruction> code;
    for (size_t i = 0; i < nodes.size(); ++i) {
        if (!needed[i])
            continue;
        const Node& n = nodes[i];
        switch (n.kind) {
        case Kind::Input: reg[i] = n.n; break;
        case Kind::Const:
            reg[i] = numInputs + static_cast<int>(constants.size());
            constants.push_back(n.value);
            break;
        case Kind::Apply: {
            const int dst = numInputs + numConstants + static_cast<int>(code.size());
            const int a = reg[static_cast<size_t>(n.a)];
            const int b = n.b >= 0 ? reg[static_cast<size_t>(n.b)] : a; // unary: a valid register, unread
            code.push_back(Instruction{n.op, dst, a, b, n.n});
            reg[i] = dst;
            break;
        }
        }
    }
    std::vector<std::int32_t> outs;
    outs.reserve(outputs.size());
    for (Expr e : outputs)
        outs.push_back(reg[static_cast<size_t>(e.id)]);
    const int registers = numInputs + numConstants + static_cast<int>(code.size());
    return Tape(numInputs, std::move(constants), std::move(code), std::move(outs), registers);
}

double Symbolic::evaluate(Expr e, const std::vector<double>& values) const
{
    const auto& nodes = m_impl->nodes;
    std::vector<double> v(static_cast<size_t>(e.id) + 1, 0.0);
    for (size_t i = 0; i <= static_cast<size_t>(e.id); ++i) {
        const Node& n = nodes[i];
        v[i] = n.kind == Kind::Input ? values.at(static_cast<size_t>(n.n))
               : n.kind == Kind::Const
                   ? n.value
                   : applyOp(n.op, v[static_cast<size_t>(n.a)], n.b >= 0 ? v[static_cast<size_t>(n.b)] : 0.0, n.n);
    }
    return v[static_cast<size_t>(e.id)];
}

} // namespace mpct
