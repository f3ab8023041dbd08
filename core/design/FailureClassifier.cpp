#include "design/FailureClassifier.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace mpct {

A0Margins A0Margins::of(const BatchEvaluation& onA0)
{
    A0Margins m;
    for (const ScenarioOutcome& s : onA0.scenarios) {
        m.worstCCstr = std::max(m.worstCCstr, s.cCstr);
        m.worstCGamma = std::max(m.worstCGamma, s.cGamma);
        m.worstCRT = std::max(m.worstCRT, s.cRT);
    }
    return m;
}

namespace {

double scaled(double v, double lo, double hi) { return hi > lo ? (v - lo) / (hi - lo) : 0.0; }
/// Penalty weights span decades; log10(1 + rho) copes with a lower bound of 0.
double scaledLog(double v, double lo, double hi)
{
    return scaled(std::log10(1.0 + v), std::log10(1.0 + lo), std::log10(1.0 + hi));
}
/// Indicators of a scenario that did not run, or a NaN, must not poison the fit.
double finiteOr(double v, double fallback) { return std::isfinite(v) && std::fabs(v) < 1e6 ? v : fallback; }

} // namespace

SettingFeatures featuresOf(const DesignVector& pi, const DesignBounds& b, const A0Margins& m, double cMax)
{
    SettingFeatures f;
    f.x = {scaled(pi.kappa, b.kappaMin, b.kappaMax),
           scaled(pi.nSteps(), 1, b.kappaMax),
           scaled(pi.N_pred, b.nPredMin, b.nPredMax),
           scaled(pi.n_ctr, b.nCtrMin, b.nPredMax),
           scaledLog(pi.rho_f, b.rhoFMin, b.rhoFMax),
           scaledLog(pi.rho_cstr, b.rhoCstrMin, b.rhoCstrMax),
           scaled(pi.max_iter, b.maxIterMin, b.maxIterMax),
           finiteOr(cMax > 0 ? m.worstCCstr / cMax : m.worstCCstr, 10.0),
           finiteOr(m.worstCGamma, 1.0),
           finiteOr(m.worstCRT, 1.0)};
    return f;
}

void FailureClassifier::add(const SettingFeatures& f, bool excluded) { m_examples.emplace_back(f, excluded); }

void FailureClassifier::fit()
{
    constexpr int p = SettingFeatures::kCount + 1;
    m_w.fill(0.0);
    const auto positives = std::count_if(m_examples.begin(), m_examples.end(), [](const auto& e) { return e.second; });
    if (positives == 0 || positives == static_cast<long>(m_examples.size()))
        return;
    const auto n = static_cast<Eigen::Index>(m_examples.size());
    Eigen::MatrixXd X(n, p);
    Eigen::VectorXd y(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const auto& [f, excluded] = m_examples[static_cast<size_t>(i)];
        X(i, 0) = 1.0;
        for (int j = 0; j < SettingFeatures::kCount; ++j)
            X(i, j + 1) = f.x[static_cast<size_t>(j)];
        y(i) = excluded ? 1.0 : 0.0;
    }
    Eigen::VectorXd ridge = Eigen::VectorXd::Constant(p, kRidge);
    ridge(0) = 0.0;
    Eigen::VectorXd w = Eigen::VectorXd::Zero(p);
    for (int it = 0; it < 50; ++it) {
        Eigen::VectorXd q(n);
        for (Eigen::Index i = 0; i < n; ++i)
            q(i) = 1.0 / (1.0 + std::exp(-X.row(i).dot(w)));
        const Eigen::VectorXd g = X.transpose() * (q - y) + ridge.cwiseProduct(w);
        const Eigen::VectorXd s = q.array() * (1.0 - q.array());
        Eigen::MatrixXd H = X.transpose() * s.asDiagonal() * X;
        H.diagonal() += ridge;
        H.diagonal().array() += 1e-12; // the intercept's row when every example has p(1-p) ~ 0
        const Eigen::VectorXd step = H.ldlt().solve(g);
        w -= step;
        if (!step.allFinite() || step.lpNorm<Eigen::Infinity>() < 1e-10)
            break;
    }
    if (!w.allFinite())
        return;
    for (int j = 0; j < p; ++j)
        m_w[static_cast<size_t>(j)] = w(j);
}

double FailureClassifier::probability(const SettingFeatures& f) const
{
    double z = m_w[0];
    for (int j = 0; j < SettingFeatures::kCount; ++j)
        z += m_w[static_cast<size_t>(j) + 1] * f.x[static_cast<size_t>(j)];
    return 1.0 / (1.0 + std::exp(-z));
}

double closestCall(const ScenarioOutcome& s, double cMax)
{
    const double margins[] = {cMax > 0 ? s.cCstr / cMax - 1.0 : s.cCstr - cMax, s.cGamma, s.cRT};
    double closest = -1e300;
    for (double m : margins)
        if (std::isfinite(m))
            closest = std::max(closest, m);
    return closest;
}

std::vector<int> learnedBatchOrder(const std::vector<int>& exclusionsAt, const std::vector<double>& closest)
{
    std::vector<int> order;
    for (int b = 1; b < static_cast<int>(exclusionsAt.size()); ++b)
        order.push_back(b);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        const auto i = static_cast<size_t>(a), j = static_cast<size_t>(b);
        if (exclusionsAt[i] != exclusionsAt[j])
            return exclusionsAt[i] > exclusionsAt[j];
        return closest[i] > closest[j];
    });
    return order;
}

} // namespace mpct
