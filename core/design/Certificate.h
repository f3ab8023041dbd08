#pragma once
/// \file Certificate.h
/// The certificate a finished study supports, in the words every place that states it uses (the
/// report, the JSON, the workbench): what each admissible setting passed, under which conditions
/// and over which duration, and the probability statement of method.md §7.

#include "design/Study.h"

#include <string>

namespace mpct {

/// "every admissible setting passed all 300 scenarios (each closed loop settled by T_max = 10 s
/// (...), ...); with confidence 0.999, its failure probability is <= 0.03838 (conservative bound,
/// N_trials = 100, r = 0)". Empty when nothing is admissible.
std::string certificateStatement(const Problem& problem, const StudyOptions& options,
                                 const std::vector<Candidate>& candidates);
/// The same as a phrase, for a client to render in its language (empty when nothing is admissible).
Phrase certificatePhrase(const Problem& problem, const StudyOptions& options, const std::vector<Candidate>& candidates);

} // namespace mpct
