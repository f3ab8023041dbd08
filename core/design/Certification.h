#pragma once
/// \file Certification.h
/// How many scenarios certify a design (method.md §7, paper Table I). With N_trials candidates and
/// r admitted failures among N scenarios, the chosen setting's failure probability is <= eta
/// with confidence 1 - delta.

#include "base/EnumNames.h"

namespace mpct {

enum class CertificationBound {
    Conservative, ///< N = ceil(K / eta), K = (sqrt(ln(N_trials/delta)) + sqrt(r))^2 (default)
    Paper,        ///< the same with K rounded down to three decimals, as the paper's Table I
    Exact,        ///< smallest N with N_trials * sum_{i<=r} C(N,i) eta^i (1-eta)^(N-i) <= delta
};

template <>
struct EnumNames<CertificationBound> {
    static constexpr const char* what = "certification bound";
    static constexpr std::pair<CertificationBound, const char*> names[] = {
        {CertificationBound::Conservative, "conservative"},
        {CertificationBound::Paper, "paper"},
        {CertificationBound::Exact, "exact"}};
};

/// Scenarios needed for (eta, delta) with `nTrials` candidates and `r` admitted failures.
long scenariosNeeded(int nTrials, double eta, double delta, int r, CertificationBound bound);

/// The smallest eta that `nScenarios` scenarios certify (the inverse of scenariosNeeded).
double certifiedEta(long nScenarios, int nTrials, double delta, int r, CertificationBound bound);

} // namespace mpct
