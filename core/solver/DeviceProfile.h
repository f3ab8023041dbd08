#pragma once
/// \file DeviceProfile.h
/// A device profile (method.md §8): the model clock's costs fitted to measurements of one
/// machine or target running one solver on one model, with the margin that makes the modelled
/// worst solve of a closed loop an upper bound of the measured one. With a profile, a study's
/// real-time verdicts are a function of (problem, setting, scenario, profile): the same on every
/// machine and under any load. Made by device/Calibration.h, read and written as TOML by
/// device/ProfileFile.h.

#include "solver/Clock.h"
#include "solver/Solver.h"

#include <string>

namespace mpct {

/// How well a profile predicts solves it was not fitted to.
struct ProfileValidation {
    int solves = 0;                                     ///< held-out solves
    int closedLoops = 0;                                ///< held-out closed loops
    double solveMedianError = 0.0, solveP95Error = 0.0; ///< |predicted - measured| / measured, per solve
    double worstMedianError = 0.0, worstP95Error = 0.0; ///< the same for each closed loop's worst solve
    /// Measured over margin-free predicted worst solve of the held-out closed loops: median, 95th
    /// and 99th percentile, largest.
    double worstRatioMedian = 0.0, worstRatioP95 = 0.0, worstRatioP99 = 0.0, worstRatioMax = 0.0;
    /// Share of the held-out closed loops whose worst solve is at or below margin x predicted.
    double coverage = 0.0;
    bool operator==(const ProfileValidation&) const = default;
};

/// The one range of each field of a profile, for its TOML reader, its JSON codec and validate():
/// whatever one accepts the others read back. Closed intervals.
struct ProfileRange {
    double lo, hi;
};
constexpr ProfileRange kProfileCostRange{0.0, 1e3};     ///< s, each cost
constexpr ProfileRange kProfileMarginRange{1.0, 1e3};   ///< the margin
constexpr ProfileRange kProfileCountRange{0.0, 1e9};    ///< validation: solves, closed loops
constexpr ProfileRange kProfileErrorRange{0.0, 1e9};    ///< validation: relative errors and ratios
constexpr ProfileRange kProfileCoverageRange{0.0, 1.0}; ///< validation: a share

struct DeviceProfile {
    std::string name;      ///< the user's name for the device
    std::string processor; ///< where the times were measured
    std::string date;      ///< ISO 8601 UTC
    std::string source;    ///< how: "this machine, thread CPU time" or "times from FILE"
    SolverKind solver = SolverKind::Fast;
    std::string modelHash; ///< Model::hash() of the model it was fitted for
    ModelClock::Costs costs;
    double margin = 1.0; ///< >= 1: charged time = margin x predicted
    ProfileValidation validation;

    /// Throws std::invalid_argument naming the field when one is outside its range above (or not
    /// finite), or the model hash is missing.
    void validate() const;
    /// "'NAME' (fast solver, margin 1.23, measured on ... DATE)": what reports say.
    std::string summary() const;
    bool operator==(const DeviceProfile&) const = default;
};

} // namespace mpct
