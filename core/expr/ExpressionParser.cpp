#include "expr/ExpressionParser.h"

#include "base/Escape.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace mpct {

const std::vector<BuiltinFunction>& builtinFunctions()
{
    static const std::vector<BuiltinFunction> functions = {
        {"sin", 1},  {"cos", 1},  {"tan", 1},   {"asin", 1}, {"acos", 1}, {"atan", 1},
        {"sinh", 1}, {"cosh", 1}, {"tanh", 1},  {"exp", 1},  {"log", 1},  {"sqrt", 1},
        {"abs", 1},  {"sign", 1}, {"atan2", 2}, {"min", 2},  {"max", 2},  {"pow", 2},
    };
    return functions;
}

const std::vector<std::string>& builtinConstants()
{
    static const std::vector<std::string> names{"pi"};
    return names;
}

bool isBuiltinConstant(const std::string& name)
{
    const auto& c = builtinConstants();
    return std::find(c.begin(), c.end(), name) != c.end();
}

bool isIdentifier(std::string_view s)
{
    if (s.empty() || s.size() > static_cast<size_t>(kMaxNameLength))
        return false;
    auto letter = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; };
    if (!letter(s[0]))
        return false;
    return std::all_of(s.begin(), s.end(),
                       [&](char c) { return letter(c) || std::isdigit(static_cast<unsigned char>(c)); });
}

std::string shortened(std::string_view s)
{
    return s.size() <= 40 ? std::string(s) : std::string(s.substr(0, 37)) + "...";
}

bool isReservedName(const std::string& name)
{
    for (const auto& f : builtinFunctions())
        if (name == f.name)
            return true;
    // Names the language keeps for itself (and the literals of the symbolic engine it used before,
    // so that no document that was refused becomes valid with another meaning).
    static const char* reserved[] = {"pi", "I", "Pi", "Euler", "Catalan", "t", "step"};
    for (const char* r : reserved)
        if (name == r)
            return true;
    return false;
}

namespace {

enum class Tok { Number, Name, Plus, Minus, Star, Slash, Caret, LParen, RParen, Comma, End, Bad };

struct Token {
    Tok kind = Tok::End;
    std::string_view text;
    double number = 0.0;
    int offset = 0;
};

std::string describe(const Token& t)
{
    if (t.kind == Tok::End)
        return "end of expression";
    if (t.kind == Tok::Bad && (static_cast<unsigned char>(t.text[0]) < 0x20 || t.text[0] == 0x7F ||
                               (static_cast<unsigned char>(t.text[0]) >= 0x80 && utf8SequenceLength(t.text) == 0))) {
        char b[40];
        std::snprintf(b, sizeof b, "(the byte 0x%02x)", static_cast<unsigned char>(t.text[0]));
        return b;
    }
    std::string quoted = "'"; // appended, not "'" + ...: GCC 12 warns about that (-Wrestrict)
    quoted += shortened(t.text);
    quoted += '\'';
    return quoted;
}

class Lexer {
public:
    explicit Lexer(std::string_view s) : m_s(s) {}

    Token next()
    {
        while (m_pos < m_s.size() && std::isspace(static_cast<unsigned char>(m_s[m_pos])))
            ++m_pos;
        Token t;
        t.offset = static_cast<int>(m_pos);
        if (m_pos >= m_s.size())
            return t;
        const char c = m_s[m_pos];
        auto single = [&](Tok k, size_t len = 1) {
            t.kind = k;
            t.text = m_s.substr(m_pos, len);
            m_pos += len;
            return t;
        };
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '.')
            return number(t);
        if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
            size_t end = m_pos;
            while (end < m_s.size() && (std::isalnum(static_cast<unsigned char>(m_s[end])) || m_s[end] == '_'))
                ++end;
            return single(Tok::Name, end - m_pos);
        }
        switch (c) {
        case '+': return single(Tok::Plus);
        case '-': return single(Tok::Minus);
        case '*':
            if (m_pos + 1 < m_s.size() && m_s[m_pos + 1] == '*')
                return single(Tok::Caret, 2);
            return single(Tok::Star);
        case '/': return single(Tok::Slash);
        case '^': return single(Tok::Caret);
        case '(': return single(Tok::LParen);
        case ')': return single(Tok::RParen);
        case ',': return single(Tok::Comma);
        default: // the whole character, not its first byte, so that the message shows it
            return single(Tok::Bad, std::max<size_t>(1, utf8SequenceLength(m_s.substr(m_pos))));
        }
    }

private:
    Token number(Token t)
    {
        size_t end = m_pos;
        auto digits = [&] {
            while (end < m_s.size() && std::isdigit(static_cast<unsigned char>(m_s[end])))
                ++end;
        };
        digits();
        if (end < m_s.size() && m_s[end] == '.') {
            ++end;
            digits();
        }
        if (end < m_s.size() && (m_s[end] == 'e' || m_s[end] == 'E')) {
            size_t save = end++;
            if (end < m_s.size() && (m_s[end] == '+' || m_s[end] == '-'))
                ++end;
            size_t before = end;
            digits();
            if (end == before)
                end = save; // "2e" is the number 2 followed by the name e
        }
        t.text = m_s.substr(m_pos, end - m_pos);
        std::string copy(t.text);
        char* stop = nullptr;
        t.number = std::strtod(copy.c_str(), &stop);
        t.kind = (stop == copy.c_str() + copy.size() && copy != ".") ? Tok::Number : Tok::Bad;
        m_pos = end;
        return t;
    }

    std::string_view m_s;
    size_t m_pos = 0;
};

struct Failure {
    ExprError error;
};

class Parser {
public:
    Parser(std::string_view s, const NameResolver& r) : m_lex(s), m_resolve(r) { advance(); }

    AstNode parseAll()
    {
        AstNode n = expression();
        if (m_tok.kind != Tok::End)
            fail("unexpected " + describe(m_tok) + " after a complete expression", m_tok);
        return n;
    }

private:
    [[noreturn]] void fail(const std::string& msg, const Token& at) { throw Failure{ExprError{msg, at.offset}}; }

    void advance()
    {
        m_tok = m_lex.next();
        if (m_tok.kind == Tok::Bad)
            fail("unexpected character " + describe(m_tok), m_tok);
        if (m_tok.kind != Tok::End && m_tok.kind != Tok::LParen && m_tok.kind != Tok::RParen &&
            m_tok.kind != Tok::Comma && ++m_nodes > kMaxNodes)
            fail("the expression has more than " + std::to_string(kMaxNodes) + " operands and operators", m_tok);
    }

    /// One level of recursion into a nested part (parentheses, a call, a sign, an exponent).
    class Nested {
    public:
        explicit Nested(Parser& p) : m_p(p)
        {
            if (++m_p.m_depth > kMaxNesting)
                m_p.fail("the expression is nested more than " + std::to_string(kMaxNesting) +
                             " levels deep (parentheses, function calls, signs and exponents)",
                         m_p.m_tok);
        }
        ~Nested() { --m_p.m_depth; }
        Nested(const Nested&) = delete;
        Nested& operator=(const Nested&) = delete;

    private:
        Parser& m_p;
    };

    /// A chain `first (op operand)*` of one precedence level as one n-ary node.
    template <class Operand>
    AstNode chain(AstNode::Kind kind, Tok plain, Tok inverse, Operand operand)
    {
        AstNode first = operand();
        if (m_tok.kind != plain && m_tok.kind != inverse)
            return first;
        AstNode n;
        n.kind = kind;
        n.offset = first.offset;
        n.args.push_back(std::move(first));
        while (m_tok.kind == plain || m_tok.kind == inverse) {
            n.ops.push_back(AstNode::Op{m_tok.kind == inverse, m_tok.offset});
            advance();
            n.args.push_back(operand());
        }
        return n;
    }

    // expression := term (('+'|'-') term)*
    AstNode expression()
    {
        return chain(AstNode::Kind::Add, Tok::Plus, Tok::Minus, [this] { return term(); });
    }

    // term := unary (('*'|'/') unary)*
    AstNode term()
    {
        return chain(AstNode::Kind::Mul, Tok::Star, Tok::Slash, [this] { return unary(); });
    }

    // unary := ('-'|'+') unary | power      (so -x^2 = -(x^2), as in mathematics)
    AstNode unary()
    {
        if (m_tok.kind == Tok::Minus || m_tok.kind == Tok::Plus) {
            const Token op = m_tok;
            advance();
            Nested level(*this);
            AstNode operand = unary();
            if (op.kind == Tok::Plus)
                return operand;
            AstNode n;
            n.kind = AstNode::Kind::Neg;
            n.offset = op.offset;
            n.args.push_back(std::move(operand));
            return n;
        }
        return power();
    }

    // power := primary ('^' unary)?      (right associative: 2^3^2 = 2^9)
    AstNode power()
    {
        AstNode base = primary();
        if (m_tok.kind == Tok::Caret) {
            const Token op = m_tok;
            advance();
            AstNode n;
            n.kind = AstNode::Kind::Pow;
            n.offset = op.offset;
            n.args.push_back(std::move(base));
            Nested level(*this);
            n.args.push_back(unary());
            return n;
        }
        return base;
    }

    AstNode primary()
    {
        const Token t = m_tok;
        switch (t.kind) {
        case Tok::Number: {
            advance();
            if (!std::isfinite(t.number))
                fail("number " + describe(t) + " is not finite", t);
            AstNode n;
            n.kind = AstNode::Kind::Number;
            n.value = t.number;
            n.text = std::string(t.text);
            n.offset = t.offset;
            return n;
        }
        case Tok::Name: {
            advance();
            std::string name(t.text);
            if (m_tok.kind == Tok::LParen)
                return call(name, t);
            for (const auto& f : builtinFunctions())
                if (name == f.name)
                    fail("function '" + name + "' needs arguments in parentheses", t);
            if (!isBuiltinConstant(name)) {
                if (name.size() > static_cast<size_t>(kMaxNameLength))
                    fail("name '" + shortened(name) + "' is too long (at most " + std::to_string(kMaxNameLength) +
                             " characters)",
                         t);
                std::string why = m_resolve ? m_resolve(name) : std::string();
                if (!why.empty())
                    fail(why, t);
            }
            AstNode n;
            n.kind = AstNode::Kind::Name;
            n.name = name;
            n.offset = t.offset;
            return n;
        }
        case Tok::LParen: {
            advance();
            Nested level(*this);
            AstNode inner = expression();
            if (m_tok.kind != Tok::RParen)
                fail("expected ')' to close '(', got " + describe(m_tok), m_tok);
            advance();
            return inner;
        }
        default: fail("expected a number, a name or '(' but got " + describe(t), t);
        }
    }

    AstNode call(const std::string& name, const Token& at)
    {
        const BuiltinFunction* fn = nullptr;
        for (const auto& f : builtinFunctions())
            if (name == f.name)
                fn = &f;
        if (!fn)
            fail("unknown function '" + shortened(name) + "'", at);
        advance(); // '('
        AstNode n;
        n.kind = AstNode::Kind::Call;
        n.name = name;
        n.offset = at.offset;
        Nested level(*this);
        if (m_tok.kind != Tok::RParen) {
            while (true) {
                n.args.push_back(expression());
                if (m_tok.kind == Tok::Comma) {
                    advance();
                    continue;
                }
                break;
            }
        }
        if (m_tok.kind != Tok::RParen)
            fail("expected ',' or ')' in the arguments of '" + name + "', got " + describe(m_tok), m_tok);
        if (static_cast<int>(n.args.size()) != fn->arity)
            fail("function '" + name + "' takes " + std::to_string(fn->arity) + " argument" +
                     (fn->arity == 1 ? "" : "s") + ", got " + std::to_string(n.args.size()),
                 at);
        advance();
        return n;
    }

    Lexer m_lex;
    const NameResolver& m_resolve;
    Token m_tok;
    int m_depth = 0;
    int m_nodes = 0;
};

} // namespace

ParseResult parseExpression(std::string_view text, const NameResolver& resolve)
{
    ParseResult r;
    try {
        Parser p(text, resolve);
        r.tree = p.parseAll();
    } catch (const Failure& f) {
        r.error = f.error;
    }
    return r;
}

void collectNames(const AstNode& node, std::vector<std::string>& out)
{
    if (node.kind == AstNode::Kind::Name)
        out.push_back(node.name);
    for (const auto& a : node.args)
        collectNames(a, out);
}

} // namespace mpct

namespace mpct {

double evaluateConstant(const AstNode& n)
{
    return evaluate(n, [](const std::string&) { return std::nan(""); });
}

double evaluate(const AstNode& n, const std::function<double(const std::string&)>& value)
{
    using K = AstNode::Kind;
    auto a = [&](size_t i) { return evaluate(n.args[i], value); };
    switch (n.kind) {
    case K::Number: return n.value;
    case K::Name: return n.name == "pi" ? M_PI : value(n.name);
    case K::Neg: return -a(0);
    case K::Add:
    case K::Mul: {
        // left to right, as written
        double acc = a(0);
        for (size_t i = 1; i < n.args.size(); ++i) {
            const double v = a(i);
            const bool inverse = n.ops[i - 1].inverse;
            acc = n.kind == K::Add ? (inverse ? acc - v : acc + v) : (inverse ? acc / v : acc * v);
        }
        return acc;
    }
    case K::Pow: return std::pow(a(0), a(1));
    case K::Call: {
        const std::string& f = n.name;
        if (f == "sin")
            return std::sin(a(0));
        if (f == "cos")
            return std::cos(a(0));
        if (f == "tan")
            return std::tan(a(0));
        if (f == "asin")
            return std::asin(a(0));
        if (f == "acos")
            return std::acos(a(0));
        if (f == "atan")
            return std::atan(a(0));
        if (f == "sinh")
            return std::sinh(a(0));
        if (f == "cosh")
            return std::cosh(a(0));
        if (f == "tanh")
            return std::tanh(a(0));
        if (f == "exp")
            return std::exp(a(0));
        if (f == "log")
            return std::log(a(0));
        if (f == "sqrt")
            return std::sqrt(a(0));
        if (f == "abs")
            return std::fabs(a(0));
        if (f == "sign")
            return a(0) > 0 ? 1.0 : (a(0) < 0 ? -1.0 : 0.0);
        if (f == "atan2")
            return std::atan2(a(0), a(1));
        if (f == "min")
            return std::min(a(0), a(1));
        if (f == "max")
            return std::max(a(0), a(1));
        if (f == "pow")
            return std::pow(a(0), a(1));
        return std::nan("");
    }
    }
    return std::nan("");
}

} // namespace mpct
