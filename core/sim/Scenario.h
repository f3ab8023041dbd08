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
    /// The seed of its signals (sim/Signals.h): noise, disturbances, set-point steps. A drawn
    /// scenario's is the seed its x0, p and q came from (scenarioSeed), stored nowhere else.
    std::uint64_t seed = 0;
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

/// One value drawn from `d`.
double drawValue(const Distribution& d, Rng& rng);

/// Draws one scenario's x0, p and q.
Scenario drawScenario(const Problem& problem, Rng& rng);

/// The seed of the i-th scenario of the stream `seed`: what its x0, p and q are drawn from, and its
/// signals' seed.
std::uint64_t scenarioSeed(std::uint64_t seed, int i);

/// `count` scenarios from `seed` (the i-th depends only on seed and i).
std::vector<Scenario> drawScenarios(const Problem& problem, std::uint64_t seed, int count);

} // namespace mpct
