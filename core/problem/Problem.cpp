#include "problem/Problem.h"

#include "base/Machine.h"
#include "expr/ExpressionParser.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mpct {

double Distribution::nominal() const
{
    switch (kind) {
    case Kind::Constant: return a;
    case Kind::Uniform: return 0.5 * (a + b);
    case Kind::Normal: return a;
    case Kind::RelativeNormal: return a;
    }
    return a;
}

double Distribution::spread() const
{
    switch (kind) {
    case Kind::Constant: return 0.0;
    case Kind::Uniform: return b - a;
    case Kind::Normal: return 4.0 * b;
    case Kind::RelativeNormal: return 4.0 * b * std::abs(a);
    }
    return 0.0;
}

double Problem::settleTMax() const { return settle.tMax.value_or(kSettleStepsDefault * tau); }

const char* timeUnitSymbol(TimeUnit unit)
{
    switch (unit) {
    case TimeUnit::Minutes: return "min";
    case TimeUnit::Hours: return "h";
    case TimeUnit::Seconds: break;
    }
    return "s";
}

double Problem::secondsPerTimeUnit() const
{
    switch (timeUnit) {
    case TimeUnit::Minutes: return 60.0;
    case TimeUnit::Hours: return 3600.0;
    case TimeUnit::Seconds: break;
    }
    return 1.0;
}

bool ControlMoves::any() const
{
    const auto positive = [](double w) { return w > 0; };
    const auto finite = [](double r) { return std::isfinite(r); };
    return std::any_of(weight.begin(), weight.end(), positive) || std::any_of(rateMax.begin(), rateMax.end(), finite);
}

int Problem::boundConstraints() const
{
    int n = 0;
    for (const StateBound& b : stateBounds)
        n += (b.min ? 1 : 0) + (b.max ? 1 : 0);
    return n;
}

std::vector<double> Problem::nominalU() const
{
    if (uNom)
        return *uNom;
    std::vector<double> v;
    for (size_t j = 0; j < uMin.size() && j < uMax.size(); ++j)
        v.push_back(0.5 * (uMin[j] + uMax[j]));
    return v;
}

std::vector<double> Problem::firstUPrev() const { return moves.initial ? *moves.initial : nominalU(); }

bool Problem::hasSignals() const
{
    const bool noisy = std::any_of(noise.begin(), noise.end(), [](const Distribution& n) {
        return !(n.kind == Distribution::Kind::Constant && n.a == 0.0);
    });
    return noisy || !d.empty() || steps.count > 0;
}

std::vector<double> Problem::nominalD() const
{
    std::vector<double> v;
    for (const Disturbance& s : disturbances)
        v.push_back(s.nominal);
    return v;
}

std::vector<double> Problem::nominalP() const
{
    std::vector<double> v;
    for (const auto& d : pDist)
        v.push_back(d.nominal());
    return v;
}

std::vector<std::pair<int, double>> Problem::setpointValues(const std::vector<double>& pv,
                                                            const std::vector<double>& qv) const
{
    std::vector<std::pair<int, double>> out;
    auto lookup = [&](const std::string& n) -> double {
        for (size_t i = 0; i < p.size() && i < pv.size(); ++i)
            if (p[i] == n)
                return pv[i];
        for (size_t i = 0; i < q.size() && i < qv.size(); ++i)
            if (q[i] == n)
                return qv[i];
        return std::nan("");
    };
    for (const auto& sp : setpoints) {
        const auto it = std::find(x.begin(), x.end(), sp.name);
        ParseResult r = parseExpression(sp.expr.text, nullptr);
        if (it == x.end() || !r.tree)
            continue;
        out.emplace_back(static_cast<int>(it - x.begin()), evaluate(*r.tree, lookup));
    }
    return out;
}

bool Problem::operator==(const Problem& o) const
{
    return name == o.name && description == o.description && timeUnit == o.timeUnit && tau == o.tau && x == o.x &&
           u == o.u && p == o.p && q == o.q && uMin == o.uMin && uMax == o.uMax && uNom == o.uNom &&
           helpers == o.helpers && ode == o.ode && constraints == o.constraints && stageCost == o.stageCost &&
           terminalCost == o.terminalCost && x0 == o.x0 && pDist == o.pDist && qDist == o.qDist &&
           setpoints == o.setpoints && settle == o.settle && stateBounds == o.stateBounds && moves == o.moves &&
           d == o.d && noise == o.noise && disturbances == o.disturbances && steps == o.steps;
}

std::string modelHash(const Problem& problem)
{
    // Of what the OCP computes, as written: names, helpers, dynamics, constraints, costs and
    // control bounds, move weights and rate limits (not the scenario generator, the name or the comments).
    unsigned long long h = 14695981039346656037ull;
    auto add = [&](const std::string& s) { h = fnv1a64(s + '\x1f', h); };
    for (const auto* names : {&problem.x, &problem.u, &problem.p, &problem.q}) {
        for (const auto& n : *names)
            add(n);
        add("|");
    }
    // The disturbances and the nominal values the controller predicts with (a model without
    // them keeps the hash it had before they existed, so its device profiles stay valid).
    if (!problem.d.empty()) {
        for (const auto& n : problem.d)
            add(n);
        for (double v : problem.nominalD()) {
            char b[32];
            std::snprintf(b, sizeof b, "%.17g", v);
            add(b);
        }
        add("|d");
    }
    for (const auto& e : problem.helpers)
        add(e.name + "=" + e.expr.text);
    for (const auto& e : problem.ode)
        add(e.text);
    for (const auto& e : problem.constraints)
        add(e.name + "=" + e.expr.text);
    add(problem.stageCost.text);
    add(problem.terminalCost.text);
    for (const auto* v : {&problem.uMin, &problem.uMax, &problem.moves.weight, &problem.moves.rateMax})
        for (double d : *v) {
            char b[32];
            std::snprintf(b, sizeof b, "%.17g", d);
            add(b);
        }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", h);
    return hex;
}

} // namespace mpct
