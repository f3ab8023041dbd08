#pragma once
/// \file Signals.h
/// What the plant and the sensor meet in one scenario beyond the controller's model (method.md §5,
/// "The loop as deployed"): the noise added to each measured state, the signal of each disturbance
/// input, and the steps of the task parameters q. A function of the problem and the scenario's
/// seed alone, indexed by plant sample, so that every setting of a study meets the same signals
/// at the same times and a loop continued past its certified part meets what follows.

#include "sim/Scenario.h"

#include <vector>

namespace mpct {

class ScenarioSignals {
public:
    /// What the long run restarts its settle rule at (method.md §5): a set-point step, from plant
    /// sample `sample` on the task parameters are `q`; or a disturbance's step (q unchanged).
    struct Step {
        long sample = 0;
        std::vector<double> q; ///< [nq]
        bool setpoint = true;  ///< a set-point step (the loop must have settled before it)
    };

    /// The signals of `scenario`; with `active` false (the paper's loop) none: no noise, the
    /// disturbances at their nominal values, q constant.
    ScenarioSignals(const Problem& problem, const Scenario& scenario, bool active);

    bool active() const { return m_active; }
    bool noisy() const { return m_noisy; }
    /// [nx] the noise added to the state measured at plant sample `sample` (zeros without noise).
    void noise(long sample, double* out) const;
    /// [nd] the disturbances over the plant step that starts at `sample`.
    void disturbances(long sample, double* out) const;
    /// The set-point steps and the disturbances' steps after t = 0, in time order (empty without).
    const std::vector<Step>& steps() const { return m_steps; }

private:
    const Problem& m_problem;
    const std::uint64_t m_seed;
    const bool m_active, m_noisy;
    /// Per disturbance: Step's first sample and size, Constant's value, Piecewise's period [samples].
    std::vector<long> m_from;
    std::vector<double> m_value, m_period;
    std::vector<Step> m_steps;
};

} // namespace mpct
