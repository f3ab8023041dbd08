#include "problem/Problem.h"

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

std::vector<double> Problem::nominalP() const
{
    std::vector<double> v;
    for (const auto& d : pDist)
        v.push_back(d.nominal());
    return v;
}

bool Problem::operator==(const Problem& o) const
{
    return name == o.name && description == o.description && tau == o.tau && x == o.x &&
           u == o.u && p == o.p && q == o.q && uMin == o.uMin && uMax == o.uMax &&
           uNom == o.uNom && helpers == o.helpers && ode == o.ode &&
           constraints == o.constraints && stageCost == o.stageCost &&
           terminalCost == o.terminalCost && x0 == o.x0 && pDist == o.pDist && qDist == o.qDist;
}

} // namespace mpct
