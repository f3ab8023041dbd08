#include "sim/Signals.h"

#include <algorithm>
#include <cmath>

namespace mpct {

namespace {

// The streams of a scenario's seed: each signal draws from generators of its own, so that adding
// noise to a document does not change its disturbances, nor a disturbance its set-point steps.
constexpr std::uint64_t kNoise = 0x6E6F697365ull, kDisturbance = 0x6469737475ull, kPiece = 0x7069656365ull,
                        kSteps = 0x7374657073ull;

std::uint64_t mix(std::uint64_t a, std::uint64_t b)
{
    std::uint64_t z = a ^ (b + 0x9E3779B97F4A7C15ull + (a << 6) + (a >> 2));
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

/// The first plant sample at or after time t (the document's unit), for a step of length tau.
long sampleAt(double t, double tau) { return static_cast<long>(std::ceil(t / tau - 1e-9)); }

} // namespace

ScenarioSignals::ScenarioSignals(const Problem& problem, const Scenario& scenario, bool active)
    : m_problem(problem), m_seed(scenario.seed), m_active(active && problem.hasSignals()),
      m_noisy(m_active && !problem.noise.empty())
{
    const double tau = problem.tau;
    for (size_t j = 0; j < problem.disturbances.size(); ++j) {
        const Disturbance& d = problem.disturbances[j];
        Rng rng(mix(mix(m_seed, kDisturbance), j));
        long from = 0;
        double value = d.nominal, period = 0.0;
        if (m_active)
            switch (d.kind) {
            case Disturbance::Kind::Constant: value = drawValue(d.value, rng); break;
            case Disturbance::Kind::Step:
                from = sampleAt(drawValue(d.at, rng), tau);
                value = drawValue(d.value, rng);
                break;
            case Disturbance::Kind::Piecewise: period = std::max(1.0, drawValue(d.period, rng) / tau); break;
            }
        m_from.push_back(from);
        m_value.push_back(value);
        m_period.push_back(period);
    }
    if (m_active && problem.steps.count > 0) {
        Rng rng(mix(m_seed, kSteps));
        double t = 0.0;
        std::vector<double> q = scenario.q;
        for (int s = 0; s < problem.steps.count; ++s) {
            t += drawValue(problem.steps.at, rng);
            for (size_t i = 0; i < q.size() && i < problem.steps.q.size(); ++i)
                if (problem.steps.q[i])
                    q[i] = drawValue(*problem.steps.q[i], rng);
            m_steps.push_back(Step{sampleAt(t, tau), q, true});
        }
    }
    // A disturbance's step restarts the settle rule too, with the q of its time.
    std::vector<Step> all = m_steps;
    for (size_t j = 0; j < problem.disturbances.size(); ++j)
        if (m_active && problem.disturbances[j].kind == Disturbance::Kind::Step && m_from[j] > 0) {
            std::vector<double> q = scenario.q;
            for (const Step& s : m_steps)
                if (s.sample <= m_from[j])
                    q = s.q;
            all.push_back(Step{m_from[j], q, false});
        }
    std::stable_sort(all.begin(), all.end(), [](const Step& a, const Step& b) { return a.sample < b.sample; });
    m_steps = std::move(all);
}

void ScenarioSignals::noise(long sample, double* out) const
{
    const size_t nx = m_problem.x.size();
    std::fill(out, out + nx, 0.0);
    if (!m_noisy)
        return;
    Rng rng(mix(mix(m_seed, kNoise), static_cast<std::uint64_t>(sample)));
    for (size_t i = 0; i < nx; ++i)
        out[i] = drawValue(m_problem.noise[i], rng);
}

void ScenarioSignals::disturbances(long sample, double* out) const
{
    for (size_t j = 0; j < m_problem.disturbances.size(); ++j) {
        const Disturbance& d = m_problem.disturbances[j];
        if (!m_active) {
            out[j] = d.nominal;
            continue;
        }
        switch (d.kind) {
        case Disturbance::Kind::Constant: out[j] = m_value[j]; break;
        case Disturbance::Kind::Step: out[j] = sample >= m_from[j] ? d.nominal + m_value[j] : d.nominal; break;
        case Disturbance::Kind::Piecewise: {
            // the piece this sample lies in, counted in whole samples so that no rounding moves its edges
            const std::uint64_t piece = static_cast<std::uint64_t>(std::floor((sample + 1e-9) / m_period[j]));
            Rng rng(mix(mix(mix(m_seed, kPiece), j), piece));
            out[j] = drawValue(d.value, rng);
            break;
        }
        }
    }
}

} // namespace mpct
