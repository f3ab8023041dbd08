#include "solver/DeviceProfile.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace mpct {

namespace {
void check(double v, ProfileRange r, const std::string& field, const char* unit = "")
{
    if (std::isfinite(v) && v >= r.lo && v <= r.hi)
        return;
    char b[160];
    std::snprintf(b, sizeof b, ": must be in [%g, %g]%s, got %g", r.lo, r.hi, unit, v);
    throw std::invalid_argument(field + b);
}
} // namespace

void DeviceProfile::validate() const
{
    const auto c = costs.asArray();
    for (int i = 0; i < ModelClock::kTerms; ++i)
        check(c[static_cast<size_t>(i)], kProfileCostRange, std::string("costs.") + ModelClock::kTermNames[i], " s");
    check(margin, kProfileMarginRange, "margin");
    const ProfileValidation& v = validation;
    check(v.solves, kProfileCountRange, "validation.solves");
    check(v.closedLoops, kProfileCountRange, "validation.closed_loops");
    for (const auto& [value, name] : {std::pair{v.solveMedianError, "solve_median_error"},
                                      {v.solveP95Error, "solve_p95_error"},
                                      {v.worstMedianError, "worst_median_error"},
                                      {v.worstP95Error, "worst_p95_error"},
                                      {v.worstRatioMedian, "worst_ratio_median"},
                                      {v.worstRatioP95, "worst_ratio_p95"},
                                      {v.worstRatioP99, "worst_ratio_p99"},
                                      {v.worstRatioMax, "worst_ratio_max"}})
        check(value, kProfileErrorRange, std::string("validation.") + name);
    check(v.coverage, kProfileCoverageRange, "validation.coverage");
    if (modelHash.empty())
        throw std::invalid_argument("model_hash: missing");
}

std::string DeviceProfile::summary() const
{
    char m[32];
    std::snprintf(m, sizeof m, "%.3f", margin);
    return "'" + name + "' (" + toString(solver) + " solver, margin " + m + ", " + source + ", " + date + ")";
}

} // namespace mpct
