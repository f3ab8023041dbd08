// Reading a problem document: TOML syntax through toml11, then every field checked here, with
// each error placed at its line and column. toml11 is heavy to compile; it is included only in
// this file and ProblemWriter.cpp does not need it.
#include "problem/ProblemReader.h"

#include "problem/TomlBounds.h"

#include "base/Files.h"

#include "expr/ExpressionParser.h"

#include <toml.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace mpct {

namespace {

enum Group : unsigned { GX = 1, GU = 2, GP = 4, GQ = 8, GD = 16 };

const char* groupWord(unsigned g)
{
    switch (g) {
    case GX: return "a state (x)";
    case GU: return "a control (u)";
    case GP: return "a model parameter (p)";
    case GQ: return "a task parameter (q)";
    case GD: return "a disturbance (d)";
    }
    return "a name";
}

/// Why a name that isIdentifier refuses is not one.
std::string nameRule(const std::string& name)
{
    if (name.size() > static_cast<size_t>(kMaxNameLength))
        return " (" + std::to_string(name.size()) + " characters; at most " + std::to_string(kMaxNameLength) + ")";
    return " (letters, digits and _, not starting with a digit)";
}

/// A distribution written as `name(arguments)`, with spaces around: the name (letters and _) and
/// the argument text between the first '(' and the last ')', with their offsets in the text.
struct CallText {
    std::string name;
    int nameOffset = 0;
    std::string args;
    int argsOffset = 0;
};

std::optional<CallText> matchCall(const std::string& t)
{
    auto space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
    size_t i = 0;
    while (i < t.size() && space(t[i]))
        ++i;
    const size_t nameBegin = i;
    while (i < t.size() && (std::isalpha(static_cast<unsigned char>(t[i])) || t[i] == '_'))
        ++i;
    if (i == nameBegin)
        return std::nullopt;
    CallText c{t.substr(nameBegin, i - nameBegin), static_cast<int>(nameBegin), {}, 0};
    while (i < t.size() && space(t[i]))
        ++i;
    if (i >= t.size() || t[i] != '(')
        return std::nullopt;
    const size_t argsBegin = i + 1;
    size_t end = t.size();
    while (end > argsBegin && space(t[end - 1]))
        --end;
    if (end <= argsBegin || t[end - 1] != ')')
        return std::nullopt;
    c.args = t.substr(argsBegin, end - 1 - argsBegin);
    if (c.args.find('\n') != std::string::npos)
        return std::nullopt; // one line, as before
    c.argsOffset = static_cast<int>(argsBegin);
    return c;
}

class Reader {
public:
    Reader(const std::string& text, const std::string& file) : m_text(text), m_file(file)
    {
        m_lineStarts.push_back(0);
        for (size_t i = 0; i < text.size(); ++i)
            if (text[i] == '\n')
                m_lineStarts.push_back(i + 1);
    }

    ReadResult run()
    {
        ReadResult r;
        toml::value root;
        if (m_text.size() > kMaxDocumentBytes) {
            error(SourcePos{1, 1}, "document: " + std::to_string(m_text.size()) +
                                       " bytes; a problem document is at most 16 MiB (" +
                                       std::to_string(kMaxDocumentBytes) + " bytes)");
            r.errors = m_errors;
            return r;
        }
        if (const size_t bad = invalidUtf8Offset(m_text); bad != std::string::npos) {
            error(posAt(bad), "document: invalid UTF-8 (a TOML document is UTF-8 text)");
            r.errors = m_errors;
            return r;
        }
        if (const auto beyond = tomlBeyondBounds(m_text)) {
            error(posAt(beyond->first), beyond->second);
            r.errors = m_errors;
            return r;
        }
        try {
            std::istringstream is(m_text);
            root = toml::parse(is, m_file);
        } catch (const toml::exception& e) {
            error(SourcePos{static_cast<int>(e.location().line()), static_cast<int>(e.location().column())},
                  "TOML syntax: " + firstLine(e.what()));
            r.errors = m_errors;
            return r;
        } catch (const std::exception& e) {
            error(SourcePos{1, 1}, std::string("TOML syntax: ") + e.what());
            r.errors = m_errors;
            return r;
        }
        if (!root.is_table()) {
            error(SourcePos{1, 1}, "document: expected a TOML table");
            r.errors = m_errors;
            return r;
        }
        Problem p;
        readDocument(root, p);
        r.errors = m_errors;
        if (m_errors.empty())
            r.problem = std::move(p);
        return r;
    }

private:
    // ---- diagnostics ------------------------------------------------------------------------
    void error(SourcePos pos, const std::string& msg) { m_errors.push_back({m_file, pos, msg}); }

    /// Where `v` starts in the text, as a byte offset (-1 if toml11 does not say). Read from
    /// toml11's region directly: its location() counts the newlines from the start of the
    /// document at every call, which made reading a long document quadratic.
    static long offsetOf(const toml::value& v)
    {
        const auto* r = dynamic_cast<const toml::detail::region*>(toml::detail::get_region(v));
        return r ? static_cast<long>(std::distance(r->begin(), r->first())) : -1;
    }

    SourcePos posAt(size_t offset) const
    {
        const auto it = std::upper_bound(m_lineStarts.begin(), m_lineStarts.end(), offset);
        const size_t line = static_cast<size_t>(it - m_lineStarts.begin());
        return SourcePos{static_cast<int>(line), static_cast<int>(offset - m_lineStarts[line - 1] + 1)};
    }

    SourcePos posOf(const toml::value& v) const
    {
        const long o = offsetOf(v);
        if (o >= 0)
            return posAt(static_cast<size_t>(o));
        const auto loc = v.location();
        return SourcePos{static_cast<int>(loc.line()), static_cast<int>(loc.column())};
    }

    static std::string firstLine(const std::string& what)
    {
        std::string s = what.substr(0, what.find('\n'));
        for (const char* prefix : {"[error] ", "[error]"})
            if (s.rfind(prefix, 0) == 0)
                s = s.substr(std::string(prefix).size());
        // toml11 prefixes the name of its internal function: "toml::parse_xxx: message"
        auto colon = s.find(": ");
        if (s.rfind("toml::", 0) == 0 && colon != std::string::npos)
            s = s.substr(colon + 2);
        return s;
    }

    /// Where the first character of a string value's content is.
    SourcePos contentPos(const toml::value& v) const
    {
        SourcePos pos = posOf(v);
        const long o = offsetOf(v);
        if (o < 0)
            return pos;
        const size_t c = static_cast<size_t>(o);
        if (m_text.compare(c, 3, "\"\"\"") == 0 || m_text.compare(c, 3, "'''") == 0)
            pos.column += 3;
        else if (c < m_text.size() && (m_text[c] == '"' || m_text[c] == '\''))
            pos.column += 1;
        return pos;
    }

    // ---- typed accessors --------------------------------------------------------------------
    /// Entries of a table in document order (toml11 stores them unordered).
    std::vector<std::pair<std::string, const toml::value*>> ordered(const toml::value& t) const
    {
        std::vector<std::pair<std::string, const toml::value*>> out;
        for (const auto& [k, v] : t.as_table())
            out.emplace_back(k, &v);
        std::vector<std::pair<long, size_t>> at; // (offset, index): each offset read once
        for (size_t i = 0; i < out.size(); ++i)
            at.emplace_back(offsetOf(*out[i].second), i);
        std::sort(at.begin(), at.end());
        std::vector<std::pair<std::string, const toml::value*>> sorted;
        for (const auto& [offset, i] : at)
            sorted.push_back(std::move(out[i]));
        out = std::move(sorted);
        return out;
    }

    const toml::value* find(const toml::value& table, const std::string& key)
    {
        const auto& t = table.as_table();
        auto it = t.find(key);
        return it == t.end() ? nullptr : &it->second;
    }

    void checkKeys(const toml::value& table, const std::string& where, const std::set<std::string>& allowed)
    {
        for (const auto& [k, v] : ordered(table)) {
            if (!allowed.count(k)) {
                std::string list;
                for (const auto& a : allowed)
                    list += (list.empty() ? "" : ", ") + a;
                error(posOf(*v),
                      (where.empty() ? "" : where + ".") + k + ": unknown key (expected one of " + list + ")");
            }
        }
    }

    std::optional<double> number(const toml::value& v, const std::string& field)
    {
        double d;
        if (v.is_integer()) {
            // toml11 clamps an integer that does not fit to the int64 range; TOML says it is an
            // error. A clamped value is told apart by its literal.
            const std::int64_t i = v.as_integer();
            if ((i == std::numeric_limits<std::int64_t>::max() || i == std::numeric_limits<std::int64_t>::min()) &&
                !fitsInt64(literalOf(v))) {
                error(posOf(v), field + ": the integer " + shortened(literalOf(v)) +
                                    " does not fit in 64 bits (write it as a float, e.g. 1e26)");
                return std::nullopt;
            }
            d = static_cast<double>(i);
        } else if (v.is_floating()) {
            d = v.as_floating();
        } else {
            error(posOf(v), field + ": expected a number");
            return std::nullopt;
        }
        if (!std::isfinite(d)) {
            error(posOf(v), field + ": number must be finite, got " + std::to_string(d));
            return std::nullopt;
        }
        return d;
    }

    /// The value's text as written in the document.
    std::string literalOf(const toml::value& v) const
    {
        const auto* r = dynamic_cast<const toml::detail::region*>(toml::detail::get_region(v));
        const long o = offsetOf(v);
        return r && o >= 0 ? m_text.substr(static_cast<size_t>(o), r->size()) : std::string();
    }

    /// True if the TOML integer literal `t` (sign, _ separators, 0x/0o/0b) fits in int64.
    static bool fitsInt64(const std::string& t)
    {
        std::string digits;
        int base = 10;
        size_t i = 0;
        const bool negative = !t.empty() && t[0] == '-';
        if (!t.empty() && (t[0] == '-' || t[0] == '+'))
            i = 1;
        if (t.size() > i + 1 && t[i] == '0' && (t[i + 1] == 'x' || t[i + 1] == 'o' || t[i + 1] == 'b')) {
            base = t[i + 1] == 'x' ? 16 : t[i + 1] == 'o' ? 8 : 2;
            i += 2;
        }
        for (; i < t.size(); ++i)
            if (t[i] != '_')
                digits += t[i];
        if (negative)
            digits.insert(digits.begin(), '-');
        std::int64_t out = 0;
        const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), out, base);
        return r.ec == std::errc() && r.ptr == digits.data() + digits.size();
    }

    std::optional<std::vector<double>> numbers(const toml::value& v, const std::string& field, size_t expected,
                                               const std::string& what)
    {
        if (!v.is_array()) {
            error(posOf(v), field + ": expected an array of " + std::to_string(expected) + " numbers");
            return std::nullopt;
        }
        const auto& a = v.as_array();
        if (a.size() != expected) {
            error(posOf(v), field + ": expected " + std::to_string(expected) + " numbers (one per " + what + "), got " +
                                std::to_string(a.size()));
            return std::nullopt;
        }
        std::vector<double> out;
        bool ok = true;
        for (size_t i = 0; i < a.size(); ++i) {
            auto d = number(a[i], field + "[" + std::to_string(i + 1) + "]");
            ok = ok && d.has_value();
            out.push_back(d.value_or(0.0));
        }
        if (!ok)
            return std::nullopt;
        return out;
    }

    std::optional<ExprText> exprText(const toml::value& v, const std::string& field)
    {
        if (v.is_string())
            return ExprText{v.as_string().str, contentPos(v)};
        if (v.is_integer() || v.is_floating()) {
            auto d = number(v, field);
            if (!d)
                return std::nullopt;
            std::ostringstream os;
            os.precision(17);
            os << *d;
            return ExprText{os.str(), posOf(v)};
        }
        error(posOf(v), field + ": expected an expression in quotes");
        return std::nullopt;
    }

    // ---- names ------------------------------------------------------------------------------
    void readNames(const toml::value& vars, const std::string& key, unsigned group, std::vector<std::string>& out,
                   bool required)
    {
        const toml::value* v = find(vars, key);
        if (!v) {
            if (required)
                error(posOf(vars),
                      "variables." + key + ": missing (list the names of " + groupWord(group) + " components)");
            return;
        }
        if (!v->is_array()) {
            error(posOf(*v), "variables." + key + ": expected an array of names");
            return;
        }
        for (const auto& e : v->as_array()) {
            if (!e.is_string()) {
                error(posOf(e), "variables." + key + ": expected a name in quotes");
                continue;
            }
            const std::string name = e.as_string().str;
            if (!isIdentifier(name)) {
                error(contentPos(e),
                      "variables." + key + ": '" + shortened(name) + "' is not a valid name" + nameRule(name));
                continue;
            }
            if (!declare(name, group, contentPos(e), "variables." + key))
                continue;
            out.push_back(name);
        }
        if (required && out.empty() && v->as_array().empty())
            error(posOf(*v), "variables." + key + ": needs at least one name");
    }

    bool declare(const std::string& name, unsigned group, SourcePos pos, const std::string& field)
    {
        if (isReservedName(name)) {
            error(pos, field + ": '" + name + "' is reserved (a function or constant of the expression language)");
            return false;
        }
        auto it = m_declared.find(name);
        if (it != m_declared.end()) {
            error(pos, field + ": duplicate name '" + name + "' (already declared at line " +
                           std::to_string(it->second.pos.line) + ")");
            return false;
        }
        m_declared[name] = Declared{group, pos, group};
        return true;
    }

    // ---- expressions ------------------------------------------------------------------------
    /// For an unknown name that looks like a control move (u_prev, du_F, F_prev): where moves are.
    std::string moveHint(const std::string& name) const
    {
        const bool control = std::any_of(m_declared.begin(), m_declared.end(), [&](const auto& d) {
            return d.second.group == GU && (name == "du_" + d.first || name == d.first + "_prev");
        });
        if (!control && name != "u_prev" && name != "du")
            return {};
        return " (an expression sees u, not its moves: penalise and limit the moves du = u - u_prev under "
               "[moves] with weight and rate_max)";
    }

    /// Parses `e` in a context that allows the groups in `allowed`; reports at the token.
    void checkExpr(const ExprText& e, const std::string& field, unsigned allowed, const std::string& contextWord,
                   unsigned* usedGroups = nullptr, int helperLimitLine = -1)
    {
        unsigned used = 0;
        auto resolve = [&](const std::string& name) -> std::string {
            auto it = m_declared.find(name);
            if (it == m_declared.end())
                return "unknown name '" + name + "'" + moveHint(name);
            const Declared& d = it->second;
            if (d.isHelper && helperLimitLine >= 0 && (d.pos.line > helperLimitLine))
                return "helper '" + name + "' is defined later (line " + std::to_string(d.pos.line) +
                       "); a helper may use only helpers defined above it";
            if (d.isHelper && !d.valid && helperLimitLine < 0)
                return {}; // already reported where the helper is defined
            const unsigned bad = d.deps & ~allowed;
            if (bad) {
                unsigned g = bad & (~bad + 1);
                const std::string why = contextWord.empty() && g == GD
                                            ? "a disturbance enters the ODE only (the controller does not know it)"
                                            : contextWord;
                return std::string(d.isHelper ? "helper '" + name + "' depends on " : "'" + name + "' is ") +
                       groupWord(g) + "; " + why;
            }
            used |= d.deps;
            return {};
        };
        ParseResult r = parseExpression(e.text, resolve);
        if (r.error) {
            SourcePos pos = e.pos;
            // Offsets inside multi-line strings: advance line by line.
            for (int i = 0; i < r.error->offset && i < static_cast<int>(e.text.size()); ++i) {
                if (e.text[static_cast<size_t>(i)] == '\n') {
                    ++pos.line;
                    pos.column = 1;
                } else {
                    ++pos.column;
                }
            }
            error(pos, field + ": " + r.error->message);
        }
        if (usedGroups)
            *usedGroups = used;
    }

    // ---- the document ----------------------------------------------------------------------
    void readDocument(const toml::value& root, Problem& p)
    {
        checkKeys(root, "",
                  {"name", "description", "time_unit", "tau", "variables", "controls", "let", "ode", "constraints",
                   "cost", "scenario", "setpoints", "settle", "states", "moves"});
        if (auto v = find(root, "name")) {
            if (v->is_string())
                p.name = v->as_string().str;
            else
                error(posOf(*v), "name: expected a string");
        }
        if (auto v = find(root, "description")) {
            if (v->is_string())
                p.description = v->as_string().str;
            else
                error(posOf(*v), "description: expected a string");
        }
        if (auto v = find(root, "time_unit")) {
            const std::string unit = v->is_string() ? v->as_string().str : std::string();
            if (unit == "s")
                p.timeUnit = TimeUnit::Seconds;
            else if (unit == "min")
                p.timeUnit = TimeUnit::Minutes;
            else if (unit == "h")
                p.timeUnit = TimeUnit::Hours;
            else
                error(posOf(*v), "time_unit: expected \"s\", \"min\" or \"h\" (the unit of tau, of the rates of the "
                                 "ode and of every time of the document)");
        }
        const std::string unit = p.unitSuffix();
        m_unit = unit;
        if (auto v = find(root, "tau")) {
            if (auto d = number(*v, "tau")) {
                if (!(*d >= kMinTau && *d <= kMaxTau))
                    error(posOf(*v), "tau: the sampling period must be in [" + fmt(kMinTau) + ", " + fmt(kMaxTau) +
                                         "]" + unit + ", got " + fmt(*d));
                p.tau = *d;
            }
        } else {
            error(SourcePos{1, 1}, "tau: missing (the basic sampling period, in the document's time_unit: seconds "
                                   "unless it says otherwise)");
        }

        const toml::value* vars = table(root, "variables", true);
        if (vars) {
            checkKeys(*vars, "variables", {"x", "u", "p", "q", "d"});
            readNames(*vars, "x", GX, p.x, true);
            readNames(*vars, "u", GU, p.u, true);
            readNames(*vars, "p", GP, p.p, false);
            readNames(*vars, "q", GQ, p.q, false);
            readNames(*vars, "d", GD, p.d, false);
        }
        readControls(root, p);
        readMoves(root, p);
        readHelpers(root, p);
        readOde(root, p);
        readConstraints(root, p);
        readStateBounds(root, p);
        readCost(root, p);
        readScenario(root, p);
        readSetpoints(root, p);
        readSettle(root, p);
    }

    // [settle]: what the long-run certificate calls settled (method.md §5).
    void readSettle(const toml::value& root, Problem& p)
    {
        const toml::value* t = table(root, "settle", false);
        if (!t)
            return;
        checkKeys(*t, "settle", {"tolerance", "dwell", "T_max", "rest"});
        SettleSpec& s = p.settle;
        auto positive = [&](const char* key, double hi, const std::string& range) -> std::optional<double> {
            const toml::value* v = find(*t, key);
            if (!v)
                return std::nullopt;
            const auto d = number(*v, std::string("settle.") + key);
            if (d && !(*d > 0 && *d <= hi)) {
                error(posOf(*v), std::string("settle.") + key + ": must be in " + range + ", got " + fmt(*d));
                return std::nullopt;
            }
            return d;
        };
        const double tMaxHi = kSettleStepsMax * p.tau;
        const std::string unit = p.unitSuffix();
        s.tMax = positive("T_max", tMaxHi,
                          "(0, " + fmt(tMaxHi) + "]" + unit + " (at most " + fmt(kSettleStepsMax) + " tau)");
        if (s.tMax && *s.tMax < p.tau) { // a loop could not run one plant step: every study would refuse it
            error(posOf(*find(*t, "T_max")),
                  "settle.T_max: must be at least one tau (" + fmt(p.tau) + unit + "), got " + fmt(*s.tMax));
            s.tMax.reset();
        }
        s.dwell = positive("dwell", s.tMax.value_or(tMaxHi), "(0, T_max]" + unit);
        if (const auto r = positive("rest", 1.0, "(0, 1]"))
            s.rest = *r;
        if (const toml::value* tol = find(*t, "tolerance")) {
            if (!tol->is_table()) {
                error(posOf(*tol), "settle.tolerance: expected a table of states, e.g. { y = 0.05 }");
                return;
            }
            for (const auto& entry : ordered(*tol)) {
                const std::string& name = entry.first; // not a structured binding: clang 14 cannot capture one
                const toml::value* v = entry.second;
                const std::string field = "settle.tolerance." + name;
                if (std::find(p.x.begin(), p.x.end(), name) == p.x.end()) {
                    error(posOf(*v), field + ": '" + name + "' is not a state");
                    continue;
                }
                const bool target = std::any_of(p.setpoints.begin(), p.setpoints.end(),
                                                [&](const NamedExpr& sp) { return sp.name == name; });
                if (!target) {
                    error(posOf(*v), field + ": '" + name +
                                         "' has no set-point (declare it under [setpoints]: the band is around it)");
                    continue;
                }
                const auto d = number(*v, field);
                if (d && !(*d > 0)) {
                    error(posOf(*v), field + ": a tolerance must be > 0, got " + fmt(*d));
                    continue;
                }
                const size_t i = static_cast<size_t>(std::find(p.x.begin(), p.x.end(), name) - p.x.begin());
                if (d && i < p.noise.size() && *d < noiseReach(p.noise[i])) {
                    error(posOf(*v), field + ": the band (" + fmt(*d) +
                                         ") is narrower than the measurement noise of '" + name + "' (" +
                                         p.noise[i].text + ", which reaches " + fmt(noiseReach(p.noise[i])) +
                                         "): a loop that settled would seem to leave it by the noise alone; widen it");
                    continue;
                }
                if (d)
                    s.tolerances.push_back(SettleSpec::Tolerance{name, *d});
            }
        }
    }

    void readSetpoints(const toml::value& root, Problem& p)
    {
        const toml::value* t = table(root, "setpoints", false);
        if (!t)
            return;
        for (const auto& [name, v] : ordered(*t)) {
            if (std::find(p.x.begin(), p.x.end(), name) == p.x.end()) {
                error(posOf(*v), "setpoints." + name + ": '" + name + "' is not a state");
                continue;
            }
            auto e = exprText(*v, "setpoints." + name);
            if (!e)
                continue;
            checkExpr(*e, "setpoints." + name, GP | GQ, "a set-point may depend on p and q only");
            p.setpoints.push_back(NamedExpr{name, *e});
        }
    }

    const toml::value* table(const toml::value& parent, const std::string& key, bool required,
                             const std::string& where = "")
    {
        const toml::value* v = find(parent, key);
        const std::string field = where.empty() ? key : where + "." + key;
        if (!v) {
            if (required)
                error(where.empty() ? SourcePos{1, 1} : posOf(parent), field + ": missing section [" + field + "]");
            return nullptr;
        }
        if (!v->is_table()) {
            error(posOf(*v), field + ": expected a table [" + field + "]");
            return nullptr;
        }
        return v;
    }

    void readControls(const toml::value& root, Problem& p)
    {
        const toml::value* c = table(root, "controls", true);
        if (!c)
            return;
        checkKeys(*c, "controls", {"min", "max", "nominal"});
        const size_t nu = p.u.size();
        auto lo = find(*c, "min");
        auto hi = find(*c, "max");
        if (!lo)
            error(posOf(*c), "controls.min: missing (lower bounds of u)");
        if (!hi)
            error(posOf(*c), "controls.max: missing (upper bounds of u)");
        std::optional<std::vector<double>> vmin, vmax;
        if (lo)
            vmin = numbers(*lo, "controls.min", nu, "control");
        if (hi)
            vmax = numbers(*hi, "controls.max", nu, "control");
        if (vmin && vmax) {
            for (size_t i = 0; i < nu; ++i)
                if ((*vmin)[i] > (*vmax)[i])
                    error(posOf(lo->as_array()[i]), "controls.min[" + std::to_string(i + 1) + "]: lower bound " +
                                                        fmt((*vmin)[i]) + " of '" + p.u[i] +
                                                        "' is above its upper bound " + fmt((*vmax)[i]));
            p.uMin = *vmin;
            p.uMax = *vmax;
        }
        if (auto n = find(*c, "nominal")) {
            auto v = numbers(*n, "controls.nominal", nu, "control");
            if (v && vmin && vmax) {
                for (size_t i = 0; i < nu; ++i)
                    if ((*v)[i] < (*vmin)[i] || (*v)[i] > (*vmax)[i])
                        error(posOf(n->as_array()[i]), "controls.nominal[" + std::to_string(i + 1) + "]: " +
                                                           fmt((*v)[i]) + " is outside [min, max] of '" + p.u[i] + "'");
            }
            if (v)
                p.uNom = *v;
        }
    }

    // [moves]: the control moves' weights, rate limits and u_prev at the first instant (method.md §4).
    void readMoves(const toml::value& root, Problem& p)
    {
        const toml::value* t = table(root, "moves", false);
        if (!t)
            return;
        checkKeys(*t, "moves", {"weight", "rate_max", "initial"});
        const size_t nu = p.u.size();
        ControlMoves& m = p.moves;
        if (const toml::value* v = find(*t, "weight")) {
            if (auto w = numbers(*v, "moves.weight", nu, "control")) {
                for (size_t i = 0; i < nu; ++i)
                    if ((*w)[i] < 0)
                        error(posOf(v->as_array()[i]), "moves.weight[" + std::to_string(i + 1) + "]: a weight of '" +
                                                           p.u[i] + "''s moves must be >= 0, got " + fmt((*w)[i]));
                m.weight = *w;
            }
        }
        if (const toml::value* v = find(*t, "rate_max")) {
            // inf: no limit on that control (TOML's inf; every other value finite and > 0)
            std::vector<double> r;
            bool ok = v->is_array() && v->as_array().size() == nu;
            if (!ok)
                numbers(*v, "moves.rate_max", nu, "control"); // reports the shape
            for (size_t i = 0; ok && i < nu; ++i) {
                const toml::value& e = v->as_array()[i];
                const std::string field = "moves.rate_max[" + std::to_string(i + 1) + "]";
                if (e.is_floating() && std::isinf(e.as_floating()) && e.as_floating() > 0) {
                    r.push_back(e.as_floating());
                    continue;
                }
                const auto d = number(e, field);
                if (d && !(*d > 0))
                    error(posOf(e), field + ": the rate limit of '" + p.u[i] + "' must be > 0 (per" + p.unitSuffix() +
                                        "; inf for none), got " + fmt(*d));
                r.push_back(d.value_or(1.0));
            }
            if (ok)
                m.rateMax = r;
        }
        if (const toml::value* v = find(*t, "initial")) {
            auto u = numbers(*v, "moves.initial", nu, "control");
            if (u && p.uMin.size() == nu && p.uMax.size() == nu)
                for (size_t i = 0; i < nu; ++i)
                    if ((*u)[i] < p.uMin[i] || (*u)[i] > p.uMax[i])
                        error(posOf(v->as_array()[i]), "moves.initial[" + std::to_string(i + 1) + "]: " + fmt((*u)[i]) +
                                                           " is outside [min, max] of '" + p.u[i] + "'");
            if (u)
                m.initial = *u;
        }
    }

    // [states]: bounds of states, each a soft constraint after the document's own (method.md §1).
    void readStateBounds(const toml::value& root, Problem& p)
    {
        const toml::value* t = table(root, "states", false);
        if (!t)
            return;
        std::vector<NamedExpr> derived;
        for (const auto& entry : ordered(*t)) {
            const std::string& name = entry.first;
            const toml::value* v = entry.second;
            const std::string field = "states." + name;
            if (std::find(p.x.begin(), p.x.end(), name) == p.x.end()) {
                error(posOf(*v), field + ": '" + name + "' is not a state");
                continue;
            }
            if (!v->is_table()) {
                error(posOf(*v), field + ": expected a table of bounds, e.g. { max = 3, scale = 0.5 }");
                continue;
            }
            checkKeys(*v, field, {"min", "max", "scale"});
            StateBound b;
            b.state = name;
            std::optional<double> lo, hi; // the bounds that are numbers
            auto bound = [&](const char* key, std::optional<double>& value) -> std::optional<ExprText> {
                const toml::value* e = find(*v, key);
                if (!e)
                    return std::nullopt;
                auto text = exprText(*e, field + "." + key);
                if (!text)
                    return std::nullopt;
                unsigned used = 0;
                const size_t before = m_errors.size();
                checkExpr(*text, field + "." + key, GP | GQ, "a state bound may depend on p and q only", &used);
                // A constant bound (a number, or a text of one such as "0.8*pi") has a value.
                if (used == 0 && m_errors.size() == before)
                    if (const ParseResult r = parseExpression(text->text, nullptr); r.tree) {
                        const double d = evaluate(*r.tree, [](const std::string&) { return std::nan(""); });
                        if (std::isfinite(d))
                            value = d;
                    }
                return text;
            };
            b.min = bound("min", lo);
            b.max = bound("max", hi);
            if (!b.min && !b.max && !find(*v, "min") && !find(*v, "max"))
                error(posOf(*v), field + ": declares no bound (give min, max or both)");
            if (const toml::value* s = find(*v, "scale")) {
                const auto d = number(*s, field + ".scale");
                if (d && !(*d > 0))
                    error(posOf(*s),
                          field + ".scale: must be > 0 (the state's unit per 100 % violation), got " + fmt(*d));
                b.scale = d;
            }
            if (lo && hi && *lo > *hi)
                error(posOf(*find(*v, "min")), field + ".min: lower bound " + fmt(*lo) + " of '" + name +
                                                   "' is above its upper bound " + fmt(*hi));
            // c = (x - max) / scale and (min - x) / scale; a bound's magnitude is its default scale
            auto scaleOf = [&](const char* key, const std::optional<double>& value) -> std::optional<double> {
                if (b.scale)
                    return b.scale;
                if (value && *value != 0)
                    return std::abs(*value);
                error(posOf(*find(*v, key)), field + "." + key + ": give states." + name +
                                                 ".scale (the state's unit per 100 % violation): the bound is " +
                                                 (value ? "0" : "an expression") +
                                                 ", so its magnitude cannot be the scale");
                return std::nullopt;
            };
            auto add = [&](const char* key, const std::optional<ExprText>& e, const std::optional<double>& value,
                           bool upper) {
                if (!e)
                    return;
                const auto sc = scaleOf(key, value);
                if (!sc)
                    return;
                std::ostringstream os;
                os.precision(17);
                os << (upper ? "((" + name + ") - (" + e->text + "))" : "((" + e->text + ") - (" + name + "))") << " / "
                   << *sc;
                derived.push_back(NamedExpr{name + "." + key, ExprText{os.str(), e->pos}});
            };
            add("min", b.min, lo, false);
            add("max", b.max, hi, true);
            p.stateBounds.push_back(std::move(b));
        }
        for (NamedExpr& c : derived) {
            if (std::any_of(p.constraints.begin(), p.constraints.end(),
                            [&](const NamedExpr& o) { return o.name == c.name; }))
                error(c.expr.pos, "states." + c.name + ": the bound's constraint is named '" + c.name +
                                      "', which [constraints] already uses");
            p.constraints.push_back(std::move(c));
        }
    }

    void readHelpers(const toml::value& root, Problem& p)
    {
        const toml::value* t = table(root, "let", false);
        if (!t)
            return;
        // Declare all first so that "defined later" can be told apart from "unknown".
        std::vector<std::pair<std::string, const toml::value*>> entries = ordered(*t);
        std::vector<bool> declaredOk;
        for (const auto& [name, v] : entries) {
            bool ok = isIdentifier(name);
            if (!ok)
                error(posOf(*v), "let." + shortened(name) + ": not a valid name" + nameRule(name));
            ok = ok && declare(name, 0, posOf(*v), "let." + name);
            if (ok) {
                m_declared[name].isHelper = true;
                m_declared[name].valid = false;
            }
            declaredOk.push_back(ok);
        }
        for (size_t i = 0; i < entries.size(); ++i) {
            if (!declaredOk[i])
                continue;
            const auto& [name, v] = entries[i];
            auto e = exprText(*v, "let." + name);
            if (!e)
                continue;
            const size_t before = m_errors.size();
            unsigned used = 0;
            checkExpr(*e, "let." + name, GX | GU | GP | GQ | GD, "", &used, posOf(*v).line - 1);
            Declared& d = m_declared[name];
            d.deps = used;
            d.valid = m_errors.size() == before;
            p.helpers.push_back(NamedExpr{name, *e});
        }
    }

    void readOde(const toml::value& root, Problem& p)
    {
        const toml::value* t = table(root, "ode", true);
        if (!t)
            return;
        std::map<std::string, ExprText> byState;
        for (const auto& [name, v] : ordered(*t)) {
            if (std::find(p.x.begin(), p.x.end(), name) == p.x.end()) {
                error(posOf(*v),
                      "ode." + name + ": '" + name + "' is not a state (states are the names in variables.x)");
                continue;
            }
            auto e = exprText(*v, "ode." + name);
            if (!e)
                continue;
            checkExpr(*e, "ode." + name, GX | GU | GP | GD, "the ODE may depend on x, u, p and d only");
            byState[name] = *e;
        }
        for (const auto& s : p.x) {
            auto it = byState.find(s);
            if (it == byState.end()) {
                error(posOf(*t), "ode: no equation for state '" + s +
                                     "' (the ODE needs one expression per state: " + std::to_string(p.x.size()) +
                                     " expected, " + std::to_string(byState.size()) + " given)");
                p.ode.push_back(ExprText{});
            } else {
                p.ode.push_back(it->second);
            }
        }
    }

    void readConstraints(const toml::value& root, Problem& p)
    {
        const toml::value* t = table(root, "constraints", false);
        if (!t)
            return;
        for (const auto& [name, v] : ordered(*t)) {
            auto e = exprText(*v, "constraints." + name);
            if (!e)
                continue;
            checkExpr(*e, "constraints." + name, GX | GU | GP | GQ, "");
            p.constraints.push_back(NamedExpr{name, *e});
        }
    }

    void readCost(const toml::value& root, Problem& p)
    {
        const toml::value* t = table(root, "cost", true);
        if (!t)
            return;
        checkKeys(*t, "cost", {"stage", "terminal"});
        if (auto v = find(*t, "stage")) {
            if (auto e = exprText(*v, "cost.stage")) {
                checkExpr(*e, "cost.stage", GX | GU | GP | GQ, "");
                p.stageCost = *e;
            }
        } else {
            error(posOf(*t), "cost.stage: missing (the stage cost l(x, u, p, q))");
        }
        if (auto v = find(*t, "terminal")) {
            if (auto e = exprText(*v, "cost.terminal")) {
                checkExpr(*e, "cost.terminal", GX | GP | GQ, "the terminal penalty may depend on x, p and q only");
                p.terminalCost = *e;
            }
        } else {
            p.terminalCost = ExprText{"0", posOf(*t)};
        }
    }

    void readScenario(const toml::value& root, Problem& p)
    {
        const toml::value* s = table(root, "scenario", true);
        if (!s)
            return;
        checkKeys(*s, "scenario", {"x0", "p", "q", "noise", "d", "q_steps"});
        readDistributions(*s, "x0", p.x, p.x0);
        readDistributions(*s, "p", p.p, p.pDist);
        readDistributions(*s, "q", p.q, p.qDist);
        readNoise(*s, p);
        readDisturbances(*s, p);
        readSteps(*s, p);
    }

    // [scenario.noise]: additive measurement noise per state, seen by the controller only.
    void readNoise(const toml::value& s, Problem& p)
    {
        const toml::value* t = table(s, "noise", false, "scenario");
        if (!t)
            return;
        p.noise.assign(p.x.size(), Distribution{});
        for (const auto& [name, v] : ordered(*t)) {
            const std::string field = "scenario.noise." + name;
            const auto it = std::find(p.x.begin(), p.x.end(), name);
            if (it == p.x.end()) {
                error(posOf(*v), field + ": '" + name + "' is not a state (noise is per measured state)");
                continue;
            }
            const auto d = distribution(*v, field);
            if (!d)
                continue;
            if (d->kind == Distribution::Kind::RelativeNormal) {
                error(posOf(*v), field + ": measurement noise is additive: normal(0, std), uniform(lo, hi) or a "
                                         "constant bias, not relative_normal");
                continue;
            }
            p.noise[static_cast<size_t>(it - p.x.begin())] = *d;
        }
    }

    /// How far noise drawn from `d` reaches from 0 in most draws: two standard deviations of a
    /// normal one beyond its mean, the farther end of a uniform range, a constant bias.
    static double noiseReach(const Distribution& d)
    {
        switch (d.kind) {
        case Distribution::Kind::Constant: return std::abs(d.a);
        case Distribution::Kind::Uniform: return std::max(std::abs(d.a), std::abs(d.b));
        case Distribution::Kind::Normal:
        case Distribution::Kind::RelativeNormal: break;
        }
        return std::abs(d.a) + 2.0 * d.b;
    }

    /// The smallest value `d` draws, -inf for a normal one.
    static double lowest(const Distribution& d)
    {
        switch (d.kind) {
        case Distribution::Kind::Constant:
        case Distribution::Kind::Uniform: return d.a;
        case Distribution::Kind::Normal:
        case Distribution::Kind::RelativeNormal: break;
        }
        return -INFINITY;
    }

    /// A distribution under `key` of the table `t` that draws only values >= `lo` (times, periods).
    std::optional<Distribution> timeDistribution(const toml::value& t, const char* key, const std::string& where,
                                                 double lo, const std::string& why)
    {
        const toml::value* v = find(t, key);
        if (!v) {
            error(posOf(t), where + "." + key + ": missing (" + why + ")");
            return std::nullopt;
        }
        auto d = distribution(*v, where + "." + key);
        if (d && !(lowest(*d) >= lo)) {
            error(posOf(*v), where + "." + key + ": " + why + " must be at least " + fmt(lo) + m_unit +
                                 " whatever is drawn: a constant or uniform(lo, hi) with lo >= " + fmt(lo));
            return std::nullopt;
        }
        return d;
    }

    // [scenario.d]: the signal of each disturbance input (method.md §5).
    void readDisturbances(const toml::value& s, Problem& p)
    {
        const toml::value* t = table(s, "d", !p.d.empty(), "scenario");
        if (!t)
            return;
        std::map<std::string, Disturbance> byName;
        for (const auto& entry : ordered(*t)) {
            const std::string& name = entry.first; // not a structured binding: clang 14 cannot capture one
            const toml::value* v = entry.second;
            const std::string field = "scenario.d." + name;
            if (std::find(p.d.begin(), p.d.end(), name) == p.d.end()) {
                error(posOf(*v), field + ": '" + name + "' is not a disturbance (declare it in variables.d)");
                continue;
            }
            if (!v->is_table()) {
                error(posOf(*v), field + ": expected a table, e.g. { signal = \"step\", at = \"uniform(1, 3)\", "
                                         "size = \"normal(0, 0.1)\" }");
                continue;
            }
            Disturbance d;
            const toml::value* sig = find(*v, "signal");
            const std::string kind = sig && sig->is_string() ? sig->as_string().str : std::string();
            std::set<std::string> keys{"signal", "nominal"};
            if (kind == "constant") {
                d.kind = Disturbance::Kind::Constant;
                keys.insert("value");
            } else if (kind == "step") {
                d.kind = Disturbance::Kind::Step;
                keys.insert({"at", "size"});
            } else if (kind == "piecewise") {
                d.kind = Disturbance::Kind::Piecewise;
                keys.insert({"period", "value"});
            } else {
                error(sig ? posOf(*sig) : posOf(*v),
                      field + ".signal: expected \"constant\" (a drawn value), \"step\" (at a drawn time, by a "
                              "drawn size) or \"piecewise\" (a drawn value every drawn period)");
                continue;
            }
            checkKeys(*v, field, keys);
            if (const toml::value* n = find(*v, "nominal"))
                d.nominal = number(*n, field + ".nominal").value_or(0.0);
            auto need = [&](const char* key, Distribution& out) {
                const toml::value* e = find(*v, key);
                if (!e) {
                    error(posOf(*v), field + "." + key + ": missing");
                    return;
                }
                if (auto x = distribution(*e, field + "." + key))
                    out = *x;
            };
            if (d.kind == Disturbance::Kind::Step) {
                need("size", d.value);
                if (auto at = timeDistribution(*v, "at", field, 0.0, "the step's time"))
                    d.at = *at;
            } else {
                need("value", d.value);
            }
            if (d.kind == Disturbance::Kind::Piecewise)
                if (auto per = timeDistribution(*v, "period", field, p.tau, "a period (one tau at least)"))
                    d.period = *per;
            byName[name] = d;
        }
        for (const auto& n : p.d) {
            const auto it = byName.find(n);
            if (it == byName.end()) {
                if (!hasKey(*t, n))
                    error(posOf(*t), "scenario.d: no signal for the disturbance '" + n + "'");
                p.disturbances.push_back(Disturbance{});
            } else {
                p.disturbances.push_back(it->second);
            }
        }
    }

    // [scenario.q_steps]: set-points that change, as steps of q at drawn times.
    void readSteps(const toml::value& s, Problem& p)
    {
        const toml::value* t = table(s, "q_steps", false, "scenario");
        if (!t)
            return;
        const std::string where = "scenario.q_steps";
        SetpointSteps& st = p.steps;
        st.count = 1;
        st.q.assign(p.q.size(), std::nullopt);
        bool any = false;
        for (const auto& [name, v] : ordered(*t)) {
            if (name == "count") {
                const auto n = number(*v, where + ".count");
                if (n && !(*n >= 1 && *n <= 100 && *n == std::floor(*n)))
                    error(posOf(*v), where + ".count: the number of steps must be a whole number in [1, 100]");
                else if (n)
                    st.count = static_cast<int>(*n);
                continue;
            }
            if (name == "at")
                continue;
            const auto it = std::find(p.q.begin(), p.q.end(), name);
            if (it == p.q.end()) {
                error(posOf(*v), where + "." + name + ": '" + name +
                                     "' is not a task parameter (count, at, or a q that steps to a new drawn value)");
                continue;
            }
            if (auto d = distribution(*v, where + "." + name)) {
                st.q[static_cast<size_t>(it - p.q.begin())] = *d;
                any = true;
            }
        }
        if (auto at = timeDistribution(*t, "at", where, p.tau, "the time from one step to the next"))
            st.at = *at;
        if (!any)
            error(posOf(*t), where + ": no task parameter steps (give the new value of at least one q)");
    }

    void readDistributions(const toml::value& s, const std::string& key, const std::vector<std::string>& names,
                           std::vector<Distribution>& out)
    {
        const std::string where = "scenario." + key;
        const toml::value* t = table(s, key, !names.empty(), "scenario");
        std::map<std::string, Distribution> byName;
        if (t) {
            for (const auto& [name, v] : ordered(*t)) {
                if (std::find(names.begin(), names.end(), name) == names.end()) {
                    error(posOf(*v), where + "." + name + ": '" + name + "' is not a component of " + key);
                    continue;
                }
                if (auto d = distribution(*v, where + "." + name))
                    byName[name] = *d;
            }
        }
        for (const auto& n : names) {
            auto it = byName.find(n);
            if (it != byName.end()) {
                out.push_back(it->second);
            } else {
                if (t && !hasKey(*t, n))
                    error(posOf(*t), where + ": no distribution for '" + n + "'");
                out.push_back(Distribution{});
            }
        }
    }

    static bool hasKey(const toml::value& t, const std::string& k) { return t.as_table().count(k) > 0; }

    std::optional<Distribution> distribution(const toml::value& v, const std::string& field)
    {
        Distribution d;
        if (v.is_integer() || v.is_floating()) {
            auto x = number(v, field);
            if (!x)
                return std::nullopt;
            d.kind = Distribution::Kind::Constant;
            d.a = *x;
            std::ostringstream os;
            os.precision(17);
            os << *x;
            d.text = os.str();
            return d;
        }
        if (!v.is_string()) {
            error(posOf(v), field + ": expected a number or a distribution such as \"uniform(-1, 1)\"");
            return std::nullopt;
        }
        const std::string text = v.as_string().str;
        const SourcePos start = contentPos(v);
        d.text = text;
        auto at = [&](int offset) { return SourcePos{start.line, start.column + offset}; };
        auto constant = [&](const std::string& s, int offset) -> std::optional<double> {
            ParseResult r = parseExpression(s, [](const std::string& n) {
                return "'" + n + "' is not a constant (distribution arguments are numbers)";
            });
            if (r.error) {
                error(at(offset + r.error->offset), field + ": " + r.error->message);
                return std::nullopt;
            }
            double x = evaluateConstant(*r.tree);
            if (!std::isfinite(x)) {
                error(at(offset), field + ": value is not finite");
                return std::nullopt;
            }
            return x;
        };
        const std::optional<CallText> m = matchCall(text);
        if (!m) {
            auto x = constant(text, 0);
            if (!x)
                return std::nullopt;
            d.kind = Distribution::Kind::Constant;
            d.a = *x;
            return d;
        }
        const std::string& kind = m->name;
        const int nameOffset = m->nameOffset;
        int expected;
        if (kind == "uniform") {
            d.kind = Distribution::Kind::Uniform;
            expected = 2;
        } else if (kind == "normal") {
            d.kind = Distribution::Kind::Normal;
            expected = 2;
        } else if (kind == "relative_normal") {
            d.kind = Distribution::Kind::RelativeNormal;
            expected = 2;
        } else if (kind == "constant") {
            d.kind = Distribution::Kind::Constant;
            expected = 1;
        } else {
            error(at(nameOffset), field + ": unknown distribution '" + kind +
                                      "' (use uniform(lo, hi), normal(mean, std), relative_normal(nominal, rel_std), "
                                      "constant(v) or a number)");
            return std::nullopt;
        }
        // Split the arguments at top-level commas.
        const std::string& args = m->args;
        const int argsOffset = m->argsOffset;
        std::vector<std::pair<std::string, int>> parts;
        int depth = 0;
        size_t begin = 0;
        for (size_t i = 0; i <= args.size(); ++i) {
            if (i == args.size() || (args[i] == ',' && depth == 0)) {
                parts.emplace_back(args.substr(begin, i - begin), argsOffset + static_cast<int>(begin));
                begin = i + 1;
            } else if (args[i] == '(') {
                ++depth;
            } else if (args[i] == ')') {
                --depth;
            }
        }
        if (parts.size() == 1 && parts[0].first.find_first_not_of(" \t") == std::string::npos)
            parts.clear();
        if (static_cast<int>(parts.size()) != expected) {
            error(at(nameOffset), field + ": " + kind + " takes " + std::to_string(expected) + " argument" +
                                      (expected == 1 ? "" : "s") + ", got " + std::to_string(parts.size()));
            return std::nullopt;
        }
        std::vector<double> vals;
        for (const auto& [s, off] : parts) {
            auto x = constant(s, off);
            if (!x)
                return std::nullopt;
            vals.push_back(*x);
        }
        d.a = vals[0];
        d.b = vals.size() > 1 ? vals[1] : 0.0;
        if (d.kind == Distribution::Kind::Uniform && d.a > d.b) {
            error(at(nameOffset),
                  field + ": uniform(lo, hi) needs lo <= hi, got lo = " + fmt(d.a) + " > hi = " + fmt(d.b));
            return std::nullopt;
        }
        if ((d.kind == Distribution::Kind::Normal || d.kind == Distribution::Kind::RelativeNormal) && d.b < 0) {
            error(at(nameOffset), field + ": " + kind + " needs a standard deviation >= 0, got " + fmt(d.b));
            return std::nullopt;
        }
        return d;
    }

    static std::string fmt(double d)
    {
        std::ostringstream os;
        os << d;
        return os.str();
    }

    struct Declared {
        unsigned group = 0;
        SourcePos pos;
        unsigned deps = 0; ///< groups this name stands for (a helper: the groups it uses)
        bool isHelper = false;
        bool valid = true;
    };

    std::string m_unit = " s"; ///< the document's time unit, as messages show it
    const std::string& m_text;
    std::vector<size_t> m_lineStarts; ///< offset of the first character of each line
    std::string m_file;
    Diagnostics m_errors;
    std::map<std::string, Declared> m_declared;
};

} // namespace

size_t invalidUtf8Offset(const std::string& text)
{
    const auto* b = reinterpret_cast<const unsigned char*>(text.data());
    const size_t n = text.size();
    auto cont = [&](size_t i) { return i < n && (b[i] & 0xC0) == 0x80; };
    for (size_t i = 0; i < n;) {
        const unsigned c = b[i];
        size_t len = 0;
        bool ok = true;
        if (c < 0x80)
            len = 1;
        else if (c >= 0xC2 && c <= 0xDF)
            len = 2;
        else if (c >= 0xE0 && c <= 0xEF) {
            len = 3;
            // No overlong forms (E0 80..9F) and no surrogates (ED A0..BF).
            ok = i + 1 < n && !(c == 0xE0 && b[i + 1] < 0xA0) && !(c == 0xED && b[i + 1] > 0x9F);
        } else if (c >= 0xF0 && c <= 0xF4) {
            len = 4;
            // No overlong forms (F0 80..8F) and nothing beyond U+10FFFF (F4 90..BF).
            ok = i + 1 < n && !(c == 0xF0 && b[i + 1] < 0x90) && !(c == 0xF4 && b[i + 1] > 0x8F);
        } else
            return i;
        for (size_t k = 1; ok && k < len; ++k)
            ok = cont(i + k);
        if (!ok)
            return i;
        i += len;
    }
    return std::string::npos;
}

ReadResult readProblem(const std::string& text, const std::string& fileName) { return Reader(text, fileName).run(); }

ReadResult readProblemFile(const std::string& path)
{
    std::string text;
    try {
        text = readRegularFile(path, kMaxDocumentBytes, "a problem document is at most 16 MiB");
    } catch (const FileError& e) {
        ReadResult r;
        r.errors.push_back({path, SourcePos{1, 1}, e.reason}); // the file as a whole: its first place
        return r;
    }
    return readProblem(text, path);
}

} // namespace mpct
