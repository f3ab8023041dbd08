// Writing a Problem back as a document. Plain string building: the format is small and the
// output must stay readable (one key per line, sections in the order a reader expects).
#include "problem/ProblemReader.h"

#include "base/Escape.h"

#include <sstream>

namespace mpct {

namespace {

std::string quote(const std::string& s) { return tomlString(s); }

std::string num(double d)
{
    std::ostringstream os;
    os.precision(17);
    os << d;
    std::string s = os.str();
    if (s.find_first_of(".eEn") == std::string::npos)
        s += ".0";
    return s;
}

std::string names(const std::vector<std::string>& v)
{
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i)
        s += (i ? ", " : "") + quote(v[i]);
    return s + "]";
}

std::string nums(const std::vector<double>& v)
{
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i)
        s += (i ? ", " : "") + num(v[i]);
    return s + "]";
}

void distributions(std::ostringstream& os, const std::string& key, const std::vector<std::string>& names,
                   const std::vector<Distribution>& d)
{
    if (names.empty())
        return;
    os << "\n[scenario." << key << "]\n";
    for (size_t i = 0; i < names.size(); ++i)
        os << names[i] << " = " << quote(d[i].text) << "\n";
}

} // namespace

std::string writeProblem(const Problem& p)
{
    std::ostringstream os;
    os << "name = " << quote(p.name) << "\n";
    if (!p.description.empty())
        os << "description = " << quote(p.description) << "\n";
    if (p.timeUnit != TimeUnit::Seconds)
        os << "time_unit = \"" << timeUnitSymbol(p.timeUnit) << "\"\n";
    os << "tau = " << num(p.tau) << "\n";
    os << "\n[variables]\n";
    os << "x = " << names(p.x) << "\n";
    os << "u = " << names(p.u) << "\n";
    if (!p.p.empty())
        os << "p = " << names(p.p) << "\n";
    if (!p.q.empty())
        os << "q = " << names(p.q) << "\n";
    os << "\n[controls]\nmin = " << nums(p.uMin) << "\nmax = " << nums(p.uMax) << "\n";
    if (p.uNom)
        os << "nominal = " << nums(*p.uNom) << "\n";
    if (!p.helpers.empty()) {
        os << "\n[let]\n";
        for (const auto& h : p.helpers)
            os << h.name << " = " << quote(h.expr.text) << "\n";
    }
    os << "\n[ode]\n";
    for (size_t i = 0; i < p.x.size(); ++i)
        os << p.x[i] << " = " << quote(p.ode[i].text) << "\n";
    const size_t fromDocument = p.constraints.size() - static_cast<size_t>(p.boundConstraints());
    if (fromDocument > 0) {
        os << "\n[constraints]\n";
        for (size_t i = 0; i < fromDocument; ++i)
            os << p.constraints[i].name << " = " << quote(p.constraints[i].expr.text) << "\n";
    }
    if (!p.stateBounds.empty()) {
        os << "\n[states]\n";
        for (const StateBound& b : p.stateBounds) {
            os << b.state << " = {";
            const char* sep = " ";
            for (const auto& [key, e] : {std::pair{"min", &b.min}, std::pair{"max", &b.max}})
                if (*e) {
                    os << sep << key << " = " << quote((*e)->text);
                    sep = ", ";
                }
            if (b.scale)
                os << sep << "scale = " << num(*b.scale);
            os << " }\n";
        }
    }
    const ControlMoves& mv = p.moves;
    if (mv != ControlMoves{}) {
        os << "\n[moves]\n";
        if (!mv.weight.empty())
            os << "weight = " << nums(mv.weight) << "\n";
        if (!mv.rateMax.empty())
            os << "rate_max = " << nums(mv.rateMax) << "\n";
        if (mv.initial)
            os << "initial = " << nums(*mv.initial) << "\n";
    }
    os << "\n[cost]\nstage = " << quote(p.stageCost.text) << "\nterminal = " << quote(p.terminalCost.text) << "\n";
    if (!p.setpoints.empty()) {
        os << "\n[setpoints]\n";
        for (const auto& sp : p.setpoints)
            os << sp.name << " = " << quote(sp.expr.text) << "\n";
    }
    const SettleSpec& st = p.settle;
    if (st != SettleSpec{}) {
        os << "\n[settle]\n";
        if (st.tMax)
            os << "T_max = " << num(*st.tMax) << "\n";
        if (st.dwell)
            os << "dwell = " << num(*st.dwell) << "\n";
        if (st.rest != SettleSpec{}.rest)
            os << "rest = " << num(st.rest) << "\n";
        if (!st.tolerances.empty()) {
            os << "tolerance = {";
            for (size_t i = 0; i < st.tolerances.size(); ++i)
                os << (i ? ", " : " ") << st.tolerances[i].state << " = " << num(st.tolerances[i].value);
            os << " }\n";
        }
    }
    os << "\n[scenario]\n";
    distributions(os, "x0", p.x, p.x0);
    distributions(os, "p", p.p, p.pDist);
    distributions(os, "q", p.q, p.qDist);
    return os.str();
}

} // namespace mpct
