// The design algorithm against fake evaluators with known answers: dichotomy precision and
// evaluation count, the alpha = 0 / 1 shortcuts, rejections at alpha_hat, phase-2 bookkeeping.
#include "design/Study.h"

#include "FakeEvaluation.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <set>
#include <thread>

using namespace mpct;
using mpct::test::ok;
using mpct::test::runBatch;

namespace {

/// Bounds under which sigma = (1, ..., 1) makes rho_f equal to alpha: the fake evaluators
/// read alpha back from the setting they are given.
DesignBounds identityBounds()
{
    DesignBounds b;
    b.rhoFMin = 0.0;
    b.rhoFMax = 1.0;
    return b;
}

Sigma ones()
{
    Sigma s;
    s.fill(1);
    return s;
}

struct Fake final : Evaluator {
    /// (alpha, batch, scenario) -> outcome; default: everything succeeds.
    std::function<ScenarioOutcome(double, int, int)> decide;
    std::vector<EvalRequest> calls;
    int batchSize = 4;

    BatchEvaluation evaluate(const EvalRequest& r, const std::function<bool()>& = {}) override
    {
        calls.push_back(r);
        return runBatch(r.mode, batchSize, [&](int s) { return decide(r.pi.rho_f, r.batch, s); });
    }
};

StudyOptions options(int trials, int batches, double eps)
{
    StudyOptions o;
    o.nTrials = trials;
    o.nBatches = batches;
    o.batchSize = 4;
    o.eps = eps;
    o.bounds = identityBounds();
    return o;
}

} // namespace

TEST(DesignSpace, PhiAndPiOfByHand)
{
    EXPECT_DOUBLE_EQ(phi(2, 0.5), 0.25);
    EXPECT_DOUBLE_EQ(phi(-2, 0.25), 0.5);
    EXPECT_DOUBLE_EQ(phi(3, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(phi(-3, 1.0), 1.0);

    DesignBounds b; // paper defaults
    Sigma s{1, 1, 1, 1, 1, 1, 1};
    DesignVector lo = piOf(s, 0.0, b), hi = piOf(s, 1.0, b);
    EXPECT_EQ(lo.kappa, 10); // type (-): cheap = slow updates
    EXPECT_EQ(hi.kappa, 1);
    EXPECT_EQ(lo.N_pred, 5);
    EXPECT_EQ(hi.N_pred, 25);
    EXPECT_EQ(lo.n_ctr, 3);
    EXPECT_EQ(hi.n_ctr, 25);
    EXPECT_EQ(lo.max_iter, 5);
    EXPECT_EQ(hi.max_iter, 20);
    EXPECT_DOUBLE_EQ(lo.rho_cstr, 1e3);
    EXPECT_DOUBLE_EQ(hi.rho_cstr, 1e7);
    // Middle, sigma = (2, -2, 1, 1, 1, 1, 3): phi = 0.25, 0.707.., 0.5, 0.5, 0.5, 0.5, 0.125
    Sigma m{2, -2, 1, 1, 1, 1, 3};
    DesignVector p = piOf(m, 0.5, b);
    EXPECT_EQ(p.kappa, 7); // trunc(10 - 0.25*9) = trunc(7.75)
    EXPECT_NEAR(p.mu_d, std::sqrt(0.5), 1e-15);
    EXPECT_EQ(p.N_pred, 15); // 5 + 0.5*20
    EXPECT_EQ(p.n_ctr, 9);   // min(15, 3 + floor(0.5*12))
    EXPECT_DOUBLE_EQ(p.rho_f, 1 + 0.5 * 999);
    EXPECT_EQ(p.max_iter, 6); // trunc(5 + 0.125*15) = trunc(6.875)
    EXPECT_EQ(p.nSteps(), 6); // ceil(1 + 0.7071*6) = ceil(5.24)
    // Log-scale penalties: the geometric middle.
    b.logPenalties = true;
    DesignVector g = piOf(s, 0.5, b);
    EXPECT_NEAR(g.rho_cstr, 1e5, 1e-6);
    EXPECT_NEAR(g.rho_f, std::sqrt(1e3), 1e-9);
}

TEST(DesignSpace, SigmaSamplingCoversTheSetAndIsSeeded)
{
    Rng a(4), b(4);
    std::vector<int> seen(21, 0);
    for (int i = 0; i < 2000; ++i) {
        Sigma s = sampleSigma(a, 10);
        EXPECT_EQ(s, sampleSigma(b, 10));
        for (int v : s) {
            ASSERT_NE(v, 0);
            ASSERT_GE(v, -10);
            ASSERT_LE(v, 10);
            ++seen[static_cast<size_t>(v + 10)];
        }
    }
    for (int v = -10; v <= 10; ++v)
        if (v != 0) {
            EXPECT_GT(seen[static_cast<size_t>(v + 10)], 400) << v; // 14000 draws / 20 values
        }
}

TEST(Dichotomy, FindsTheThresholdWithinEpsAndFewEvaluations)
{
    for (double eps : {0.15, 0.1, 0.05, 0.26}) {
        for (double t : {0.03, 0.2, 0.5, 0.61, 0.77, 0.999}) {
            Fake f;
            f.decide = [t](double a, int, int) {
                ScenarioOutcome o = ok();
                o.realTime = a <= t;
                return o;
            };
            SerialExecutor ex(f);
            EvaluationCache cache;
            StudyResult r = runStudy(options(1, 1, eps), {ones()}, ex, cache);
            const Candidate& c = r.candidates[0];
            ASSERT_EQ(c.status, Candidate::Status::Admissible) << "t = " << t;
            EXPECT_LE(c.alphaHat, t);
            EXPECT_LE(t - c.alphaHat, eps) << "t = " << t << " eps = " << eps;
            const int bound = 2 + static_cast<int>(std::ceil(std::log2(1.0 / eps)));
            EXPECT_LE(static_cast<int>(f.calls.size()), bound) << "t = " << t << " eps = " << eps;
            EXPECT_EQ(c.dichotomyEvaluations, static_cast<int>(f.calls.size()));
            EXPECT_DOUBLE_EQ(c.pi.rho_f, c.alphaHat);
        }
    }
}

TEST(Dichotomy, ShortcutsAtZeroAndOne)
{
    Fake always;
    always.decide = [](double, int, int) { return ok(); };
    SerialExecutor ex1(always);
    EvaluationCache c1;
    StudyResult r1 = runStudy(options(1, 1, 0.15), {ones()}, ex1, c1);
    EXPECT_EQ(r1.candidates[0].alphaHat, 1.0);
    EXPECT_EQ(always.calls.size(), 2u); // alpha = 0 and alpha = 1 only

    Fake never;
    never.decide = [](double, int, int s) {
        ScenarioOutcome o = ok();
        o.realTime = s != 2; // the third scenario of A0 misses its deadline
        return o;
    };
    SerialExecutor ex2(never);
    EvaluationCache c2;
    StudyResult r2 = runStudy(options(1, 3, 0.15), {ones()}, ex2, c2);
    const Candidate& c = r2.candidates[0];
    EXPECT_EQ(c.status, Candidate::Status::Excluded);
    EXPECT_EQ(never.calls.size(), 1u);
    EXPECT_EQ(c.exclusion.condition, Condition::RealTime);
    EXPECT_EQ(c.exclusion.alpha, 0.0);
    EXPECT_EQ(c.exclusion.batch, 0);
    EXPECT_EQ(c.exclusion.scenario, 2);
    EXPECT_EQ(r2.excludedAfterBatch, (std::vector<int>{1, 1, 1}));
}

TEST(Dichotomy, ConstraintAndContractionRejectionsAtAlphaHat)
{
    for (const char* which : {"constraints", "contraction", "settle"}) {
        Fake f;
        f.decide = [which](double a, int, int s) {
            ScenarioOutcome o = ok();
            o.realTime = a <= 0.4;
            if (s == 3 && a > 0.2) { // at alpha_hat (in (0.25, 0.4]) the last scenario fails
                if (std::string(which) == "constraints") {
                    o.constraints = false;
                } else if (std::string(which) == "contraction") {
                    o.contraction = false;
                } else {
                    o.settles = false;
                    o.detail = "not settled by T_max = 10 s";
                }
            }
            return o;
        };
        SerialExecutor ex(f);
        EvaluationCache cache;
        StudyResult r = runStudy(options(1, 2, 0.15), {ones()}, ex, cache);
        const Candidate& c = r.candidates[0];
        EXPECT_EQ(c.status, Candidate::Status::Excluded) << which;
        EXPECT_EQ(toString(c.exclusion.condition), std::string(which));
        EXPECT_EQ(c.exclusion.detail, std::string(which) == "settle" ? "not settled by T_max = 10 s" : "");
        EXPECT_EQ(c.exclusion.batch, 0);
        EXPECT_EQ(c.exclusion.scenario, 3);
        EXPECT_GT(c.exclusion.alpha, 0.2);
        EXPECT_LE(c.exclusion.alpha, 0.4);
        for (const auto& call : f.calls)
            EXPECT_EQ(call.batch, 0) << "an excluded candidate must not reach phase 2";
    }
}

TEST(Dichotomy, AdmissibleSearchBacksOffBelowTheConstraintBoundary)
{
    // Real-time feasible everywhere (a fast device), constraints kept only for alpha <= 0.45:
    // the paper's search stops at alpha = 1 and excludes; the admissible search finds the
    // boundary within eps, from below, and the candidate survives phase 2 there.
    for (double eps : {0.15, 0.05}) {
        auto decide = [](double a, int, int s) {
            ScenarioOutcome o = ok();
            o.constraints = !(s == 1 && a > 0.45);
            return o;
        };
        Fake paper;
        paper.decide = decide;
        SerialExecutor ex1(paper);
        EvaluationCache c1;
        StudyResult r1 = runStudy(options(1, 3, eps), {ones()}, ex1, c1);
        EXPECT_EQ(r1.candidates[0].status, Candidate::Status::Excluded);
        EXPECT_EQ(r1.candidates[0].exclusion.condition, Condition::Constraints);
        EXPECT_EQ(r1.candidates[0].exclusion.alpha, 1.0);

        EXPECT_TRUE(collapsedAtAlphaOne(options(1, 3, eps), r1.candidates)); // the case the hint is for

        Fake f;
        f.decide = decide;
        SerialExecutor ex(f);
        EvaluationCache cache;
        StudyOptions o = options(1, 3, eps);
        o.alphaSearch = AlphaSearch::Admissible;
        StudyResult r = runStudy(o, {ones()}, ex, cache);
        const Candidate& c = r.candidates[0];
        ASSERT_EQ(c.status, Candidate::Status::Admissible) << "eps = " << eps;
        EXPECT_LE(c.alphaHat, 0.45);
        EXPECT_GT(c.alphaHat, 0.45 - eps);
        EXPECT_EQ(c.batchesPassed, 3);
        // The paper's dichotomy first (alpha = 0 and 1, real-time mode, shared with paper studies),
        // then the scan down from alpha = 1 with every condition checked.
        ASSERT_GE(f.calls.size(), 3u);
        EXPECT_EQ(f.calls[0].mode, EvalMode::RealTime);
        EXPECT_EQ(f.calls[1].mode, EvalMode::RealTime);
        for (size_t i = 2; i < static_cast<size_t>(c.dichotomyEvaluations); ++i)
            EXPECT_EQ(f.calls[i].mode, EvalMode::All);
        EXPECT_EQ(c.dichotomyEvaluations, 2 + static_cast<int>(std::lround((1.0 - c.alphaHat) / eps)));
        EXPECT_FALSE(collapsedAtAlphaOne(o, r.candidates));
    }
    // Failing everywhere: excluded for what failed at the real-time alpha, after scanning to 0.
    Fake bad;
    bad.decide = [](double, int, int s) {
        ScenarioOutcome o = ok();
        o.contraction = s != 2;
        return o;
    };
    SerialExecutor ex(bad);
    EvaluationCache cache;
    StudyOptions o = options(1, 2, 0.15);
    o.alphaSearch = AlphaSearch::Admissible;
    const Candidate c = runStudy(o, {ones()}, ex, cache).candidates[0];
    EXPECT_EQ(c.status, Candidate::Status::Excluded);
    EXPECT_EQ(c.exclusion.condition, Condition::Contraction);
    EXPECT_EQ(c.exclusion.alpha, 1.0);
    EXPECT_EQ(c.exclusion.scenario, 2);
    EXPECT_EQ(bad.calls.size(), 2u + 7u); // 0 and 1, then 0.85, 0.7, ..., 0.1 and 0
    EXPECT_EQ(bad.calls.back().pi.rho_f, 0.0);
    EXPECT_EQ(parseEnum<AlphaSearch>(toString(AlphaSearch::Admissible)), AlphaSearch::Admissible);
    EXPECT_THROW(parseEnum<AlphaSearch>("largest"), std::invalid_argument);
}

TEST(PhaseTwo, BookkeepingOverBatches)
{
    // Five candidates that differ only in sigma_rho_f, so that their settings differ at the
    // common alpha_hat; candidate j (1..4) fails a constraint in batch j, candidate 0 never.
    std::vector<Sigma> sigmas;
    for (int j = 0; j < 5; ++j) {
        Sigma s = ones();
        s[kRhoF] = j + 1; // rho_f(alpha) = alpha^(j+1)
        sigmas.push_back(s);
    }
    // Real time is decided on kappa (sigma_kappa = 1 for all): kappa(alpha) = trunc(10 - 9 alpha),
    // real time iff kappa >= 5, i.e. alpha <= 5/9; fail candidate j at batch j through rho_f.
    struct Two final : Evaluator {
        std::vector<EvalRequest> calls;
        BatchEvaluation evaluate(const EvalRequest& r, const std::function<bool()>& = {}) override
        {
            calls.push_back(r);
            return runBatch(r.mode, 4, [&](int s) {
                ScenarioOutcome o = ok(r.batch + 1.0);
                o.realTime = r.pi.kappa >= 5;
                // candidate j has rho_f = alpha_hat^(j+1); it fails at batch j.
                for (int j = 1; j < 5; ++j)
                    if (r.batch == j && std::fabs(r.pi.rho_f - std::pow(0.5, j + 1)) < 1e-12 && s == 1)
                        o.constraints = false;
                return o;
            });
        }
    } two;
    SerialExecutor ex(two);
    EvaluationCache cache;
    StudyOptions o = options(5, 6, 0.1);
    o.bounds = DesignBounds{};
    o.bounds.rhoFMin = 0.0;
    o.bounds.rhoFMax = 1.0;
    StudyResult r = runStudy(o, sigmas, ex, cache);
    // alpha_hat: largest dyadic point with kappa >= 5 found by bisection at eps 0.1: 0.5
    for (const auto& c : r.candidates)
        EXPECT_DOUBLE_EQ(c.alphaHat, 0.5);
    EXPECT_EQ(r.excludedAfterBatch, (std::vector<int>{0, 1, 2, 3, 4, 4}));
    for (size_t b = 1; b < r.excludedAfterBatch.size(); ++b)
        EXPECT_GE(r.excludedAfterBatch[b], r.excludedAfterBatch[b - 1]);
    for (int j = 1; j < 5; ++j) {
        const Candidate& c = r.candidates[static_cast<size_t>(j)];
        EXPECT_EQ(c.status, Candidate::Status::Excluded);
        EXPECT_EQ(c.exclusion.batch, j);
        EXPECT_EQ(c.exclusion.scenario, 1);
        EXPECT_EQ(c.exclusion.condition, Condition::Constraints);
        // never evaluated after its exclusion
        for (const auto& call : two.calls)
            if (std::fabs(call.pi.rho_f - std::pow(0.5, j + 1)) < 1e-12) {
                EXPECT_LE(call.batch, j);
            }
        // costs of the batches it passed: batches 0..j-1 cost (b+1) per scenario
        EXPECT_DOUBLE_EQ(c.cumulatedCost, 4.0 * j * (j + 1) / 2.0);
    }
    const Candidate& best = r.candidates[0];
    EXPECT_EQ(best.status, Candidate::Status::Admissible);
    EXPECT_DOUBLE_EQ(best.cumulatedCost, 4.0 * (1 + 2 + 3 + 4 + 5 + 6));
    EXPECT_EQ(best.scenariosPassed, 24);
    EXPECT_DOUBLE_EQ(best.meanCost(), 3.5);
    EXPECT_EQ(r.admissibleByCost(), (std::vector<int>{0}));
    EXPECT_EQ(r.scenariosPerSurvivor, 24);
}

TEST(PhaseOne, IdenticalSettingsAreEvaluatedOnce)
{
    // alpha = 0 and alpha = 1 give the same pi for every sigma: with everything real-time, all
    // candidates need exactly those two evaluations, shared.
    Fake f;
    f.decide = [](double, int, int) { return ok(); };
    SerialExecutor ex(f);
    EvaluationCache cache;
    Rng rng(1);
    std::vector<Sigma> sigmas;
    for (int i = 0; i < 20; ++i)
        sigmas.push_back(sampleSigma(rng, 10));
    StudyResult r = runStudy(options(20, 2, 0.15), sigmas, ex, cache);
    EXPECT_EQ(r.evaluationsRun, 3); // alpha 0, alpha 1, then batch 2 at alpha_hat = 1
    EXPECT_EQ(r.cacheHits, 20 * 2 + 20 - 3);
    EXPECT_EQ(r.admissibleByCost().size(), 20u);
}

TEST(Study, CancelledStudyStopsAndSaysSo)
{
    struct Cancel final : StudyObserver {
        int seen = 0;
        void evaluated(const EvalRequest&, const BatchEvaluation&) override { ++seen; }
        bool cancelRequested() override { return seen >= 1; }
    } obs;
    Fake f;
    f.decide = [](double a, int, int) {
        ScenarioOutcome o = ok();
        o.realTime = a < 0.5;
        return o;
    };
    SerialExecutor ex(f);
    EvaluationCache cache;
    StudyResult r = runStudy(options(3, 2, 0.15), {ones(), ones(), ones()}, ex, cache, &obs);
    EXPECT_TRUE(r.cancelled);
    EXPECT_EQ(f.calls.size(), 1u);
}

TEST(Study, CancelBetweenScenariosDiscardsThePartialBatch)
{
    // An evaluator that polls for cancellation before each scenario, as the closed loop does.
    struct Polling final : Evaluator {
        int scenarios = 0;
        BatchEvaluation evaluate(const EvalRequest&, const std::function<bool()>& cancelled) override
        {
            BatchEvaluation e;
            for (int s = 0; s < 4; ++s) {
                if (cancelled && cancelled())
                    throw EvaluationCancelled{};
                ++scenarios;
                e.scenarios.push_back(ok());
            }
            return e;
        }
    } ev;
    struct CancelAfter final : StudyObserver {
        int polls = 0, stored = 0;
        void evaluated(const EvalRequest&, const BatchEvaluation&) override { ++stored; }
        bool cancelRequested() override { return ++polls > 3; } // during the first batch
    } obs;
    SerialExecutor ex(ev);
    EvaluationCache cache;
    StudyResult r = runStudy(options(2, 2, 0.15), {ones(), ones()}, ex, cache, &obs);
    EXPECT_TRUE(r.cancelled);
    EXPECT_GT(ev.scenarios, 0);
    EXPECT_LT(ev.scenarios, 4); // stopped inside the batch
    EXPECT_EQ(obs.stored, 0);   // the partial batch was not recorded
    EXPECT_EQ(cache.size(), 0u);
}

TEST(Study, SampledSolverIsACategoricalComponent)
{
    // Real time only with the fast solver: the study reports which solver makes settings feasible.
    struct BySolver final : Evaluator {
        std::vector<EvalRequest> calls;
        BatchEvaluation evaluate(const EvalRequest& r, const std::function<bool()>& = {}) override
        {
            calls.push_back(r);
            BatchEvaluation e;
            ScenarioOutcome o = ok();
            o.realTime = r.solver == SolverKind::Fast;
            e.scenarios.push_back(o);
            return e;
        }
    } ev;
    StudyOptions o = options(12, 2, 0.15);
    o.sampleSolver = true;
    const auto solvers = candidateSolvers(o);
    EXPECT_EQ(candidateSolvers(o), solvers); // seeded
    EXPECT_NE(std::count(solvers.begin(), solvers.end(), SolverKind::Fast), 0);
    EXPECT_NE(std::count(solvers.begin(), solvers.end(), SolverKind::Ipopt), 0);
    o.sampleSolver = false;
    EXPECT_EQ(sampleCandidates(o), [&] {
        o.sampleSolver = true;
        return sampleCandidates(o);
    }()); // sigmas unchanged
    o.sampleSolver = true;
    Rng rng(2);
    std::vector<Sigma> sigmas;
    for (int i = 0; i < 12; ++i)
        sigmas.push_back(sampleSigma(rng, 10));
    SerialExecutor ex(ev);
    EvaluationCache cache;
    StudyResult r = runStudy(o, sigmas, ex, cache);
    for (const auto& c : r.candidates) {
        EXPECT_EQ(c.solver, solvers[static_cast<size_t>(c.index)]);
        EXPECT_EQ(c.status == Candidate::Status::Admissible, c.solver == SolverKind::Fast) << c.index;
    }
    // The calls carry their candidates' solvers: both kinds reach the evaluator.
    auto calledWith = [&](SolverKind k) {
        return std::count_if(ev.calls.begin(), ev.calls.end(), [k](const EvalRequest& c) { return c.solver == k; });
    };
    EXPECT_GT(calledWith(SolverKind::Fast), 0);
    EXPECT_GT(calledWith(SolverKind::Ipopt), 0);
    // The same setting with the two solvers is two evaluations, not one.
    EXPECT_EQ(r.evaluationsRun, 2 /*alpha 0*/ + 1 /*alpha 1, fast*/ + 1 /*batch 2, fast*/);
}

TEST(Dichotomy, ANumericalFailureAtAlphaZeroIsSaidAsSuch)
{
    // The model produces NaN in scenario 2 whatever the setting: not a real-time failure.
    Fake fake;
    fake.decide = [](double, int, int s) {
        ScenarioOutcome o = ok();
        if (s == 2) {
            o.failed = true;
            o.realTime = false;
            o.failure = "non-finite state at t = 0.04 s";
        }
        return o;
    };
    SerialExecutor ex(fake);
    EvaluationCache cache;
    const Candidate c = runStudy(options(1, 2, 0.2), {ones()}, ex, cache).candidates[0];
    EXPECT_EQ(c.status, Candidate::Status::Excluded);
    EXPECT_EQ(c.exclusion.condition, Condition::Failure);
    EXPECT_EQ(c.exclusion.detail, "non-finite state at t = 0.04 s");
    EXPECT_EQ(c.exclusion.scenario, 2);
    EXPECT_EQ(c.exclusion.alpha, 0.0);
    EXPECT_EQ(fake.calls.size(), 1u);
}

TEST(Recertification, OneFixedSettingOnEveryBatchWithAllConditions)
{
    // Candidate 3 of a five-candidate study, re-certified with the fast solver: no dichotomy, its
    // own pi on A0 with every condition, then phase 2 until the batch where it fails.
    Candidate from;
    from.index = 3;
    from.sigma = ones();
    from.alphaHat = 0.375;
    from.pi = DesignVector::parse("kappa=4,mu_d=0.5,N_pred=12,n_ctr=3,rho_f=0.25,rho_cstr=1e5,max_iter=7");
    from.solver = SolverKind::Ipopt;
    from.status = Candidate::Status::Admissible;
    from.cumulatedCost = 99;
    StudyOptions o = options(5, 4, 0.1);
    o.eval.solverKind = SolverKind::Fast;
    o.recertified = {from};
    Fake fake;
    fake.decide = [](double, int batch, int s) {
        ScenarioOutcome out = ok(batch + 1.0);
        out.contraction = !(batch == 2 && s == 3);
        return out;
    };
    SerialExecutor ex(fake);
    EvaluationCache cache;
    const StudyResult r = runStudy(o, sampleCandidates(o), ex, cache);
    ASSERT_EQ(r.candidates.size(), 1u);
    const Candidate& c = r.candidates.front();
    EXPECT_EQ(c.index, 3);
    EXPECT_EQ(c.solver, SolverKind::Fast);
    EXPECT_EQ(c.pi, from.pi);
    EXPECT_DOUBLE_EQ(c.alphaHat, 0.375);
    ASSERT_EQ(fake.calls.size(), 3u); // batches 0, 1, 2; nothing after the failure
    for (int b = 0; b < 3; ++b) {
        EXPECT_EQ(fake.calls[static_cast<size_t>(b)].batch, b);
        EXPECT_EQ(fake.calls[static_cast<size_t>(b)].mode, EvalMode::All);
        EXPECT_EQ(fake.calls[static_cast<size_t>(b)].pi, from.pi);
        EXPECT_EQ(fake.calls[static_cast<size_t>(b)].solver, SolverKind::Fast);
    }
    EXPECT_EQ(c.status, Candidate::Status::Excluded);
    EXPECT_EQ(c.exclusion.batch, 2);
    EXPECT_EQ(c.exclusion.scenario, 3);
    EXPECT_EQ(c.exclusion.condition, Condition::Contraction);
    EXPECT_DOUBLE_EQ(c.cumulatedCost, 4.0 * (1 + 2)); // batches 0 and 1, the earlier study's forgotten
    EXPECT_EQ(r.excludedAfterBatch, (std::vector<int>{0, 0, 1, 1}));

    // Passing everywhere, it is admissible over all the scenarios; a second setting is refused.
    Fake pass;
    pass.decide = [](double, int, int) { return ok(); };
    SerialExecutor ex2(pass);
    EvaluationCache cache2;
    const StudyResult all = runStudy(o, sampleCandidates(o), ex2, cache2);
    EXPECT_EQ(all.candidates.front().status, Candidate::Status::Admissible);
    EXPECT_EQ(all.candidates.front().scenariosPassed, 16);
    o.recertified.push_back(from);
    EXPECT_THROW(o.validate(), std::invalid_argument);
}

namespace {

/// The front test's landscape over alpha (= rho_f): real-time up to 0.7, constraints violated
/// in (0.5, 0.6), cost falling with alpha except a bump on (0.25, 0.45) that makes those
/// settings dominated by cheaper-to-compute ones, load rising with alpha.
ScenarioOutcome frontLandscape(double a, int, int s)
{
    ScenarioOutcome o = ok(10.0 - 8.0 * a + (a > 0.25 && a < 0.45 ? 5.0 : 0.0) + 0.01 * s);
    o.realTime = a <= 0.7;
    o.constraints = !(a > 0.5 && a < 0.6);
    o.cRT = a - 0.8; // load = C_RT + 1 = 0.2 + a
    return o;
}

/// A front study of `sigmas` (3 batches, eps 0.1) on the landscape above, evaluated by `f`.
StudyResult frontStudy(Fake& f, const std::vector<Sigma>& sigmas, StudyOptions& o)
{
    f.decide = frontLandscape;
    SerialExecutor ex(f);
    EvaluationCache cache;
    o = options(static_cast<int>(sigmas.size()), 3, 0.1);
    o.alphaSearch = AlphaSearch::Front;
    return runStudy(o, sigmas, ex, cache);
}

} // namespace

TEST(FrontSearch, PhaseTwoGetsExactlyTheNonDominatedSettingsOfA0)
{
    Fake f;
    StudyOptions o;
    const StudyResult r = frontStudy(f, {ones()}, o);

    // Every A0 evaluation with every condition, recomputed from the landscape: the settings that
    // pass, and among them the ones no other beats in both mean cost and load.
    // The grid's top is the dichotomy's largest real-time alpha (its outcome, evaluated in
    // real-time mode, is complete); below it every point is evaluated with every condition.
    double top = 0.0;
    for (const EvalRequest& call : f.calls)
        if (call.batch == 0 && call.mode == EvalMode::RealTime && call.pi.rho_f <= 0.7)
            top = std::max(top, call.pi.rho_f);
    std::vector<std::pair<double, std::pair<double, double>>> passing; // alpha, (cost, load)
    for (const EvalRequest& call : f.calls) {
        const double a = call.pi.rho_f;
        if (call.batch != 0 || (call.mode == EvalMode::RealTime && a != top))
            continue;
        bool pass = true;
        double cost = 0;
        for (int s = 0; s < f.batchSize; ++s) {
            pass = pass && frontLandscape(a, 0, s).success();
            cost += frontLandscape(a, 0, s).cost / f.batchSize;
        }
        if (pass && std::none_of(passing.begin(), passing.end(), [&](const auto& p) { return p.first == a; }))
            passing.push_back({a, {cost, 0.2 + a}});
    }
    std::set<double> expected;
    for (const auto& point : passing) {
        const std::pair<double, double> cl = point.second; // (a lambda may not capture a structured binding)
        const bool dominated = std::any_of(passing.begin(), passing.end(), [&](const auto& p) {
            return p.second.first <= cl.first && p.second.second <= cl.second && p.second != cl;
        });
        if (!dominated)
            expected.insert(point.first);
    }
    std::set<double> got;
    for (const Candidate& c : r.candidates) {
        EXPECT_EQ(c.status, Candidate::Status::Admissible) << c.alphaHat; // all pass phase 2 here
        EXPECT_EQ(c.batchesPassed, 3);
        EXPECT_EQ(c.pi.rho_f, c.alphaHat);
        got.insert(c.alphaHat);
    }
    EXPECT_EQ(got, expected);
    // By hand: the dichotomy ends at 0.6875 (0, 1, 0.5, 0.75, 0.625, 0.6875), the grid is 0.6875,
    // 0.5875, ..., 0.0875, 0; 0.5875 violates the constraints, 0.2875 and 0.3875 sit on the cost
    // bump, and each of the other five is cheaper than every point of lower load.
    EXPECT_EQ(top, 0.6875);
    ASSERT_EQ(expected.size(), 5u);
    const std::vector<double> byHand{0.0, 0.0875, 0.1875, 0.4875, 0.6875};
    size_t h = 0;
    for (double a : expected) // the grid steps by repeated subtraction of eps: within rounding
        EXPECT_NEAR(a, byHand[h++], 1e-12);
    EXPECT_EQ(static_cast<int>(r.candidates.size()), certificateTrials(o, r.candidates));
    EXPECT_EQ(certificateTrials(o, r.candidates), 5);
    EXPECT_DOUBLE_EQ(r.certifiedEta, certifiedEta(r.scenariosPerSurvivor, 5, o.delta, 0, o.certification));
    for (size_t i = 0; i < r.candidates.size(); ++i)
        EXPECT_EQ(r.candidates[i].index, static_cast<int>(i));
    EXPECT_LE(static_cast<long long>(r.candidates.size()), o.maxCandidates());

    // The certified front over everything: all five, lowest load first, cost falling.
    const auto front = certifiedFront(r.candidates);
    ASSERT_EQ(front.size(), 5u);
    for (size_t i = 1; i < front.size(); ++i) {
        EXPECT_LT(front[i - 1]->load(), front[i]->load());
        EXPECT_GT(front[i - 1]->meanCost(), front[i]->meanCost());
    }
}

TEST(FrontSearch, IdenticalSettingsAreCertifiedOnceAndCountedWithTheirMultiplicity)
{
    Fake f;
    StudyOptions o;
    const StudyResult r = frontStudy(f, {ones(), ones()}, o); // two sigma, one landscape
    ASSERT_EQ(r.candidates.size(), 10u);
    const auto distinct = distinctSettings(admissibleByCost(r.candidates));
    ASSERT_EQ(distinct.size(), 5u);
    for (const auto& [c, times] : distinct)
        EXPECT_EQ(times, 2) << c->alphaHat;
    // Phase 2 ran each distinct setting once per batch: 5 settings x 2 batches.
    int phase2 = 0;
    for (const EvalRequest& call : f.calls)
        phase2 += call.batch > 0;
    EXPECT_EQ(phase2, 10);
    EXPECT_EQ(certifiedFront(r.candidates).size(), 10u); // equal points are all kept (each is on the front)
}

TEST(FrontSearch, NonDominatedByHand)
{
    // (cost, load): 1 beats 2 in both; 3 and 4 are equal; 0 and 1 trade off.
    const std::vector<std::pair<double, double>> p{{1, 5}, {2, 2}, {3, 3}, {2.5, 1}, {2.5, 1}};
    EXPECT_EQ(nonDominated(p), (std::vector<size_t>{0, 1, 3, 4}));
    EXPECT_TRUE(nonDominated({}).empty());
    EXPECT_EQ(parseEnum<AlphaSearch>("front"), AlphaSearch::Front);
}

TEST(ClosedLoopTap, KeepsAtMostOneClosedLoopPerIntervalAndHandsEachOutOnce)
{
    ClosedLoopTap every(0.0); // no interval: every offer is kept
    EXPECT_FALSE(every.newerThan(0)) << "nothing offered yet";
    ClosedLoopResult r;
    r.cost = 1.5;
    every.offer(EvalRequest{DesignVector{}, 2}, 3, r);
    const auto first = every.newerThan(0);
    ASSERT_TRUE(first);
    EXPECT_EQ(first->serial, 1);
    EXPECT_EQ(first->request.batch, 2);
    EXPECT_EQ(first->scenario, 3);
    EXPECT_EQ(first->result.cost, 1.5);
    EXPECT_FALSE(every.newerThan(first->serial)) << "a poll that finds nothing new gets nothing";
    r.cost = 2.5;
    every.offer(EvalRequest{DesignVector{}, 0}, 0, r);
    const auto second = every.newerThan(first->serial);
    ASSERT_TRUE(second);
    EXPECT_EQ(second->serial, 2);
    EXPECT_EQ(second->result.cost, 2.5);
    EXPECT_EQ(first->result.cost, 1.5) << "a sample a view holds is not touched by the next one";

    ClosedLoopTap rare(3600.0); // the first offer opens the interval, the rest fall in it
    rare.offer(EvalRequest{}, 0, r);
    EXPECT_FALSE(rare.wants());
    rare.offer(EvalRequest{}, 1, r);
    const auto kept = rare.newerThan(0);
    ASSERT_TRUE(kept);
    EXPECT_EQ(kept->serial, 1);
    EXPECT_EQ(kept->scenario, 0);
}

// Jobs offer closed loops while a reader polls and keeps what it got, as the workbench's live view
// does. Every sample read is whole (its vectors as long as they were written, its values those of
// one offer) whatever the interleaving; the ThreadSanitizer build runs this too.
TEST(ClosedLoopTap, ReadersOnOtherThreadsOnlySeeWholeSamples)
{
    ClosedLoopTap tap(0.0);
    std::atomic<bool> stop{false};
    std::vector<ClosedLoopTap::Snapshot> held;
    std::thread reader([&] {
        long seen = 0;
        auto poll = [&] {
            if (auto s = tap.newerThan(seen)) {
                seen = s->serial;
                held.push_back(std::move(s));
            }
        };
        while (!stop.load())
            poll();
        poll(); // the last offer, at least
    });
    std::vector<std::thread> writers;
    for (int w = 0; w < 2; ++w)
        writers.emplace_back([&, w] {
            for (int i = 1; i <= 400; ++i) {
                ClosedLoopResult r;
                r.cost = w * 1000 + i;
                r.t.assign(static_cast<size_t>(i), r.cost); // length and values tell one offer
                tap.offer(EvalRequest{DesignVector{}, w}, i, r);
            }
        });
    for (auto& t : writers)
        t.join();
    stop = true;
    reader.join();
    ASSERT_FALSE(held.empty());
    long last = 0;
    for (const auto& s : held) {
        EXPECT_GT(s->serial, last) << "each sample handed out once, in order";
        last = s->serial;
        ASSERT_EQ(s->result.t.size(), static_cast<size_t>(s->scenario));
        EXPECT_EQ(s->result.cost, s->request.batch * 1000 + s->scenario);
        for (double v : s->result.t)
            ASSERT_EQ(v, s->result.cost);
    }
}

TEST(LongRunStudy, ALoopThatDoesNotSettleExcludesInPhaseTwoAndTheScanBacksOff)
{
    // Real time up to alpha 0.9. Above alpha 0.5 the loops of batch 2 do not settle: the paper's
    // window would have certified those settings. The admissible search keeps A0's verdicts, so
    // it certifies alpha_hat in (0.75, 0.9], which then fails in phase 2 at batch 2, scenario 1,
    // for what the loop did, said in the exclusion.
    Fake f;
    f.decide = [](double a, int batch, int s) {
        ScenarioOutcome o = ok();
        o.realTime = a <= 0.9;
        if (a > 0.5 && batch == 2 && s == 1) {
            o.settles = false;
            o.detail = "it turned away: J_ol - J_s went from 1 at t = 2 s to 3 at t = 2.5 s";
        }
        return o;
    };
    SerialExecutor ex(f);
    EvaluationCache cache;
    StudyOptions o = options(1, 4, 0.15);
    o.alphaSearch = AlphaSearch::Admissible;
    StudyResult r = runStudy(o, {ones()}, ex, cache);
    const Candidate& c = r.candidates[0];
    ASSERT_EQ(c.status, Candidate::Status::Excluded);
    EXPECT_EQ(c.exclusion.condition, Condition::Settle);
    EXPECT_EQ(c.exclusion.batch, 2);
    EXPECT_EQ(c.exclusion.scenario, 1);
    EXPECT_EQ(c.exclusion.describe(),
              "does not settle: it turned away: J_ol - J_s went from 1 at t = 2 s to 3 at t = 2.5 s");
    EXPECT_EQ(r.excludedAfterBatch, (std::vector<int>{0, 0, 1, 1}));
    // Where A0 itself shows it, the scan finds the alpha below that settles.
    f.decide = [](double a, int, int s) {
        ScenarioOutcome o = ok();
        o.realTime = a <= 0.9;
        o.settles = !(a > 0.5 && s == 1);
        return o;
    };
    EvaluationCache fresh;
    StudyResult scanned = runStudy(o, {ones()}, ex, fresh);
    EXPECT_EQ(scanned.candidates[0].status, Candidate::Status::Admissible);
    EXPECT_LE(scanned.candidates[0].alphaHat, 0.5);
    EXPECT_GT(scanned.candidates[0].alphaHat, 0.5 - 0.15 - 1e-12);
}

TEST(DesignBounds, IssuesNameTheComponentAndKindAndValidateSaysTheFirst)
{
    DesignBounds b;
    EXPECT_TRUE(b.issues().empty());
    EXPECT_NO_THROW(b.validate());
    b.nPredMin = 26; // above N_pred_max 25
    b.logPenalties = true;
    b.rhoCstrMin = 0;
    const auto all = b.issues();
    ASSERT_EQ(all.size(), 2u);
    EXPECT_EQ(all[0].kind, BoundsIssue::Kind::Crossed);
    EXPECT_EQ(all[0].component, kNPred);
    EXPECT_EQ(all[1].kind, BoundsIssue::Kind::LogScaleNeedsPositive);
    EXPECT_EQ(all[1].component, kRhoCstr);
    try {
        b.validate();
        ADD_FAILURE() << "crossed bounds validated";
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "design bounds: need 1 <= N_pred_min <= N_pred_max <= 10000");
    }
    DesignBounds far;
    far.kappaMax = kMaxKappa + 1;
    far.sigmaMax = 0;
    const auto out = far.issues();
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[0].kind, BoundsIssue::Kind::OutOfRange);
    EXPECT_EQ(out[0].component, kKappa);
    EXPECT_EQ(out[1].component, -1) << "sigma_max is no component";
}

TEST(FrontSearch, ASettingDominatedOnA0TakesItsSigmasPlaceWhenTheFrontFailsPhaseTwo)
{
    // One sigma, alpha = rho_f, real-time everywhere, equal loads: on A0 the cheapest setting,
    // alpha = 0, dominates all the others. It fails batch 2; every other setting passes everything.
    // The settings A0 dominated are not lost: the cheapest of them, alpha = 0.25, goes on and is
    // certified.
    Fake f;
    f.decide = [](double a, int batch, int s) {
        ScenarioOutcome o = ok(1.0 + a + 0.01 * s);
        o.cRT = -0.5; // one load for all
        o.constraints = !(a == 0.0 && batch == 2);
        return o;
    };
    SerialExecutor ex(f);
    EvaluationCache cache;
    StudyOptions o = options(1, 4, 0.25);
    o.alphaSearch = AlphaSearch::Front;
    const StudyResult r = runStudy(o, {ones()}, ex, cache);
    ASSERT_EQ(r.candidates.size(), 2u) << "the sigma's setting, then the one its reserve sent on";
    EXPECT_EQ(r.candidates[0].alphaHat, 0.0);
    EXPECT_EQ(r.candidates[0].status, Candidate::Status::Excluded);
    EXPECT_EQ(r.candidates[0].exclusion.batch, 2);
    EXPECT_EQ(r.candidates[1].index, 1);
    EXPECT_EQ(r.candidates[1].alphaHat, 0.25);
    EXPECT_EQ(r.candidates[1].status, Candidate::Status::Admissible);
    EXPECT_EQ(r.candidates[1].batchesPassed, 4) << "A0 and batches 1 to 3, the batch that excluded the other too";
    EXPECT_EQ(r.admissibleByCost(), std::vector<int>{1});
    // Both entered phase 2: the certificate counts both.
    EXPECT_EQ(certificateTrials(o, r.candidates), 2);
    EXPECT_EQ(r.excludedAfterBatch, (std::vector<int>{0, 0, 1, 1}));
    // Only the reserve's cheapest went on: 0.5, 0.75 and 1 never ran a batch after A0.
    for (const EvalRequest& call : f.calls) {
        if (call.batch > 0) {
            EXPECT_TRUE(call.pi.rho_f == 0.0 || call.pi.rho_f == 0.25) << call.pi.rho_f << " on batch " << call.batch;
        }
    }
    // A study resumed from what was stored gives the same, with nothing evaluated again.
    Fake again;
    again.decide = [](double, int, int) -> ScenarioOutcome { throw std::logic_error("evaluated again"); };
    SerialExecutor ex2(again);
    const StudyResult resumed = runStudy(o, {ones()}, ex2, cache);
    EXPECT_EQ(resumed.candidates, r.candidates);
}

TEST(StudyOptions, TheLargestStudyIsCountedByHand)
{
    // eps = 0.15: phase 1 runs at most 3 + ceil(log2(1/eps)) + ceil(1/eps) = 3 + 3 + 7 = 13 loops
    // per sigma on A0; phase 2 at most every setting it may certify through the other batches.
    StudyOptions o = recommendedStudyOptions();
    o.eps = 0.15;
    o.nTrials = 10;
    o.nBatches = 3;
    o.batchSize = 4;
    o.alphaSearch = AlphaSearch::Admissible; // one setting per sigma
    EXPECT_EQ(o.maxCandidates(), 10);
    EXPECT_DOUBLE_EQ(o.maxClosedLoops(), 4.0 * (10 * 13 + 10 * 2));
    o.alphaSearch = AlphaSearch::Front; // floor(1/eps) + 2 = 8 points of the grid per sigma
    EXPECT_EQ(o.maxCandidates(), 80);
    EXPECT_DOUBLE_EQ(o.maxClosedLoops(), 4.0 * (10 * 13 + 80 * 2));
}
