// The learned work order of phase 2: the classifier against its optimality conditions and cases
// with a known ranking, the batch order by hand, and studies on fake evaluators whose answer is
// known: the learned order certifies exactly what the paper's order certifies, with the same
// indicators, and saves the closed loops a hand count says it saves.
#include "design/FailureClassifier.h"
#include "design/Study.h"

#include "FakeEvaluation.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstring>
#include <functional>
#include <set>

using namespace mpct;
using mpct::test::ok;
using mpct::test::runBatch;

namespace {

SettingFeatures features(std::initializer_list<double> x)
{
    SettingFeatures f;
    size_t i = 0;
    for (double v : x)
        f.x[i++] = v;
    return f;
}

/// Decides each scenario from the setting, the batch and the scenario; records every request.
struct Fake final : Evaluator {
    std::function<ScenarioOutcome(const DesignVector&, int, int)> decide;
    std::vector<EvalRequest> calls;
    int batchSize = 4;

    BatchEvaluation evaluate(const EvalRequest& r, const std::function<bool()>& = {}) override
    {
        calls.push_back(r);
        return runBatch(r.mode, batchSize, [&](int s) { return decide(r.pi, r.batch, s); });
    }
};

/// Cancels the study once `after` evaluations have run.
struct CancelAfter final : StudyObserver {
    int after = 0, seen = 0;
    void evaluated(const EvalRequest&, const BatchEvaluation&) override { ++seen; }
    bool cancelRequested() override { return seen >= after; }
};

StudyResult run(StudyOptions o, const std::vector<Sigma>& sigmas, Fake& fake, WorkOrder order,
                EvaluationCache* cache = nullptr, StudyObserver* obs = nullptr)
{
    o.workOrder = order;
    SerialExecutor ex(fake);
    EvaluationCache own;
    return runStudy(o, sigmas, ex, cache ? *cache : own, obs);
}

/// Twenty candidates that differ only in sigma_rho_f (rho_f = alpha^(j+1)); real time iff
/// kappa >= 5, so alpha_hat = 0.5 for all (the PhaseTwo bookkeeping test's construction).
/// Candidate j fails a constraint in batch 5, scenario 2, when j % 3 == 1: seven of them.
struct HandCount {
    std::vector<Sigma> sigmas;
    StudyOptions options;
    std::function<ScenarioOutcome(const DesignVector&, int, int)> decide = [](const DesignVector& pi, int b, int s) {
        bool failing = false;
        for (int j = 1; j < 20; j += 3)
            failing = failing || std::fabs(pi.rho_f - std::pow(0.5, j + 1)) < 1e-15;
        // Costs whose sum depends on the order of the additions.
        ScenarioOutcome o = ok(0.1 * (b + 1) + 1e-3 * s + pi.rho_f / 3.0);
        o.realTime = pi.kappa >= 5;
        o.constraints = !(failing && b == 5 && s == 2);
        return o;
    };
    HandCount()
    {
        for (int j = 0; j < 20; ++j) {
            Sigma s;
            s.fill(1);
            s[kRhoF] = j + 1;
            sigmas.push_back(s);
        }
        options.nTrials = 20;
        options.nBatches = 7;
        options.batchSize = 4;
        options.eps = 0.1;
        options.bounds.rhoFMin = 0.0;
        options.bounds.rhoFMax = 1.0;
    }
};

/// A serial executor that says it has `n` workers, and notes the largest round of phase 2 (the
/// batches after A0) it was given.
struct Wide final : Executor {
    Wide(Evaluator& e, int n) : serial(e), n(n) {}
    void run(const std::vector<EvalRequest>& requests, const std::function<void(size_t, const BatchEvaluation&)>& done,
             const std::function<bool()>& cancelled) override
    {
        if (!requests.empty() && requests.front().batch > 0)
            largestPhaseTwoRound = std::max(largestPhaseTwoRound, requests.size());
        serial.run(requests, done, cancelled);
    }
    int workers() const override { return n; }
    SerialExecutor serial;
    int n;
    size_t largestPhaseTwoRound = 0;
};

/// The settings certified, and how, must not depend on the order of the work.
void expectSameAnswer(const StudyResult& paper, const StudyResult& learned)
{
    ASSERT_EQ(paper.candidates.size(), learned.candidates.size());
    EXPECT_EQ(paper.admissibleByCost(), learned.admissibleByCost());
    for (size_t i = 0; i < paper.candidates.size(); ++i) {
        const Candidate& a = paper.candidates[i];
        const Candidate& b = learned.candidates[i];
        EXPECT_EQ(a.status, b.status) << "candidate " << i;
        if (a.status == Candidate::Status::Admissible) {
            EXPECT_EQ(a, b) << "candidate " << i; // bit for bit: sums in batch order either way
        }
    }
    EXPECT_EQ(paper.certifiedEta, learned.certifiedEta);
}

} // namespace

TEST(FailureClassifier, TheFitMeetsItsOptimalityConditions)
{
    // Overlapping classes (so the unpenalised optimum would be finite too) on three features.
    FailureClassifier k;
    Rng rng(7);
    std::vector<std::pair<SettingFeatures, bool>> data;
    for (int i = 0; i < 60; ++i) {
        const SettingFeatures f = features({rng.uniform(), rng.uniform(), rng.uniform(-1.0, 1.0)});
        const bool excluded = rng.uniform() < 1.0 / (1.0 + std::exp(-(3.0 * f.x[0] - 2.0 * f.x[2] - 1.0)));
        data.emplace_back(f, excluded);
        k.add(f, excluded);
    }
    k.fit();
    // Gradient of the penalised negative log-likelihood: X'(p - y) + ridge * w (not on the intercept).
    Eigen::VectorXd g = Eigen::VectorXd::Zero(SettingFeatures::kCount + 1);
    for (const auto& [f, excluded] : data) {
        const double r = k.probability(f) - (excluded ? 1.0 : 0.0);
        g(0) += r;
        for (int j = 0; j < SettingFeatures::kCount; ++j)
            g(j + 1) += r * f.x[static_cast<size_t>(j)];
    }
    for (int j = 1; j <= SettingFeatures::kCount; ++j)
        g(j) += FailureClassifier::kRidge * k.weights()[static_cast<size_t>(j)];
    EXPECT_LT(g.lpNorm<Eigen::Infinity>(), 1e-8);
    // It found the signs of the law the data were drawn from.
    EXPECT_GT(k.weights()[1], 0.5);
    EXPECT_LT(k.weights()[3], -0.5);
}

TEST(FailureClassifier, SeparableVerdictsRankByTheSeparatingFeature)
{
    // Settings fail exactly when their C_cstr margin on A0 exceeds 1: separable, where only the
    // ridge keeps the weights finite.
    FailureClassifier k;
    for (int i = 0; i <= 20; ++i) {
        const double margin = 0.1 * i;
        SettingFeatures f;
        f.x[7] = margin;
        k.add(f, margin > 1.0);
    }
    k.fit();
    for (double w : k.weights())
        EXPECT_TRUE(std::isfinite(w));
    double previous = 0.0;
    for (int i = 0; i <= 20; ++i) {
        SettingFeatures f;
        f.x[7] = 0.1 * i;
        const double p = k.probability(f);
        EXPECT_GT(p, previous) << "margin " << f.x[7];
        previous = p;
        if (i <= 8) {
            EXPECT_LT(p, 0.5);
        }
        if (i >= 12) {
            EXPECT_GT(p, 0.5);
        }
    }
}

TEST(FailureClassifier, WithoutBothKindsOfVerdictItKnowsNothing)
{
    FailureClassifier k;
    k.fit();
    EXPECT_EQ(k.probability(features({1.0, 2.0})), 0.5);
    k.add(features({0.3}), false);
    k.add(features({0.9}), false);
    k.fit();
    EXPECT_EQ(k.probability(features({0.9})), 0.5);
    EXPECT_EQ(k.probability(features({5.0, -3.0})), 0.5);
}

TEST(FailureClassifier, FeaturesOfASettingByHand)
{
    DesignBounds b; // kappa 1..10, N_pred 5..25, n_ctr from 3, rho_f 1..1e3, rho_cstr 1e3..1e7, max_iter 5..20
    const DesignVector low = DesignVector::parse("kappa=1,mu_d=0,N_pred=5,n_ctr=3,rho_f=1,rho_cstr=1e3,max_iter=5");
    const SettingFeatures f = featuresOf(low, b, A0Margins{0.05, -0.3, -0.75}, 0.1);
    for (int j = 0; j < 7; ++j)
        EXPECT_DOUBLE_EQ(f.x[static_cast<size_t>(j)], 0.0) << j;
    EXPECT_DOUBLE_EQ(f.x[7], 0.5); // C_cstr over c_max
    EXPECT_DOUBLE_EQ(f.x[8], -0.3);
    EXPECT_DOUBLE_EQ(f.x[9], -0.75);
    // mu_d 1: n_steps = kappa
    const DesignVector high =
        DesignVector::parse("kappa=10,mu_d=1,N_pred=25,n_ctr=25,rho_f=1e3,rho_cstr=1e7,max_iter=20");
    const SettingFeatures g = featuresOf(high, b, A0Margins{}, 0.0);
    for (int j = 0; j < 7; ++j)
        EXPECT_DOUBLE_EQ(g.x[static_cast<size_t>(j)], 1.0) << j;
    // A scenario's NaN does not reach the fit.
    const SettingFeatures h = featuresOf(low, b, A0Margins{std::nan(""), std::nan(""), 1e300}, 0.1);
    for (double v : h.x)
        EXPECT_TRUE(std::isfinite(v));
}

TEST(LearnedOrder, BatchesThatExcludedMostRunFirstThenTheClosestCalls)
{
    const double none = -1e300;
    EXPECT_EQ(learnedBatchOrder({5, 1, 3, 0, 3, 1}, std::vector<double>(6, none)), (std::vector<int>{2, 4, 1, 5, 3}));
    // Among batches with as many exclusions, the one that came closest to failing first.
    EXPECT_EQ(learnedBatchOrder({0, 1, 0, 0, 1}, {none, -0.5, -0.2, -0.01, -0.1}), (std::vector<int>{4, 1, 3, 2}));
    EXPECT_EQ(learnedBatchOrder({0, 0, 0, 0}, std::vector<double>(4, none)), (std::vector<int>{1, 2, 3}));
    EXPECT_TRUE(learnedBatchOrder({2}, {none}).empty());
}

TEST(LearnedOrder, TheClosestCallIsTheLargestMarginByHand)
{
    ScenarioOutcome s = ok(1.0); // C_RT -0.5, C_gamma -0.1
    s.cCstr = 0.05;
    EXPECT_DOUBLE_EQ(closestCall(s, 0.1), -0.1); // C_cstr / c_max - 1 = -0.5
    s.cCstr = 0.095;
    EXPECT_DOUBLE_EQ(closestCall(s, 0.1), 0.095 / 0.1 - 1.0);
    EXPECT_DOUBLE_EQ(closestCall(s, 0.0), 0.095); // c_max 0: the violation itself
    s.cGamma = std::nan("");
    s.cCstr = 0.0;
    EXPECT_DOUBLE_EQ(closestCall(s, 0.1), -0.5);
}

TEST(LearnedOrder, SameCertifiedSetAndTheClosedLoopsAHandCountSaves)
{
    const HandCount study;
    const std::vector<Sigma>& sigmas = study.sigmas;
    const StudyOptions& o = study.options;
    Fake fake;
    fake.decide = study.decide;
    const StudyResult paper = run(o, sigmas, fake, WorkOrder::Batches);
    fake.calls.clear();
    const StudyResult learned = run(o, sigmas, fake, WorkOrder::Learned);
    expectSameAnswer(paper, learned);
    EXPECT_EQ(learned.admissibleByCost().size(), 13u);
    // Every excluded setting fails only in batch 5, so both orders find it there.
    EXPECT_EQ(paper.excludedAfterBatch, learned.excludedAfterBatch);
    EXPECT_EQ(learned.excludedAfterBatch, (std::vector<int>{0, 0, 0, 0, 0, 7, 7}));
    for (const Candidate& c : learned.candidates)
        if (c.status == Candidate::Status::Excluded) {
            EXPECT_EQ(c.exclusion.batch, 5);
            EXPECT_EQ(c.exclusion.scenario, 2);
        }
    // Phase 1 learns nothing (every verdict on A0 is a pass) and every scenario comes as close to
    // failing (C_gamma -0.1), so the first wave is candidates 0-7,
    // of which 1, 4 and 7 fail after 4 + 4 + 4 + 4 + 3 closed loops, as in the paper's order. Batch
    // 5 then runs first: candidates 10, 13, 16 and 19 fail after 3 instead of 19.
    EXPECT_EQ(paper.closedLoopsRun - learned.closedLoopsRun, 4 * 16);
    // Nothing is concluded from a prediction: every certified setting ran every batch.
    for (const Candidate* c : admissibleByCost(learned.candidates)) {
        std::set<int> batches;
        for (const EvalRequest& r : fake.calls)
            if (r.pi == c->pi && r.mode == EvalMode::All)
                batches.insert(r.batch);
        EXPECT_EQ(batches, (std::set<int>{1, 2, 3, 4, 5, 6})) << "candidate " << c->index;
    }
}

TEST(LearnedOrder, MoreWorkersThanAWaveGetWavesOfOneSettingEach)
{
    // The hand-count study above on an executor of 16 workers: waves of 16 (not 8) keep them all
    // busy. The first wave, candidates 0-15, runs the batches in order and loses 1, 4, 7, 10 and 13
    // at batch 5; the second, 16-19, runs batch 5 first: 16 and 19 fail after 3 closed loops
    // instead of 19. The answer is the paper order's.
    const HandCount study;
    const std::vector<Sigma>& sigmas = study.sigmas;
    StudyOptions o = study.options;
    Fake fake;
    fake.decide = study.decide;
    const StudyResult paper = run(o, sigmas, fake, WorkOrder::Batches);
    o.workOrder = WorkOrder::Learned;
    Wide wide(fake, 16);
    EvaluationCache cache;
    const StudyResult learned = runStudy(o, sigmas, wide, cache, nullptr);
    expectSameAnswer(paper, learned);
    EXPECT_EQ(wide.largestPhaseTwoRound, 16u);
    EXPECT_EQ(paper.closedLoopsRun - learned.closedLoopsRun, 2 * 16);
    // Fewer workers than kLearnedWave: waves of 8, as on one worker (the hand count above).
    Wide narrow(fake, 2);
    EvaluationCache other;
    const StudyResult eight = runStudy(o, sigmas, narrow, other, nullptr);
    expectSameAnswer(paper, eight);
    EXPECT_EQ(narrow.largestPhaseTwoRound, static_cast<size_t>(kLearnedWave));
    EXPECT_EQ(paper.closedLoopsRun - eight.closedLoopsRun, 4 * 16);
}

TEST(LearnedOrder, RandomFailuresGiveTheSameAnswerAndAResumeTheSameWork)
{
    // Failures scattered at random over settings, batches and scenarios, on sampled sigmas: the
    // learned order certifies the same settings with the same indicators, on every seed; a
    // learned study cancelled midway and resumed from its cache ends where an uninterrupted one
    // does, without running anything twice.
    auto hash = [](const DesignVector& pi, int b, int s) {
        std::uint64_t h = 0x9E3779B97F4A7C15ull;
        auto mix = [&h](std::uint64_t v) {
            h ^= v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
            h *= 0xBF58476D1CE4E5B9ull;
        };
        std::uint64_t bits;
        std::memcpy(&bits, &pi.rho_f, sizeof bits);
        mix(bits);
        std::memcpy(&bits, &pi.rho_cstr, sizeof bits);
        mix(bits);
        mix(static_cast<std::uint64_t>(pi.kappa * 1000 + pi.N_pred * 10 + pi.max_iter));
        mix(static_cast<std::uint64_t>(b * 100 + s));
        return static_cast<double>(h >> 11) / 9007199254740992.0;
    };
    for (std::uint64_t seed : {1, 2, 3, 4}) {
        Fake fake;
        fake.decide = [&](const DesignVector& pi, int b, int s) {
            ScenarioOutcome o = ok(std::sqrt(pi.rho_f) + 0.37 * b + 0.011 * s);
            o.realTime = pi.kappa >= 3;
            o.cCstr = 0.1 * hash(pi, b, s + 50);
            o.constraints = hash(pi, b, s) > 0.012 * (1 + pi.max_iter % 3);
            return o;
        };
        StudyOptions o;
        o.nTrials = 40;
        o.nBatches = 9;
        o.batchSize = 4;
        o.seed = seed;
        o.alphaSearch = AlphaSearch::Admissible;
        const auto sigmas = sampleCandidates(o);
        const StudyResult paper = run(o, sigmas, fake, WorkOrder::Batches);
        const StudyResult learned = run(o, sigmas, fake, WorkOrder::Learned);
        SCOPED_TRACE("seed " + std::to_string(seed));
        expectSameAnswer(paper, learned);
        // A setting is excluded exactly when one of its scenarios fails, in either order.
        for (size_t i = 0; i < paper.candidates.size(); ++i)
            EXPECT_EQ(paper.candidates[i].status, learned.candidates[i].status);
        EXPECT_GT(learned.excludedAfterBatch.back(), learned.excludedAfterBatch[0]); // phase 2 excluded some

        EvaluationCache cache;
        CancelAfter stop;
        stop.after = learned.evaluationsRun / 2;
        const StudyResult first = run(o, sigmas, fake, WorkOrder::Learned, &cache, &stop);
        ASSERT_TRUE(first.cancelled);
        const StudyResult resumed = run(o, sigmas, fake, WorkOrder::Learned, &cache);
        EXPECT_EQ(resumed.candidates, learned.candidates);
        EXPECT_EQ(resumed.excludedAfterBatch, learned.excludedAfterBatch);
        EXPECT_EQ(first.evaluationsRun + resumed.evaluationsRun, learned.evaluationsRun);
        EXPECT_EQ(first.closedLoopsRun + resumed.closedLoopsRun, learned.closedLoopsRun);
    }
}

TEST(LearnedOrder, ALargeStudyStaysCheapToOrder)
{
    // 4,000 candidates are 500 waves: the classifier is fitted again only when its verdicts have
    // grown by a tenth, and the live candidate lists go out once per wave, so ordering the work
    // stays far below the work itself (this test runs in well under a second).
    Fake fake;
    fake.batchSize = 2;
    fake.decide = [](const DesignVector& pi, int b, int s) {
        ScenarioOutcome o = ok(pi.rho_f + b + s);
        o.realTime = pi.kappa >= 3;
        o.cCstr = 0.01 * ((pi.max_iter + b + s) % 7);
        o.constraints = (pi.kappa * 31 + pi.N_pred * 7 + pi.max_iter * 3 + b * 5 + s) % 23 != 0;
        return o;
    };
    StudyOptions o;
    o.nTrials = 4000;
    o.nBatches = 4;
    o.batchSize = 2;
    o.alphaSearch = AlphaSearch::Admissible;
    struct Counting final : StudyObserver {
        int lists = 0;
        void candidatesUpdated(const std::vector<Candidate>&) override { ++lists; }
    } counting;
    const auto sigmas = sampleCandidates(o);
    const StudyResult paper = run(o, sigmas, fake, WorkOrder::Batches);
    const StudyResult learned = run(o, sigmas, fake, WorkOrder::Learned, nullptr, &counting);
    expectSameAnswer(paper, learned);
    EXPECT_EQ(paper.excludedAfterBatch.back(), learned.excludedAfterBatch.back());
    EXPECT_LT(learned.closedLoopsRun, paper.closedLoopsRun);
    const auto survivors = static_cast<int>(std::count_if(paper.candidates.begin(), paper.candidates.end(),
                                                          [](const Candidate& c) { return c.exclusion.batch != 0; }));
    EXPECT_LE(counting.lists,
              64 + (survivors + kLearnedWave - 1) / kLearnedWave); // phase 1's rounds, then one per wave
}
