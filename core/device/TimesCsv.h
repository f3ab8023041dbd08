#pragma once
/// \file TimesCsv.h
/// Solve times measured elsewhere (a target running the exported controller, see replay.c), as
/// CSV: a header naming the columns, then one row per solve. The columns read are those of
/// kTimesColumns, in any order; others (the controls, a time stamp) are ignored. A malformed file
/// is refused with FILE:LINE:COL and the column.

#include "device/Calibration.h"

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace mpct {

/// loop, the work counters of SolveWork, and the measured time in seconds. qp_steps may be absent
/// (files written before the fast solver counted them): then 0.
constexpr const char* kTimesColumns[] = {"loop",
                                         "iterations",
                                         "cost_evaluations",
                                         "gradient_evaluations",
                                         "hessian_evaluations",
                                         "sub_steps",
                                         "steps",
                                         "nz",
                                         "factorisations",
                                         "qp_steps",
                                         "seconds"};
constexpr size_t kOptionalTimesColumn = 9;
static_assert(std::string_view(kTimesColumns[kOptionalTimesColumn]) == "qp_steps");

struct TimesCsvError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

std::vector<TimedSolve> readTimesCsv(const std::string& text, const std::string& fileName);
std::vector<TimedSolve> readTimesCsvFile(const std::string& path);
/// The same format (what `mpctuner calibrate --times-out` writes).
std::string timesToCsv(const std::vector<TimedSolve>& solves);

} // namespace mpct
