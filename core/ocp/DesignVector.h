#pragma once
/// \file DesignVector.h
/// One NMPC setting pi (method.md §2) and the quantities derived from it.

#include <string>

namespace mpct {

/// The largest settings there are (far beyond real ones: kappa 10, N_pred 25, max_iter 20), so
/// that a setting read from anywhere fits in memory and time.
constexpr int kMaxKappa = 1000;
constexpr int kMaxNPred = 10000;
constexpr int kMaxNCtr = 1000;
constexpr int kMaxMaxIter = 100000;

struct DesignVector {
    int kappa = 1;         ///< control updating period tau_u = kappa * tau
    double mu_d = 0.0;     ///< prediction precision in [0, 1]
    int N_pred = 10;       ///< prediction horizon in updating periods
    int n_ctr = 3;         ///< number of control decision instants
    double rho_f = 1.0;    ///< terminal penalty weight
    double rho_cstr = 1e3; ///< soft-constraint penalty weight
    int max_iter = 10;     ///< solver iteration limit per updating instant

    /// RK4 sub-steps per prediction step: ceil(1 + mu_d * (kappa - 1)).
    int nSteps() const;
    double tauU(double tau) const { return kappa * tau; }
    double tPred(double tau) const { return N_pred * tauU(tau); }

    /// "kappa=2,mu_d=0.5,..." (the format `mpctuner simulate --setting` reads).
    std::string str() const;
    /// Parses the format of str(): all seven keys, once each. Throws std::invalid_argument naming
    /// the offending key or value, or the missing keys.
    static DesignVector parse(const std::string& text);
    /// Throws std::invalid_argument unless every component is in its domain.
    void validate() const;

    bool operator==(const DesignVector&) const = default;
};

} // namespace mpct
