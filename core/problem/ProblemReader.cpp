// Reading a problem document: TOML syntax through toml11 (TomlDocument), then every field
// checked here, with each error placed at its line and column; the [scenario] section, its
// distributions and signals, in ScenarioReader.cpp.
#include "problem/ProblemReader.h"

#include "problem/ScenarioReader.h"
#include "problem/TomlDocument.h"

#include "base/Files.h"

#include "expr/ExpressionParser.h"

#include <algorithm>
#include <cmath>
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

class Reader : public TomlDocument {
public:
    Reader(const std::string& text, const std::string& file) : TomlDocument(text, file) {}

    ReadResult run()
    {
        ReadResult r;
        const std::optional<toml::value> root = parse(kMaxDocumentBytes, "a problem document is at most 16 MiB");
        Problem p;
        if (root)
            readDocument(*root, p);
        r.errors = errors();
        if (root && r.errors.empty())
            r.problem = std::move(p);
        return r;
    }

private:
    // ---- typed accessors --------------------------------------------------------------------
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
                    error(posOf(*v), "tau: the sampling period must be in [" + formatted(kMinTau) + ", " +
                                         formatted(kMaxTau) + "]" + unit + ", got " + formatted(*d));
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
        readScenario(*this, root, p, m_unit);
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
                error(posOf(*v), std::string("settle.") + key + ": must be in " + range + ", got " + formatted(*d));
                return std::nullopt;
            }
            return d;
        };
        const double tMaxHi = kSettleStepsMax * p.tau;
        const std::string unit = p.unitSuffix();
        s.tMax =
            positive("T_max", tMaxHi,
                     "(0, " + formatted(tMaxHi) + "]" + unit + " (at most " + formatted(kSettleStepsMax) + " tau)");
        if (s.tMax && *s.tMax < p.tau) { // a loop could not run one plant step: every study would refuse it
            error(posOf(*find(*t, "T_max")), "settle.T_max: must be at least one tau (" + formatted(p.tau) + unit +
                                                 "), got " + formatted(*s.tMax));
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
                    error(posOf(*v), field + ": a tolerance must be > 0, got " + formatted(*d));
                    continue;
                }
                const size_t i = static_cast<size_t>(std::find(p.x.begin(), p.x.end(), name) - p.x.begin());
                if (d && i < p.noise.size() && *d < noiseReach(p.noise[i])) {
                    error(posOf(*v), field + ": the band (" + formatted(*d) +
                                         ") is narrower than the measurement noise of '" + name + "' (" +
                                         p.noise[i].text + ", which reaches " + formatted(noiseReach(p.noise[i])) +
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
                                                        formatted((*vmin)[i]) + " of '" + p.u[i] +
                                                        "' is above its upper bound " + formatted((*vmax)[i]));
            p.uMin = *vmin;
            p.uMax = *vmax;
        }
        if (auto n = find(*c, "nominal")) {
            auto v = numbers(*n, "controls.nominal", nu, "control");
            if (v && vmin && vmax) {
                for (size_t i = 0; i < nu; ++i)
                    if ((*v)[i] < (*vmin)[i] || (*v)[i] > (*vmax)[i])
                        error(posOf(n->as_array()[i]), "controls.nominal[" + std::to_string(i + 1) +
                                                           "]: " + formatted((*v)[i]) + " is outside [min, max] of '" +
                                                           p.u[i] + "'");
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
                                                           p.u[i] + "''s moves must be >= 0, got " +
                                                           formatted((*w)[i]));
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
                                        "; inf for none), got " + formatted(*d));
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
                        error(posOf(v->as_array()[i]), "moves.initial[" + std::to_string(i + 1) +
                                                           "]: " + formatted((*u)[i]) + " is outside [min, max] of '" +
                                                           p.u[i] + "'");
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
                const size_t before = errors().size();
                checkExpr(*text, field + "." + key, GP | GQ, "a state bound may depend on p and q only", &used);
                // A constant bound (a number, or a text of one such as "0.8*pi") has a value.
                if (used == 0 && errors().size() == before)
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
                          field + ".scale: must be > 0 (the state's unit per 100 % violation), got " + formatted(*d));
                b.scale = d;
            }
            if (lo && hi && *lo > *hi)
                error(posOf(*find(*v, "min")), field + ".min: lower bound " + formatted(*lo) + " of '" + name +
                                                   "' is above its upper bound " + formatted(*hi));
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
            const size_t before = errors().size();
            unsigned used = 0;
            checkExpr(*e, "let." + name, GX | GU | GP | GQ | GD, "", &used, posOf(*v).line - 1);
            Declared& d = m_declared[name];
            d.deps = used;
            d.valid = errors().size() == before;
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

    struct Declared {
        unsigned group = 0;
        SourcePos pos;
        unsigned deps = 0; ///< groups this name stands for (a helper: the groups it uses)
        bool isHelper = false;
        bool valid = true;
    };

    std::string m_unit = " s"; ///< the document's time unit, as messages show it
    std::map<std::string, Declared> m_declared;
};

} // namespace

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
