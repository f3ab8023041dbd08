#pragma once
/// \file NonFinite.h
/// Why a problem's functions are not finite at a point, in the document's words: the expression,
/// the operation and its argument ("cost.stage: sqrt(max(h, 0)) at h = 0: the derivative of sqrt
/// at 0 is not finite"). A numerical failure of a closed loop says it beside the solver's message.

#include "problem/Problem.h"

#include <string>
#include <vector>

namespace mpct {

/// The first operation of the ODE, the stage cost, the constraints or the terminal penalty (in
/// that order, helpers as they are used) whose value, or whose derivative in its argument, is not
/// finite at the state x [nx], control u [nu], parameters p [np], disturbances d [nd] and task q
/// [nq]; empty when every one is finite there (the failure then arose inside the prediction).
std::string explainNonFinite(const Problem& problem, const std::vector<double>& x, const std::vector<double>& u,
                             const std::vector<double>& p, const std::vector<double>& d, const std::vector<double>& q);

} // namespace mpct
