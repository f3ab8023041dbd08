#pragma once
/// \file StudyReport.h
/// The textual and JSON report of a finished (or interrupted) study.

#include "design/Study.h"
#include "problem/Problem.h"

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>

namespace mpct::cli {

struct StudyReport {
    const Problem& problem;
    const StudyOptions& options;
    const StudyResult& result;
    double wallSeconds = 0.0;
    double solverSeconds = 0.0; ///< summed over workers
    int jobs = 1;
    std::string workers = "job"; ///< what `jobs` counts
    /// Set for a study on other processes that measured them (MPI): the report's "execution".
    nlohmann::json execution;

    void print(std::ostream& os) const;
    std::string json() const;
};

} // namespace mpct::cli
