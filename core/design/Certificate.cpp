#include "design/Certificate.h"

namespace mpct {

Phrase certificatePhrase(const Problem& problem, const StudyOptions& o, const std::vector<Candidate>& candidates)
{
    if (admissibleByCost(candidates).empty())
        return {};
    const long scenarios = static_cast<long>(o.nBatches) * o.batchSize;
    const int trials = certificateTrials(o, candidates);
    const double eta = certifiedEta(scenarios, trials, o.delta, o.admittedFailures, o.certification);
    Phrase bound;
    switch (o.certification) {
    case CertificationBound::Conservative: bound = Phrase(MPCT_PHRASE("Phrase", "conservative")); break;
    case CertificationBound::Exact: bound = Phrase(MPCT_PHRASE("Phrase", "exact")); break;
    case CertificationBound::Paper: bound = Phrase(MPCT_PHRASE("Phrase", "paper")); break;
    }
    const Phrase why = trials > o.nTrials ? Phrase(MPCT_PHRASE("Phrase", ": every setting that entered phase 2 (the "
                                                                         "front search certifies several per sigma) "
                                                                         "and each sigma that gave none"))
                                          : Phrase();
    return Phrase(MPCT_PHRASE("Phrase",
                              "every admissible setting passed all %1 scenarios (%2); with confidence %3, its "
                              "failure probability is <= %4 (%5 bound, N_trials = %6%7, r = %8)"))
        .integer(scenarios)
        .phrase(conditionsPhrase(problem, o.eval.sim))
        .number(1 - o.delta, 6)
        .number(eta, 4)
        .phrase(bound)
        .integer(trials)
        .phrase(why)
        .integer(o.admittedFailures);
}

std::string certificateStatement(const Problem& problem, const StudyOptions& o,
                                 const std::vector<Candidate>& candidates)
{
    return render(certificatePhrase(problem, o, candidates));
}

} // namespace mpct
