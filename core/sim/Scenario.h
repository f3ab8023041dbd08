#pragma once
/// \file Scenario.h
/// One closed-loop experiment (x0, p, q), and its seeded, reproducible generation from the
/// problem's declarative distributions.

#include "problem/Problem.h"

#include <cstdint>
#include <vector>

namespace mpct {

struct Scenario {
    std::vector<double> x0; ///< [nx]
    std::vector<double> p;  ///< [np] the plant's parameters
    std::vector<double> q;  ///< [nq]
    bool operator==(const Scenario&) const = default;
};

/// A small, fully specified generator (splitmix64 seeding a xoshiro256**), so that the same
/// seed gives the same scenarios with every compiler and standard library.
class Rng {
public:
    explicit Rng(std::uint64_t seed);
    std::uint64_t next();
    double uniform(); ///< [0, 1)
    double uniform(double lo, double hi);
    double normal();                ///< standard normal (Box-Muller, no caching)
    int uniformInt(int lo, int hi); ///< inclusive

private:
    std::uint64_t m_s[4];
};

/// Draws one scenario.
Scenario drawScenario(const Problem& problem, Rng& rng);

/// `count` scenarios from `seed` (the i-th depends only on seed and i).
std::vector<Scenario> drawScenarios(const Problem& problem, std::uint64_t seed, int count);

} // namespace mpct
