#pragma once
/// \file FailureClassifier.h
/// The learned work order of phase 2 (beyond the paper, its future work): a logistic regression
/// of "this setting is excluded" on the setting and its margins on A0, trained on the verdicts
/// the study has reached so far. It only orders work; nothing is concluded from a prediction.

#include "design/DesignSpace.h"
#include "design/Evaluation.h"

#include <array>
#include <vector>

namespace mpct {

/// What the classifier sees of a setting: its components scaled to [0, 1] by the design bounds
/// (kappa, n_steps, N_pred, n_ctr, rho_f, rho_cstr, max_iter; penalties on a log scale; n_steps
/// runs from 1 to kappa), and its worst indicators on A0 (C_cstr over c_max, C_gamma, C_RT).
struct SettingFeatures {
    static constexpr int kCount = 10;
    std::array<double, kCount> x{};
};

/// The worst indicators of `onA0` (every scenario it ran).
struct A0Margins {
    double worstCCstr = 0.0, worstCGamma = -1e300, worstCRT = -1e300;
    static A0Margins of(const BatchEvaluation& onA0);
};

SettingFeatures featuresOf(const DesignVector& pi, const DesignBounds& bounds, const A0Margins& onA0, double cMax);

/// Logistic regression with a small ridge (the verdicts of a study are often separable, where the
/// plain maximum likelihood has no finite solution), fitted by Newton's method on Eigen: hundreds
/// to thousands of examples of ten features, for which a library classifier would bring nothing
/// but a dependency. Deterministic: the same examples in the same order give the same weights.
class FailureClassifier {
public:
    static constexpr double kRidge = 1e-2; ///< on the weights, not the intercept

    void add(const SettingFeatures& f, bool excluded);
    size_t size() const { return m_examples.size(); }
    /// Maximises the penalised log-likelihood (Newton steps until the step is below 1e-10, at
    /// most 50). Without examples of both kinds the weights stay zero and every probability 1/2.
    void fit();
    /// P(excluded | f) under the last fit.
    double probability(const SettingFeatures& f) const;
    /// Intercept first, then one weight per feature.
    const std::array<double, SettingFeatures::kCount + 1>& weights() const { return m_w; }

private:
    std::vector<std::pair<SettingFeatures, bool>> m_examples;
    std::array<double, SettingFeatures::kCount + 1> m_w{};
};

/// How near a scenario came to failing: the largest of C_cstr / c_max - 1, C_gamma and C_RT, each
/// at most 0 when its condition holds (non-finite ones ignored).
double closestCall(const ScenarioOutcome& s, double cMax);

/// The order in which a wave of phase 2 runs the batches 1..nb-1: those at which the most
/// settings were excluded so far first; among equals, the one whose passing scenarios came
/// closest to failing (`closest[b]`, the largest closestCall seen in batch b), then batch order.
/// Index 0, A0, is not part of phase 2 and ignored; both vectors have one entry per batch.
std::vector<int> learnedBatchOrder(const std::vector<int>& exclusionsAt, const std::vector<double>& closest);

} // namespace mpct
