#pragma once
/// \file DesignSpace.h
/// The search space of the design algorithm (method.md §2, §3): bounds on every component of pi,
/// the shape vector sigma, and the map (sigma, alpha) -> pi.

#include "ocp/DesignVector.h"
#include "sim/Scenario.h"

#include <array>
#include <string>
#include <vector>

namespace mpct {

/// Bounds of the design vector, defaults from the paper's Table II and the reference package.
struct DesignBounds {
    int kappaMin = 1, kappaMax = 10;
    double muMin = 0.0, muMax = 1.0;
    int nPredMin = 5, nPredMax = 25;
    int nCtrMin = 3;
    double rhoFMin = 1.0, rhoFMax = 1e3;
    double rhoCstrMin = 1e3, rhoCstrMax = 1e7;
    int maxIterMin = 5, maxIterMax = 20;
    int sigmaMax = 10;
    /// Interpolate rho_f and rho_cstr on a log scale (beyond the paper; off reproduces it).
    bool logPenalties = false;

    /// What cannot be studied, component by component, in component order (empty: nothing).
    std::vector<struct BoundsIssue> issues() const;
    /// Throws std::invalid_argument naming the first inconsistent bound (issues().front()).
    void validate() const;
    bool operator==(const DesignBounds&) const = default;
};

/// One bound of DesignBounds that cannot be studied. The kind lets a view say it in its own words
/// and mark the component; `message` is the core's sentence (what validate() throws, after
/// "design bounds: ").
struct BoundsIssue {
    enum class Kind {
        Crossed,               ///< the lower bound is above the upper bound
        OutOfRange,            ///< a bound outside what the search can take (or not finite)
        LogScaleNeedsPositive, ///< log-scale penalties with a lower bound <= 0
    };
    Kind kind = Kind::OutOfRange;
    int component = -1; ///< Component index; -1 for sigma_max
    std::string message;
};

/// Index of each component in Sigma.
enum Component { kKappa, kMu, kNPred, kNCtr, kRhoF, kRhoCstr, kMaxIter, kNumComponents };
const char* componentName(int i);

/// One shape integer per component, each in {-sigma_max..-1, 1..sigma_max}.
using Sigma = std::array<int, kNumComponents>;

Sigma sampleSigma(Rng& rng, int sigmaMax);
std::string toString(const Sigma& s);

/// phi_s(a) = a^s for s > 0, a^(1/|s|) for s < 0, a in [0, 1].
double phi(int s, double a);

/// pi(alpha) for shape sigma (method.md §3): type (+) components rise from lo to hi with alpha,
/// kappa (type (-)) falls; integers truncated toward zero; n_ctr from n_ctr_min up to N_pred.
DesignVector piOf(const Sigma& sigma, double alpha, const DesignBounds& b);

} // namespace mpct
