#include "sim/Scenario.h"

#include <cmath>

namespace mpct {

namespace {
std::uint64_t splitmix(std::uint64_t& x)
{
    std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}
inline std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
} // namespace

Rng::Rng(std::uint64_t seed)
{
    for (auto& s : m_s)
        s = splitmix(seed);
}

std::uint64_t Rng::next()
{
    const std::uint64_t result = rotl(m_s[1] * 5, 7) * 9;
    const std::uint64_t t = m_s[1] << 17;
    m_s[2] ^= m_s[0];
    m_s[3] ^= m_s[1];
    m_s[1] ^= m_s[2];
    m_s[0] ^= m_s[3];
    m_s[2] ^= t;
    m_s[3] = rotl(m_s[3], 45);
    return result;
}

double Rng::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double Rng::uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

double Rng::normal()
{
    const double u1 = 1.0 - uniform(); // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

int Rng::uniformInt(int lo, int hi)
{
    const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1;
    return lo + static_cast<int>(next() % span);
}

double drawValue(const Distribution& d, Rng& rng)
{
    switch (d.kind) {
    case Distribution::Kind::Constant: return d.a;
    case Distribution::Kind::Uniform: return rng.uniform(d.a, d.b);
    case Distribution::Kind::Normal: return d.a + d.b * rng.normal();
    case Distribution::Kind::RelativeNormal: return d.a * (1.0 + d.b * rng.normal());
    }
    return d.a;
}

Scenario drawScenario(const Problem& problem, Rng& rng)
{
    Scenario s;
    for (const auto& d : problem.x0)
        s.x0.push_back(drawValue(d, rng));
    for (const auto& d : problem.pDist)
        s.p.push_back(drawValue(d, rng));
    for (const auto& d : problem.qDist)
        s.q.push_back(drawValue(d, rng));
    return s;
}

std::uint64_t scenarioSeed(std::uint64_t seed, int i)
{
    return seed * 0x100000001B3ull + static_cast<std::uint64_t>(i);
}

std::vector<Scenario> drawScenarios(const Problem& problem, std::uint64_t seed, int count)
{
    std::vector<Scenario> out;
    for (int i = 0; i < count; ++i) {
        const std::uint64_t s = scenarioSeed(seed, i);
        Rng rng(s);
        out.push_back(drawScenario(problem, rng));
        out.back().seed = s;
    }
    return out;
}

} // namespace mpct
