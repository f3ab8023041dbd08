#pragma once
/// \file StudyReport.h
/// The textual and JSON report of a finished (or interrupted) study.

#include "design/Study.h"
#include "problem/Problem.h"

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>
#include <utility>
#include <vector>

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

private:
    /// Each distinct admissible setting with how many candidates reached it (distinctSettings).
    using Distinct = std::vector<std::pair<const Candidate*, int>>;
    void printConditions(std::ostream& os, int n) const;
    void printAdmissible(std::ostream& os, const std::vector<const Candidate*>& adm, const Distinct& distinct,
                         int n) const;
    void printFront(std::ostream& os, const std::vector<const Candidate*>& adm) const;
    void printExclusions(std::ostream& os) const;
    void printNotes(std::ostream& os, const std::vector<const Candidate*>& adm, const Distinct& distinct) const;
    /// The certificate, or why there is none, then what the study cost.
    void printVerdict(std::ostream& os, const std::vector<const Candidate*>& adm, int n) const;
};

} // namespace mpct::cli
