#include "solver/DeviceProfile.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace mpct {

void DeviceProfile::validate() const
{
    const auto c = costs.asArray();
    for (int i = 0; i < ModelClock::kTerms; ++i) {
        const double v = c[static_cast<size_t>(i)];
        if (!(std::isfinite(v) && v >= 0 && v < 1e3))
            throw std::invalid_argument(std::string("costs.") + ModelClock::kTermNames[i] +
                                        ": must be a time in [0, 1000) s, got " + std::to_string(v));
    }
    if (!(std::isfinite(margin) && margin >= 1 && margin <= 1000))
        throw std::invalid_argument("margin: must be in [1, 1000], got " + std::to_string(margin));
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
