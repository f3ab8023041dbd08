#pragma once
/// \file Importance.h
/// Which components of pi decided a study, from its own outcomes (the workbench's Importance tab,
/// as Optuna's parameter-importance view): for each component, how far apart the admissible and
/// the excluded settings lie, and how the admissible settings' cost follows it. Two plain
/// statistics, each readable off the parallel coordinates, rather than a fitted model's weights.

#include "design/Candidate.h"
#include "design/DesignSpace.h"

#include <array>
#include <vector>

namespace mpct {

struct ComponentImportance {
    /// The admissible settings' mean position minus the excluded ones', a position being where
    /// the component lies between its bounds (0 lower, 1 upper; penalties on a log scale): in
    /// [-1, 1], > 0 when admission favours large values. NaN without both kinds.
    double admission = 0.0;
    /// Spearman's rank correlation of the component with the mean cost over the admissible
    /// settings: in [-1, 1], > 0 when larger values cost more. NaN with fewer than 3 admissible
    /// settings, or when the component or the cost does not vary among them.
    double cost = 0.0;
};

/// Where component `i` of `pi` lies between its bounds, 0 to 1 (log for rho_f and rho_cstr when
/// both bounds are positive; n_ctr's upper bound is N_pred's).
double componentPosition(const DesignVector& pi, int i, const DesignBounds& bounds);

/// The importance of each component over the decided candidates (admissible or excluded).
std::array<ComponentImportance, kNumComponents> componentImportance(const std::vector<Candidate>& candidates,
                                                                    const DesignBounds& bounds);

} // namespace mpct
