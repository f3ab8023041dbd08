#pragma once
/// \file Differences.h
/// What two studies' options differ in, named as their stored (JSON) forms name them, so that a
/// comparison counts every option the project file keeps and no list of fields is written twice.

#include "design/Study.h"

#include <string>
#include <vector>

namespace mpct::codec {

/// One line per option that differs, by name in alphabetical order: "evaluation.solver: fast / ipopt",
/// "bounds.N_pred_max: 25 / 40"; device profiles are named by their names. Empty when equal.
std::vector<std::string> differences(const StudyOptions& a, const StudyOptions& b);

} // namespace mpct::codec
