// The [scenario] section of a problem document: the distributions x0, p and q are drawn from, the
// measurement noise, the disturbance signals and the set-point steps (docs/method.md section 5),
// each error placed at its line and column as the rest of the document's.
#include "problem/ScenarioReader.h"

#include "expr/ExpressionParser.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

namespace mpct {

std::string formatted(double d)
{
    std::ostringstream os;
    os << d;
    return os.str();
}

double noiseReach(const Distribution& d)
{
    switch (d.kind) {
    case Distribution::Kind::Constant: return std::abs(d.a);
    case Distribution::Kind::Uniform: return std::max(std::abs(d.a), std::abs(d.b));
    case Distribution::Kind::Normal:
    case Distribution::Kind::RelativeNormal: break;
    }
    return std::abs(d.a) + 2.0 * d.b;
}

namespace {

/// The distributions a document may write, with the number of arguments each takes.
struct DistributionForm {
    const char* name;
    Distribution::Kind kind;
    int arguments;
};
const DistributionForm kDistributions[] = {{"uniform", Distribution::Kind::Uniform, 2},
                                           {"normal", Distribution::Kind::Normal, 2},
                                           {"relative_normal", Distribution::Kind::RelativeNormal, 2},
                                           {"constant", Distribution::Kind::Constant, 1}};

/// The signals of [scenario.d], with the keys each takes beside `signal` and `nominal`.
struct SignalForm {
    const char* name;
    Disturbance::Kind kind;
    std::vector<std::string> keys;
};
const SignalForm kSignals[] = {{"constant", Disturbance::Kind::Constant, {"value"}},
                               {"step", Disturbance::Kind::Step, {"at", "size"}},
                               {"piecewise", Disturbance::Kind::Piecewise, {"period", "value"}}};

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

/// The smallest value `d` draws, -inf for a normal one.
double lowest(const Distribution& d)
{
    switch (d.kind) {
    case Distribution::Kind::Constant:
    case Distribution::Kind::Uniform: return d.a;
    case Distribution::Kind::Normal:
    case Distribution::Kind::RelativeNormal: break;
    }
    return -INFINITY;
}

class ScenarioSection {
public:
    ScenarioSection(TomlDocument& doc, std::string unit) : m_doc(doc), m_unit(std::move(unit)) {}

    void readScenario(const toml::value& root, Problem& p)
    {
        const toml::value* s = m_doc.table(root, "scenario", true);
        if (!s)
            return;
        m_doc.checkKeys(*s, "scenario", {"x0", "p", "q", "noise", "d", "q_steps"});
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
        const toml::value* t = m_doc.table(s, "noise", false, "scenario");
        if (!t)
            return;
        p.noise.assign(p.x.size(), Distribution{});
        for (const auto& [name, v] : m_doc.ordered(*t)) {
            const std::string field = "scenario.noise." + name;
            const auto it = std::find(p.x.begin(), p.x.end(), name);
            if (it == p.x.end()) {
                m_doc.error(m_doc.posOf(*v), field + ": '" + name + "' is not a state (noise is per measured state)");
                continue;
            }
            const auto d = distribution(*v, field);
            if (!d)
                continue;
            if (d->kind == Distribution::Kind::RelativeNormal) {
                m_doc.error(m_doc.posOf(*v),
                            field + ": measurement noise is additive: normal(0, std), uniform(lo, hi) or a "
                                    "constant bias, not relative_normal");
                continue;
            }
            p.noise[static_cast<size_t>(it - p.x.begin())] = *d;
        }
    }

    /// A distribution under `key` of the table `t` that draws only values >= `lo` (times, periods).
    std::optional<Distribution> timeDistribution(const toml::value& t, const char* key, const std::string& where,
                                                 double lo, const std::string& why)
    {
        const toml::value* v = m_doc.find(t, key);
        if (!v) {
            m_doc.error(m_doc.posOf(t), where + "." + key + ": missing (" + why + ")");
            return std::nullopt;
        }
        auto d = distribution(*v, where + "." + key);
        if (d && !(lowest(*d) >= lo)) {
            m_doc.error(m_doc.posOf(*v),
                        where + "." + key + ": " + why + " must be at least " + formatted(lo) + m_unit +
                            " whatever is drawn: a constant or uniform(lo, hi) with lo >= " + formatted(lo));
            return std::nullopt;
        }
        return d;
    }

    // [scenario.d]: the signal of each disturbance input (method.md §5).
    void readDisturbances(const toml::value& s, Problem& p)
    {
        const toml::value* t = m_doc.table(s, "d", !p.d.empty(), "scenario");
        if (!t)
            return;
        std::map<std::string, Disturbance> byName;
        for (const auto& entry : m_doc.ordered(*t)) {
            const std::string& name = entry.first; // not a structured binding: clang 14 cannot capture one
            const toml::value* v = entry.second;
            const std::string field = "scenario.d." + name;
            if (std::find(p.d.begin(), p.d.end(), name) == p.d.end()) {
                m_doc.error(m_doc.posOf(*v),
                            field + ": '" + name + "' is not a disturbance (declare it in variables.d)");
                continue;
            }
            if (!v->is_table()) {
                m_doc.error(m_doc.posOf(*v),
                            field + ": expected a table, e.g. { signal = \"step\", at = \"uniform(1, 3)\", "
                                    "size = \"normal(0, 0.1)\" }");
                continue;
            }
            Disturbance d;
            const toml::value* sig = m_doc.find(*v, "signal");
            const std::string kind = sig && sig->is_string() ? sig->as_string().str : std::string();
            std::set<std::string> keys{"signal", "nominal"};
            const auto form = std::find_if(std::begin(kSignals), std::end(kSignals),
                                           [&](const SignalForm& f) { return kind == f.name; });
            if (form == std::end(kSignals)) {
                m_doc.error(sig ? m_doc.posOf(*sig) : m_doc.posOf(*v),
                            field + ".signal: expected \"constant\" (a drawn value), \"step\" (at a drawn time, by a "
                                    "drawn size) or \"piecewise\" (a drawn value every drawn period)");
                continue;
            }
            d.kind = form->kind;
            keys.insert(form->keys.begin(), form->keys.end());
            m_doc.checkKeys(*v, field, keys);
            if (const toml::value* n = m_doc.find(*v, "nominal"))
                d.nominal = m_doc.number(*n, field + ".nominal").value_or(0.0);
            auto need = [&](const char* key, Distribution& out) {
                const toml::value* e = m_doc.find(*v, key);
                if (!e) {
                    m_doc.error(m_doc.posOf(*v), field + "." + key + ": missing");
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
                if (!m_doc.hasKey(*t, n))
                    m_doc.error(m_doc.posOf(*t), "scenario.d: no signal for the disturbance '" + n + "'");
                p.disturbances.push_back(Disturbance{});
            } else {
                p.disturbances.push_back(it->second);
            }
        }
    }

    // [scenario.q_steps]: set-points that change, as steps of q at drawn times.
    void readSteps(const toml::value& s, Problem& p)
    {
        const toml::value* t = m_doc.table(s, "q_steps", false, "scenario");
        if (!t)
            return;
        const std::string where = "scenario.q_steps";
        SetpointSteps& st = p.steps;
        st.count = 1;
        st.q.assign(p.q.size(), std::nullopt);
        bool any = false;
        for (const auto& [name, v] : m_doc.ordered(*t)) {
            if (name == "count") {
                const auto n = m_doc.number(*v, where + ".count");
                if (n && !(*n >= 1 && *n <= 100 && *n == std::floor(*n)))
                    m_doc.error(m_doc.posOf(*v),
                                where + ".count: the number of steps must be a whole number in [1, 100]");
                else if (n)
                    st.count = static_cast<int>(*n);
                continue;
            }
            if (name == "at")
                continue;
            const auto it = std::find(p.q.begin(), p.q.end(), name);
            if (it == p.q.end()) {
                m_doc.error(m_doc.posOf(*v),
                            where + "." + name + ": '" + name +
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
            m_doc.error(m_doc.posOf(*t), where + ": no task parameter steps (give the new value of at least one q)");
    }

    void readDistributions(const toml::value& s, const std::string& key, const std::vector<std::string>& names,
                           std::vector<Distribution>& out)
    {
        const std::string where = "scenario." + key;
        const toml::value* t = m_doc.table(s, key, !names.empty(), "scenario");
        std::map<std::string, Distribution> byName;
        if (t) {
            for (const auto& [name, v] : m_doc.ordered(*t)) {
                if (std::find(names.begin(), names.end(), name) == names.end()) {
                    m_doc.error(m_doc.posOf(*v), where + "." + name + ": '" + name + "' is not a component of " + key);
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
                if (t && !m_doc.hasKey(*t, n))
                    m_doc.error(m_doc.posOf(*t), where + ": no distribution for '" + n + "'");
                out.push_back(Distribution{});
            }
        }
    }

    std::optional<Distribution> distribution(const toml::value& v, const std::string& field)
    {
        Distribution d;
        if (v.is_integer() || v.is_floating()) {
            auto x = m_doc.number(v, field);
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
            m_doc.error(m_doc.posOf(v), field + ": expected a number or a distribution such as \"uniform(-1, 1)\"");
            return std::nullopt;
        }
        const std::string text = v.as_string().str;
        const SourcePos start = m_doc.contentPos(v);
        d.text = text;
        auto at = [&](int offset) { return SourcePos{start.line, start.column + offset}; };
        auto constant = [&](const std::string& s, int offset) -> std::optional<double> {
            ParseResult r = parseExpression(s, [](const std::string& n) {
                return "'" + n + "' is not a constant (distribution arguments are numbers)";
            });
            if (r.error) {
                m_doc.error(at(offset + r.error->offset), field + ": " + r.error->message);
                return std::nullopt;
            }
            double x = evaluateConstant(*r.tree);
            if (!std::isfinite(x)) {
                m_doc.error(at(offset), field + ": value is not finite");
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
        const auto form = std::find_if(std::begin(kDistributions), std::end(kDistributions),
                                       [&](const DistributionForm& f) { return kind == f.name; });
        if (form == std::end(kDistributions)) {
            m_doc.error(at(nameOffset), field + ": unknown distribution '" + kind +
                                            "' (use uniform(lo, hi), normal(mean, std), relative_normal(nominal, "
                                            "rel_std), constant(v) or a number)");
            return std::nullopt;
        }
        d.kind = form->kind;
        const int expected = form->arguments;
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
            m_doc.error(at(nameOffset), field + ": " + kind + " takes " + std::to_string(expected) + " argument" +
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
            m_doc.error(at(nameOffset), field + ": uniform(lo, hi) needs lo <= hi, got lo = " + formatted(d.a) +
                                            " > hi = " + formatted(d.b));
            return std::nullopt;
        }
        if ((d.kind == Distribution::Kind::Normal || d.kind == Distribution::Kind::RelativeNormal) && d.b < 0) {
            m_doc.error(at(nameOffset),
                        field + ": " + kind + " needs a standard deviation >= 0, got " + formatted(d.b));
            return std::nullopt;
        }
        return d;
    }

private:
    TomlDocument& m_doc;
    std::string m_unit; ///< the document's time unit, as messages show it
};

} // namespace

std::vector<std::string> scenarioWords()
{
    std::vector<std::string> words;
    for (const DistributionForm& f : kDistributions)
        words.emplace_back(f.name);
    for (const SignalForm& f : kSignals)
        if (std::find(words.begin(), words.end(), f.name) == words.end())
            words.emplace_back(f.name);
    return words;
}

void readScenario(TomlDocument& doc, const toml::value& root, Problem& p, const std::string& unit)
{
    ScenarioSection(doc, unit).readScenario(root, p);
}

} // namespace mpct
