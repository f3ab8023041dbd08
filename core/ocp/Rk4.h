#pragma once
/// \file Rk4.h
/// One explicit RK4 step of the model's ODE with constant control (plant and prediction).

#include "model/Model.h"

namespace mpct {

/// Scratch for rk4Step, sized once for a model.
struct Rk4Workspace {
    explicit Rk4Workspace(const Model& m);
    std::vector<double> in;   ///< [x | u | p | q]
    std::vector<double> k[4]; ///< [nx] stage slopes
    std::vector<double> x0;   ///< [nx]
    std::vector<double> tape; ///< tape scratch
};

/// Advances `x` [nx] by `h` seconds under control `u` [nu] and parameters `p` [np].
/// Allocation-free.
void rk4Step(const Model& m, double* x, const double* u, const double* p, double h, Rk4Workspace& ws);

} // namespace mpct
