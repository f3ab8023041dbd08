#include "design/Importance.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mpct {

double componentPosition(const DesignVector& p, int i, const DesignBounds& b)
{
    double v = 0, lo = 0, hi = 1;
    bool log = false;
    switch (i) {
    case kKappa: v = p.kappa, lo = b.kappaMin, hi = b.kappaMax; break;
    case kMu: v = p.mu_d, lo = b.muMin, hi = b.muMax; break;
    case kNPred: v = p.N_pred, lo = b.nPredMin, hi = b.nPredMax; break;
    case kNCtr: v = p.n_ctr, lo = b.nCtrMin, hi = b.nPredMax; break;
    case kRhoF: v = p.rho_f, lo = b.rhoFMin, hi = b.rhoFMax, log = true; break;
    case kRhoCstr: v = p.rho_cstr, lo = b.rhoCstrMin, hi = b.rhoCstrMax, log = true; break;
    case kMaxIter: v = p.max_iter, lo = b.maxIterMin, hi = b.maxIterMax; break;
    default: return NAN;
    }
    if (log && lo > 0 && v > 0) {
        v = std::log(v);
        lo = std::log(lo);
        hi = std::log(hi);
    }
    return hi > lo ? std::clamp((v - lo) / (hi - lo), 0.0, 1.0) : 0.5;
}

namespace {

/// Ranks 1..n, ties sharing their mean rank.
std::vector<double> ranks(const std::vector<double>& v)
{
    std::vector<size_t> order(v.size());
    std::iota(order.begin(), order.end(), size_t{0});
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return v[a] < v[b]; });
    std::vector<double> r(v.size());
    for (size_t i = 0; i < order.size();) {
        size_t j = i;
        while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]])
            ++j;
        const double mean = 0.5 * static_cast<double>(i + j) + 1.0;
        for (size_t k = i; k <= j; ++k)
            r[order[k]] = mean;
        i = j + 1;
    }
    return r;
}

double pearson(const std::vector<double>& a, const std::vector<double>& b)
{
    const double n = static_cast<double>(a.size());
    const double ma = std::accumulate(a.begin(), a.end(), 0.0) / n, mb = std::accumulate(b.begin(), b.end(), 0.0) / n;
    double sab = 0, saa = 0, sbb = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        sab += (a[i] - ma) * (b[i] - mb);
        saa += (a[i] - ma) * (a[i] - ma);
        sbb += (b[i] - mb) * (b[i] - mb);
    }
    return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : NAN;
}

} // namespace

std::array<ComponentImportance, kNumComponents> componentImportance(const std::vector<Candidate>& candidates,
                                                                    const DesignBounds& bounds)
{
    std::array<ComponentImportance, kNumComponents> out;
    std::vector<const Candidate*> admitted, excluded;
    for (const Candidate& c : candidates)
        if (c.status == Candidate::Status::Admissible)
            admitted.push_back(&c);
        else if (c.status == Candidate::Status::Excluded)
            excluded.push_back(&c);
    std::vector<double> cost;
    for (const Candidate* c : admitted)
        cost.push_back(c->meanCost());
    const std::vector<double> costRanks = ranks(cost);
    for (int i = 0; i < kNumComponents; ++i) {
        auto meanPosition = [&](const std::vector<const Candidate*>& set) {
            double s = 0;
            for (const Candidate* c : set)
                s += componentPosition(c->pi, i, bounds);
            return set.empty() ? NAN : s / static_cast<double>(set.size());
        };
        ComponentImportance& o = out[static_cast<size_t>(i)];
        o.admission = meanPosition(admitted) - meanPosition(excluded);
        o.cost = NAN;
        if (admitted.size() >= 3) {
            std::vector<double> at;
            for (const Candidate* c : admitted)
                at.push_back(componentPosition(c->pi, i, bounds));
            o.cost = pearson(ranks(at), costRanks);
        }
    }
    return out;
}

} // namespace mpct
