#include "design/DesignSpace.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mpct {

std::vector<BoundsIssue> DesignBounds::issues() const
{
    std::vector<BoundsIssue> out;
    using Kind = BoundsIssue::Kind;
    // One component's pair: its lowest and highest allowed values, and the sentence that says so.
    auto pair = [&](int c, double lo, double hi, double floor, double ceiling, const char* need) {
        if (!std::isfinite(lo) || !std::isfinite(hi) || lo < floor || hi > ceiling)
            out.push_back({Kind::OutOfRange, c, need});
        else if (lo > hi)
            out.push_back({Kind::Crossed, c, need});
        else
            return true;
        return false;
    };
    const double inf = HUGE_VAL;
    pair(kKappa, kappaMin, kappaMax, 1, kMaxKappa, "need 1 <= kappa_min <= kappa_max <= 1000");
    pair(kMu, muMin, muMax, 0, 1, "need 0 <= mu_min <= mu_max <= 1");
    pair(kNPred, nPredMin, nPredMax, 1, kMaxNPred, "need 1 <= N_pred_min <= N_pred_max <= 10000");
    pair(kNCtr, nCtrMin, nCtrMin, 1, kMaxNCtr, "need 1 <= n_ctr_min <= 1000");
    const char* positive = "log-scale penalties need positive lower bounds";
    if (pair(kRhoF, rhoFMin, rhoFMax, 0, inf, "need 0 <= rho_f_min <= rho_f_max, finite") && logPenalties &&
        rhoFMin <= 0)
        out.push_back({Kind::LogScaleNeedsPositive, kRhoF, positive});
    if (pair(kRhoCstr, rhoCstrMin, rhoCstrMax, 0, inf, "need 0 <= rho_cstr_min <= rho_cstr_max, finite") &&
        logPenalties && rhoCstrMin <= 0)
        out.push_back({Kind::LogScaleNeedsPositive, kRhoCstr, positive});
    pair(kMaxIter, maxIterMin, maxIterMax, 1, kMaxMaxIter, "need 1 <= max_iter_min <= max_iter_max <= 100000");
    pair(-1, sigmaMax, sigmaMax, 1, 1000, "need 1 <= sigma_max <= 1000");
    return out;
}

void DesignBounds::validate() const
{
    const std::vector<BoundsIssue> all = issues();
    if (!all.empty())
        throw std::invalid_argument("design bounds: " + all.front().message);
}

const char* componentName(int i)
{
    static const char* names[] = {"kappa", "mu_d", "N_pred", "n_ctr", "rho_f", "rho_cstr", "max_iter"};
    return i >= 0 && i < kNumComponents ? names[i] : "?";
}

Sigma sampleSigma(Rng& rng, int sigmaMax)
{
    Sigma s{};
    for (int& v : s) {
        const int k = rng.uniformInt(0, 2 * sigmaMax - 1); // 2*sigma_max equally likely values
        v = k < sigmaMax ? -(k + 1) : k - sigmaMax + 1;
    }
    return s;
}

std::string toString(const Sigma& s)
{
    std::ostringstream os;
    os << "(";
    for (size_t i = 0; i < s.size(); ++i)
        os << (i ? "," : "") << s[i];
    os << ")";
    return os.str();
}

double phi(int s, double a)
{
    if (a <= 0.0)
        return 0.0;
    if (a >= 1.0)
        return 1.0;
    return s > 0 ? std::pow(a, s) : std::pow(a, 1.0 / -s);
}

namespace {
double rise(double lo, double hi, double f) { return lo + f * (hi - lo); }
double riseLog(double lo, double hi, double f) { return std::exp(std::log(lo) + f * (std::log(hi) - std::log(lo))); }
int trunc(double v) { return static_cast<int>(v); } // toward zero, as the reference package
} // namespace

DesignVector piOf(const Sigma& s, double a, const DesignBounds& b)
{
    DesignVector pi;
    pi.kappa = trunc(b.kappaMax - phi(s[kKappa], a) * (b.kappaMax - b.kappaMin));
    pi.mu_d = rise(b.muMin, b.muMax, phi(s[kMu], a));
    pi.N_pred = trunc(rise(b.nPredMin, b.nPredMax, phi(s[kNPred], a)));
    pi.n_ctr =
        std::min(pi.N_pred, b.nCtrMin + static_cast<int>(std::floor(phi(s[kNCtr], a) * (pi.N_pred - b.nCtrMin))));
    pi.n_ctr = std::max(1, pi.n_ctr);
    const double fF = phi(s[kRhoF], a), fC = phi(s[kRhoCstr], a);
    pi.rho_f = b.logPenalties ? riseLog(b.rhoFMin, b.rhoFMax, fF) : rise(b.rhoFMin, b.rhoFMax, fF);
    pi.rho_cstr = b.logPenalties ? riseLog(b.rhoCstrMin, b.rhoCstrMax, fC) : rise(b.rhoCstrMin, b.rhoCstrMax, fC);
    pi.max_iter = trunc(rise(b.maxIterMin, b.maxIterMax, phi(s[kMaxIter], a)));
    return pi;
}

} // namespace mpct
