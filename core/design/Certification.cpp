#include "design/Certification.h"

#include <cmath>
#include <stdexcept>

namespace mpct {

namespace {

void check(int nTrials, double eta, double delta, int r)
{
    if (nTrials < 1)
        throw std::invalid_argument("certification: N_trials must be >= 1");
    if (!(eta > 0 && eta < 1))
        throw std::invalid_argument("certification: eta must be in (0, 1)");
    if (!(delta > 0 && delta < 1))
        throw std::invalid_argument("certification: delta must be in (0, 1)");
    if (r < 0)
        throw std::invalid_argument("certification: the number of admitted failures must be >= 0");
}

double kValue(int nTrials, double delta, int r)
{
    const double k = std::sqrt(std::log(nTrials / delta)) + std::sqrt(static_cast<double>(r));
    return k * k;
}

/// log of N_trials * P[Binomial(N, eta) <= r].
double logTail(long N, int nTrials, double eta, int r)
{
    double acc = -INFINITY;
    double logC = 0.0; // log C(N, 0)
    for (int i = 0; i <= r && i <= N; ++i) {
        if (i > 0)
            logC += std::log(static_cast<double>(N - i + 1)) - std::log(static_cast<double>(i));
        const double t = logC + i * std::log(eta) + (N - i) * std::log1p(-eta);
        acc = std::max(acc, t) + std::log1p(std::exp(-std::fabs(acc - t)));
    }
    return std::log(static_cast<double>(nTrials)) + acc;
}

} // namespace

long scenariosNeeded(int nTrials, double eta, double delta, int r, CertificationBound bound)
{
    check(nTrials, eta, delta, r);
    if (bound == CertificationBound::Exact) {
        const double target = std::log(delta);
        long lo = r, hi = std::max<long>(r + 1, 1);
        while (logTail(hi, nTrials, eta, r) > target)
            hi *= 2;
        while (lo + 1 < hi) { // invariant: tail(lo) > delta >= tail(hi)
            const long mid = lo + (hi - lo) / 2;
            if (logTail(mid, nTrials, eta, r) > target)
                lo = mid;
            else
                hi = mid;
        }
        return hi;
    }
    double K = kValue(nTrials, delta, r);
    if (bound == CertificationBound::Paper) {
        // Rounded down to three decimals, then the ratio taken in thousandths so that, e.g.,
        // 13.164 / 0.001 is exactly 13164 and not 13164.000000000002.
        const double Kmilli = std::floor(K * 1000.0);
        const double ratio = Kmilli / (eta * 1000.0);
        return static_cast<long>(std::ceil(ratio - 1e-9 * ratio));
    }
    return static_cast<long>(std::ceil(K / eta));
}

double certifiedEta(long nScenarios, int nTrials, double delta, int r, CertificationBound bound)
{
    check(nTrials, 0.5, delta, r);
    if (nScenarios <= r)
        return 1.0;
    if (bound != CertificationBound::Exact) {
        double K = kValue(nTrials, delta, r);
        if (bound == CertificationBound::Paper)
            K = std::floor(K * 1000.0) / 1000.0;
        return std::min(1.0, K / static_cast<double>(nScenarios));
    }
    double lo = 0.0, hi = 1.0; // tail decreasing in eta^-1: find smallest eta with tail <= delta
    if (logTail(nScenarios, nTrials, 1.0 - 1e-12, r) > std::log(delta))
        return 1.0;
    for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (logTail(nScenarios, nTrials, mid, r) <= std::log(delta))
            hi = mid;
        else
            lo = mid;
    }
    return hi;
}

} // namespace mpct
