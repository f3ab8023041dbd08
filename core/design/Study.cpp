#include "design/Study.h"

#include "design/FailureClassifier.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace mpct {

std::string Exclusion::describe() const
{
    std::string s = conditionWords(condition);
    if (!detail.empty())
        s.append(": ").append(detail);
    return s;
}

void StudyOptions::validate() const
{
    auto need = [](bool ok, const char* what) {
        if (!ok)
            throw std::invalid_argument(std::string("study: ") + what);
    };
    auto finite = [](double v) { return std::isfinite(v); };
    need(nTrials >= 1 && nTrials <= kMaxTrials, "trials (--trials) must be in [1, 1000000]");
    need(nBatches >= 1 && nBatches <= kMaxBatches, "batches (--batches) must be in [1, 100000]");
    need(batchSize >= 1 && batchSize <= kMaxBatches, "batch size (--batch-size) must be in [1, 100000]");
    need(static_cast<long long>(nBatches) * batchSize <= kMaxScenarios,
         "batches x batch size must be at most 10000000 scenarios");
    need(eps >= kMinEps && eps < 1,
         "eps (--eps) must be in [0.001, 1): the admissible and front searches evaluate up to 1 / eps + 2 alphas per "
         "candidate");
    need(finite(eval.sim.T) && eval.sim.T > 0, "T (--T) must be > 0");
    need(finite(eval.sim.devAcc) && eval.sim.devAcc > 0, "dev_acc (--dev-acc) must be > 0");
    need(finite(eval.sim.gamma) && eval.sim.gamma > 0, "gamma (--gamma) must be > 0");
    need(finite(eval.sim.cMax) && eval.sim.cMax >= 0, "c_max (--c-max) must be >= 0");
    need(finite(eval.solver.tol) && eval.solver.tol > 0, "the solver tolerance must be > 0");
    need(delta > 0 && delta < 1, "delta (--delta) must be in (0, 1)");
    need(admittedFailures >= 0, "admitted failures must be >= 0");
    bounds.validate();
    need(recertified.size() <= 1, "a re-certification holds one setting");
    if (!recertified.empty()) {
        recertified.front().pi.validate();
        need(recertified.front().index >= 0 && recertified.front().index < maxCandidates(),
             "the re-certified candidate's index must be below the number of settings the study may certify");
        need(!sampleSolver, "a re-certification runs one solver");
    }
    eval.checkDevices("");
    if (!eval.devices.empty()) {
        for (SolverKind k : solvers())
            if (!eval.deviceFor(k))
                throw std::invalid_argument(std::string("study: the device profiles have none for the solver ") +
                                            toString(k) + " (calibrate it: mpctuner calibrate --solver " + toString(k) +
                                            ")");
    }
}

void checkStudyForProblem(const Problem& problem, const StudyOptions& o)
{
    checkHorizon(problem, o.eval.sim);
    if (o.eval.sim.horizon != Horizon::Window)
        return;
    // The slowest setting of the search space has the fewest updates in T.
    const double tauU = o.bounds.kappaMax * problem.tau;
    if (std::lround(o.eval.sim.T / tauU) >= 2)
        return;
    int kappa = o.bounds.kappaMax;
    while (kappa > 1 && std::lround(o.eval.sim.T / (kappa * problem.tau)) < 2)
        --kappa;
    char b[400];
    std::snprintf(b, sizeof b,
                  "T (--T) = %g s is shorter than 1.5 updating periods of the slowest setting (kappa %d: tau_u = %g "
                  "s): it would get one update, and the paper's contraction J_ol(m) <= gamma J_ol(1) cannot hold with "
                  "m = 1; use --T %g or more, --kappa-max %d, or the long run (--horizon long-run)",
                  o.eval.sim.T, o.bounds.kappaMax, tauU, 1.5 * tauU, kappa);
    throw std::invalid_argument(b);
}

long long StudyOptions::maxCandidates() const
{
    // The front's grid: alpha_hat, alpha_hat - eps, ..., and 0: at most floor(1 / eps) + 2 points.
    const long long perSigma = alphaSearch == AlphaSearch::Front ? static_cast<long long>(1.0 / eps) + 2 : 1;
    return static_cast<long long>(nTrials) * perSigma;
}

int certificateTrials(const StudyOptions& options, const std::vector<Candidate>& candidates)
{
    return std::max(options.nTrials, static_cast<int>(candidates.size()));
}

std::vector<size_t> nonDominated(const std::vector<std::pair<double, double>>& costLoad)
{
    std::vector<size_t> out;
    for (size_t i = 0; i < costLoad.size(); ++i) {
        const auto [ci, li] = costLoad[i];
        bool dominated = false;
        for (size_t j = 0; j < costLoad.size() && !dominated; ++j) {
            const auto [cj, lj] = costLoad[j];
            dominated = cj <= ci && lj <= li && (cj < ci || lj < li);
        }
        if (!dominated)
            out.push_back(i);
    }
    return out;
}

std::vector<const Candidate*> certifiedFront(const std::vector<Candidate>& candidates)
{
    std::vector<const Candidate*> admissible;
    std::vector<std::pair<double, double>> points;
    for (const Candidate& c : candidates)
        if (c.status == Candidate::Status::Admissible) {
            admissible.push_back(&c);
            points.emplace_back(c.meanCost(), c.load());
        }
    std::vector<const Candidate*> front;
    for (size_t i : nonDominated(points))
        front.push_back(admissible[i]);
    std::stable_sort(front.begin(), front.end(), [](const Candidate* a, const Candidate* b) {
        return a->load() != b->load() ? a->load() < b->load() : a->meanCost() < b->meanCost();
    });
    return front;
}

std::vector<SolverKind> StudyOptions::solvers() const
{
    if (sampleSolver)
        return {SolverKind::Ipopt, SolverKind::Fast};
    return {eval.solverKind};
}

std::vector<std::pair<const Candidate*, int>> distinctSettings(const std::vector<const Candidate*>& settings)
{
    std::vector<std::pair<const Candidate*, int>> out;
    std::vector<EvaluationCache::Key> keys;
    for (const Candidate* c : settings) {
        const EvaluationCache::Key k = EvaluationCache::keyOf(EvalRequest{c->pi, 0, EvalMode::All, c->solver});
        const auto at = std::find(keys.begin(), keys.end(), k);
        if (at == keys.end()) {
            keys.push_back(k);
            out.emplace_back(c, 1);
        } else {
            ++out[static_cast<size_t>(at - keys.begin())].second;
        }
    }
    return out;
}

StudyOptions recommendedStudyOptions()
{
    StudyOptions o = paperStudyOptions();
    o.eval.solverKind = SolverKind::Fast;
    // The front: on every problem measured it gives a real choice where the admissible search
    // can collapse to one setting (the cart-pole: 1 distinct of 100, the front 33), at about the
    // same time on PVTOL (README, "Which alpha search by default").
    o.alphaSearch = AlphaSearch::Front;
    o.eval.sim.horizon = Horizon::LongRun;
    return o;
}

StudyOptions paperStudyOptions()
{
    StudyOptions o; // the struct's defaults are the paper's sizes and conditions
    o.eval.solverKind = SolverKind::Ipopt;
    o.alphaSearch = AlphaSearch::RealTime;
    o.eval.sim.horizon = Horizon::Window;
    return o;
}

bool collapsedAtAlphaOne(const StudyOptions& o, const std::vector<Candidate>& candidates)
{
    if (o.alphaSearch != AlphaSearch::RealTime || candidates.empty())
        return false;
    int atOne = 0;
    for (const Candidate& c : candidates) {
        if (c.status != Candidate::Status::Excluded)
            return false;
        atOne += c.exclusion.alpha == 1.0;
    }
    return 2 * atOne >= static_cast<int>(candidates.size());
}

EvaluationCache::Key EvaluationCache::keyOf(const EvalRequest& r)
{
    const DesignVector& p = r.pi;
    return Key{p.kappa, p.nSteps(), p.N_pred, p.n_ctr, p.max_iter, p.rho_f, p.rho_cstr, r.batch, r.mode, r.solver};
}

const BatchEvaluation* EvaluationCache::find(const EvalRequest& r) const
{
    auto it = m_map.find(keyOf(r));
    return it == m_map.end() ? nullptr : &it->second;
}

void EvaluationCache::insert(const EvalRequest& r, const BatchEvaluation& e) { m_map[keyOf(r)] = e; }

void SerialExecutor::run(const std::vector<EvalRequest>& requests,
                         const std::function<void(size_t, const BatchEvaluation&)>& done,
                         const std::function<bool()>& cancelled)
{
    for (size_t i = 0; i < requests.size(); ++i) {
        if (cancelled && cancelled())
            return;
        try {
            done(i, m_eval.evaluate(requests[i], cancelled));
        } catch (const EvaluationCancelled&) {
            return;
        }
    }
}

std::vector<const Candidate*> admissibleByCost(const std::vector<Candidate>& candidates)
{
    std::vector<const Candidate*> out;
    for (const auto& c : candidates)
        if (c.status == Candidate::Status::Admissible)
            out.push_back(&c);
    std::stable_sort(out.begin(), out.end(),
                     [](const Candidate* a, const Candidate* b) { return a->meanCost() < b->meanCost(); });
    return out;
}

std::vector<int> StudyResult::admissibleByCost() const
{
    std::vector<int> idx;
    for (const Candidate* c : mpct::admissibleByCost(candidates))
        idx.push_back(c->index);
    return idx;
}

std::vector<Sigma> sampleCandidates(const StudyOptions& o)
{
    Rng rng(o.seed);
    std::vector<Sigma> out;
    for (int i = 0; i < o.nTrials; ++i)
        out.push_back(sampleSigma(rng, o.bounds.sigmaMax));
    return out;
}

std::vector<SolverKind> candidateSolvers(const StudyOptions& o)
{
    std::vector<SolverKind> out(static_cast<size_t>(o.nTrials), o.eval.solverKind);
    if (o.sampleSolver) {
        Rng rng(o.seed ^ 0x50173E5D50173E5Dull);
        for (auto& s : out)
            s = rng.uniformInt(0, 1) ? SolverKind::Fast : SolverKind::Ipopt;
    }
    return out;
}

std::vector<std::vector<Scenario>> drawBatches(const Problem& p, const StudyOptions& o)
{
    const auto all = drawScenarios(p, o.scenarioSeed, o.nBatches * o.batchSize);
    std::vector<std::vector<Scenario>> batches(static_cast<size_t>(o.nBatches));
    for (size_t i = 0; i < all.size(); ++i)
        batches[i / static_cast<size_t>(o.batchSize)].push_back(all[i]);
    return batches;
}

namespace {

/// Phase-1 state of one candidate: the dichotomy on alpha.
struct Dichotomy {
    /// AtZero, AtOne, Bisect: the paper's real-time dichotomy. Scan (admissible search only):
    /// from the real-time alpha down in steps of eps, the first alpha that passes everything.
    /// Grid (front search only): every alpha from the real-time one down to 0 in steps of eps.
    enum class Stage { AtZero, AtOne, Bisect, Scan, Grid, Done } stage = Stage::AtZero;
    double lo = 0.0, hi = 1.0;
    double pending = 0.0;       ///< alpha of the outstanding request
    BatchEvaluation atLo;       ///< outcome at lo (real-time feasible)
    BatchEvaluation atRealTime; ///< the failing outcome at the real-time alpha, while scanning
    double realTimeAlpha = 0.0;
    std::vector<std::pair<double, BatchEvaluation>> grid; ///< front search: (alpha, outcome on A0)
};

/// Mean closed-loop cost and load (worst C_RT + 1) of an outcome.
std::pair<double, double> costLoadOf(const BatchEvaluation& e)
{
    double cost = 0.0, worst = -1e300;
    for (const auto& s : e.scenarios) {
        cost += s.cost;
        worst = std::max(worst, s.cRT);
    }
    return {e.scenarios.empty() ? 0.0 : cost / static_cast<double>(e.scenarios.size()), worst + 1.0};
}

void absorb(Candidate& c, const BatchEvaluation& e)
{
    for (const auto& s : e.scenarios) {
        c.cumulatedCost += s.cost;
        c.worstCRT = std::max(c.worstCRT, s.cRT);
        c.worstCGamma = std::max(c.worstCGamma, s.cGamma);
        c.worstCCstr = std::max(c.worstCCstr, s.cCstr);
    }
    c.scenariosPassed += static_cast<int>(e.scenarios.size());
    ++c.batchesPassed;
}

/// Excluded for what scenario `scenario` of `e` failed (a real-time failure when there is none:
/// an evaluation that ran no scenario).
void exclude(Candidate& c, int batch, const BatchEvaluation& e, int scenario, double alpha)
{
    c.status = Candidate::Status::Excluded;
    c.exclusion = Exclusion{batch, scenario, Condition::RealTime, {}, alpha};
    if (scenario >= 0 && scenario < static_cast<int>(e.scenarios.size())) {
        const ScenarioOutcome& o = e.scenarios[static_cast<size_t>(scenario)];
        c.exclusion.condition = o.failedCondition();
        c.exclusion.detail = o.why();
    }
}

/// A setting's indicators recomputed from what it had before a wave (`from`) and the batches it
/// passed in the wave, in batch order, so that its sums are the paper order's whatever order the
/// batches ran in.
void reaggregate(Candidate& c, const Candidate& from, const std::vector<const BatchEvaluation*>& passed)
{
    c.cumulatedCost = from.cumulatedCost;
    c.scenariosPassed = from.scenariosPassed;
    c.batchesPassed = from.batchesPassed;
    c.worstCRT = from.worstCRT;
    c.worstCGamma = from.worstCGamma;
    c.worstCCstr = from.worstCCstr;
    for (const BatchEvaluation* e : passed)
        if (e)
            absorb(c, *e);
}

int firstNotRealTime(const BatchEvaluation& e)
{
    for (size_t i = 0; i < e.scenarios.size(); ++i)
        if (stopsAfter(EvalMode::RealTime, e.scenarios[i]))
            return static_cast<int>(i);
    return -1;
}

} // namespace

StudyResult runStudy(const StudyOptions& o, const std::vector<Sigma>& sigmas, Executor& executor,
                     EvaluationCache& cache, StudyObserver* obs)
{
    o.validate();
    StudyResult res;
    res.delta = o.delta;
    res.scenariosPerSurvivor = static_cast<long>(o.nBatches) * o.batchSize;
    res.excludedAfterBatch.assign(static_cast<size_t>(o.nBatches), 0);
    const bool recertification = !o.recertified.empty();
    if (recertification) {
        // The one setting, as it was, to be certified anew with this study's solver.
        const Candidate& from = o.recertified.front();
        Candidate c;
        c.index = from.index;
        c.sigma = from.sigma;
        c.alphaHat = from.alphaHat;
        c.pi = from.pi;
        c.solver = o.eval.solverKind;
        res.candidates.push_back(c);
    } else {
        const auto solvers = candidateSolvers(o);
        for (size_t i = 0; i < sigmas.size(); ++i) {
            Candidate c;
            c.index = static_cast<int>(i);
            c.sigma = sigmas[i];
            c.solver = i < solvers.size() ? solvers[i] : o.eval.solverKind;
            res.candidates.push_back(c);
        }
    }
    const int n = recertification ? 0 : static_cast<int>(sigmas.size()); // candidates of the dichotomy
    StudyProgress prog;
    prog.evaluationsPlanned =
        recertification ? o.nBatches
                        : n * (2 + static_cast<int>(std::ceil(std::log2(1.0 / o.eps)))) / 2 + n * (o.nBatches - 1) / 4;
    auto cancelled = [&] { return obs && obs->cancelRequested(); };
    auto excludedCount = [&] {
        return static_cast<int>(std::count_if(res.candidates.begin(), res.candidates.end(), [](const Candidate& c) {
            return c.status == Candidate::Status::Excluded;
        }));
    };

    // Evaluates a round of requests (one per index in `owners`), with dedup and cache.
    auto evaluateRound = [&](const std::vector<EvalRequest>& reqs) {
        std::vector<const BatchEvaluation*> out(reqs.size(), nullptr);
        std::vector<EvalRequest> todo;
        std::vector<std::vector<size_t>> users;
        std::map<EvaluationCache::Key, size_t> inRound;
        for (size_t i = 0; i < reqs.size(); ++i) {
            if (const BatchEvaluation* hit = cache.find(reqs[i])) {
                out[i] = hit;
                ++res.cacheHits;
                continue;
            }
            auto key = EvaluationCache::keyOf(reqs[i]);
            auto it = inRound.find(key);
            if (it != inRound.end()) {
                users[it->second].push_back(i);
                ++res.cacheHits;
                continue;
            }
            inRound[key] = todo.size();
            todo.push_back(reqs[i]);
            users.push_back({i});
        }
        executor.run(
            todo,
            [&](size_t k, const BatchEvaluation& e) {
                cache.insert(todo[k], e);
                ++res.evaluationsRun;
                res.closedLoopsRun += static_cast<long>(e.scenarios.size());
                ++prog.evaluationsDone;
                if (obs) {
                    obs->evaluated(todo[k], e);
                    obs->progress(prog);
                }
            },
            cancelled);
        for (size_t k = 0; k < todo.size(); ++k)
            for (size_t i : users[k])
                out[i] = cache.find(todo[k]);
        return out; // null entries: cancelled before they ran
    };
    // A round is complete unless the study was cancelled during it.
    auto interrupted = [&](const std::vector<const BatchEvaluation*>& outcomes) {
        res.cancelled = cancelled() || std::find(outcomes.begin(), outcomes.end(), nullptr) != outcomes.end();
        return res.cancelled;
    };

    // ---------------- phase 1: dichotomy on A0 ----------------
    std::vector<Dichotomy> dich(static_cast<size_t>(n));
    const bool admissibleSearch = o.alphaSearch == AlphaSearch::Admissible;
    const bool frontSearch = o.alphaSearch == AlphaSearch::Front;
    struct Extra {
        int sigma;
        double alpha;
        BatchEvaluation onA0;
    };
    std::vector<Extra> frontExtra; // the front's further settings, added after phase 1 (in sigma order)
    // The learned order's classifier starts from every verdict phase 1 reaches with all conditions.
    const bool learnedOrder = o.workOrder == WorkOrder::Learned;
    FailureClassifier classifier;
    auto learnA0 = [&](const Candidate& c, double alpha, const BatchEvaluation& e) {
        if (learnedOrder)
            classifier.add(featuresOf(piOf(c.sigma, alpha, o.bounds), o.bounds, A0Margins::of(e), o.eval.sim.cMax),
                           e.firstFailure() >= 0);
    };
    prog.phase = 1;
    if (recertification) {
        // No dichotomy: the setting is fixed; A0 with every condition, then phase 2 as usual.
        Candidate& c = res.candidates.front();
        const auto outcomes = evaluateRound({EvalRequest{c.pi, 0, EvalMode::All, c.solver}});
        if (interrupted(outcomes))
            return res;
        const int bad = outcomes.front()->firstFailure();
        if (bad >= 0) {
            exclude(c, 0, *outcomes.front(), bad, c.alphaHat);
        } else {
            c.status = Candidate::Status::Admissible;
            absorb(c, *outcomes.front());
        }
        if (obs)
            obs->candidatesUpdated(res.candidates);
    }
    while (n > 0) {
        std::vector<EvalRequest> reqs;
        std::vector<int> owners;
        for (int i = 0; i < n; ++i) {
            Dichotomy& d = dich[static_cast<size_t>(i)];
            if (d.stage == Dichotomy::Stage::Done)
                continue;
            const bool everyCondition = d.stage == Dichotomy::Stage::Scan || d.stage == Dichotomy::Stage::Grid;
            if (!everyCondition)
                d.pending = d.stage == Dichotomy::Stage::AtZero  ? 0.0
                            : d.stage == Dichotomy::Stage::AtOne ? 1.0
                                                                 : 0.5 * (d.lo + d.hi);
            reqs.push_back(EvalRequest{piOf(sigmas[static_cast<size_t>(i)], d.pending, o.bounds), 0,
                                       everyCondition ? EvalMode::All : EvalMode::RealTime,
                                       res.candidates[static_cast<size_t>(i)].solver});
            owners.push_back(i);
        }
        if (reqs.empty())
            break;
        const auto outcomes = evaluateRound(reqs);
        if (interrupted(outcomes))
            return res;
        for (size_t k = 0; k < owners.size(); ++k) {
            Candidate& c = res.candidates[static_cast<size_t>(owners[k])];
            Dichotomy& d = dich[static_cast<size_t>(owners[k])];
            const BatchEvaluation& e = *outcomes[k];
            ++c.dichotomyEvaluations;
            const bool rt = e.allRealTime();
            bool finished = false;
            switch (d.stage) {
            case Dichotomy::Stage::AtZero:
                if (!rt) {
                    // Not real-time, or a numerical failure (NaN, Inf, a solver error), which is
                    // said as such. Every sigma shares the alpha = 0 setting: where it fails
                    // numerically (too crude, not too slow), the admissible and front searches go
                    // on from larger alphas, and the candidate is excluded for it only if no
                    // larger alpha is real-time (lo stays 0 with this outcome).
                    const int bad = firstNotRealTime(e);
                    const bool numerical = bad >= 0 && e.scenarios[static_cast<size_t>(bad)].failed;
                    if (numerical && o.alphaSearch != AlphaSearch::RealTime) {
                        if (res.alphaZeroFailures++ == 0)
                            res.alphaZeroFailure = e.scenarios[static_cast<size_t>(bad)].failure;
                        d.atLo = e;
                        d.stage = Dichotomy::Stage::AtOne;
                        break;
                    }
                    c.pi = piOf(c.sigma, 0.0, o.bounds); // the setting that failed
                    exclude(c, 0, e, bad, 0.0);
                    d.stage = Dichotomy::Stage::Done;
                    continue;
                }
                d.atLo = e;
                d.stage = Dichotomy::Stage::AtOne;
                break;
            case Dichotomy::Stage::AtOne:
                if (rt) {
                    d.lo = 1.0;
                    d.atLo = e;
                    finished = true;
                } else {
                    d.stage = Dichotomy::Stage::Bisect;
                    finished = d.hi - d.lo <= o.eps;
                }
                break;
            case Dichotomy::Stage::Bisect:
                if (rt) {
                    d.lo = d.pending;
                    d.atLo = e;
                } else {
                    d.hi = d.pending;
                }
                finished = d.hi - d.lo <= o.eps;
                break;
            case Dichotomy::Stage::Scan:
                if (e.firstFailure() >= 0)
                    learnA0(c, d.pending, e);
                if (e.firstFailure() < 0) {
                    d.lo = d.pending;
                    d.atLo = e;
                    finished = true;
                } else if (d.pending <= 0.0) {
                    // Nothing below passes either: excluded for what failed at the real-time alpha.
                    d.lo = d.realTimeAlpha;
                    d.atLo = d.atRealTime;
                    finished = true;
                } else {
                    d.pending = std::max(0.0, d.pending - o.eps);
                }
                break;
            case Dichotomy::Stage::Grid:
                learnA0(c, d.pending, e);
                d.grid.emplace_back(d.pending, e);
                finished = d.pending <= 0.0;
                d.pending = std::max(0.0, d.pending - o.eps);
                break;
            case Dichotomy::Stage::Done: break;
            }
            if (!finished)
                continue;
            if (frontSearch && d.stage != Dichotomy::Stage::Grid) {
                // The real-time interval is [0, lo]: its eps grid from the top (lo's outcome is
                // complete: it was real-time, so nothing stopped it early).
                d.stage = Dichotomy::Stage::Grid;
                d.realTimeAlpha = d.lo;
                d.atRealTime = d.atLo;
                d.grid.emplace_back(d.lo, d.atLo);
                learnA0(c, d.lo, d.atLo);
                d.pending = std::max(0.0, d.lo - o.eps);
                if (d.lo > 0.0)
                    continue;
            }
            if (frontSearch) {
                // The settings that pass A0 and that no other of this sigma dominates; identical
                // settings (the integer components round alike) once, the highest alpha's.
                std::vector<std::pair<double, double>> points;
                std::vector<size_t> passing;
                std::vector<EvaluationCache::Key> keys;
                for (size_t g = 0; g < d.grid.size(); ++g) {
                    const auto key = EvaluationCache::keyOf(
                        EvalRequest{piOf(c.sigma, d.grid[g].first, o.bounds), 0, EvalMode::All, c.solver});
                    if (d.grid[g].second.firstFailure() >= 0 || std::find(keys.begin(), keys.end(), key) != keys.end())
                        continue;
                    keys.push_back(key);
                    passing.push_back(g);
                    points.push_back(costLoadOf(d.grid[g].second));
                }
                d.stage = Dichotomy::Stage::Done;
                const std::vector<size_t> kept = nonDominated(points);
                if (kept.empty()) {
                    c.alphaHat = d.realTimeAlpha;
                    c.pi = piOf(c.sigma, c.alphaHat, o.bounds);
                    const int bad = d.atRealTime.firstFailure();
                    exclude(c, 0, d.atRealTime, bad, c.alphaHat);
                    continue;
                }
                for (size_t m = 0; m < kept.size(); ++m) {
                    const auto& [alpha, outcome] = d.grid[passing[kept[m]]];
                    if (m == 0) {
                        c.alphaHat = alpha;
                        c.pi = piOf(c.sigma, alpha, o.bounds);
                        c.status = Candidate::Status::Admissible;
                        absorb(c, outcome);
                    } else {
                        frontExtra.push_back({owners[k], alpha, outcome});
                    }
                }
                continue;
            }
            if (admissibleSearch && d.stage != Dichotomy::Stage::Scan && d.atLo.firstFailure() >= 0 && d.lo > 0.0) {
                learnA0(c, d.lo, d.atLo);
                d.stage = Dichotomy::Stage::Scan;
                d.realTimeAlpha = d.lo;
                d.atRealTime = d.atLo;
                d.pending = std::max(0.0, d.lo - o.eps);
                continue;
            }
            // A scan that found nothing ends at the real-time alpha, whose verdict was learned.
            if (d.stage != Dichotomy::Stage::Scan || d.atLo.firstFailure() < 0)
                learnA0(c, d.lo, d.atLo);
            d.stage = Dichotomy::Stage::Done;
            c.alphaHat = d.lo;
            c.pi = piOf(c.sigma, d.lo, o.bounds);
            const int bad = d.atLo.firstFailure();
            if (bad >= 0) {
                exclude(c, 0, d.atLo, bad, d.lo);
            } else {
                c.status = Candidate::Status::Admissible;
                absorb(c, d.atLo);
            }
        }
        prog.excluded = excludedCount();
        if (obs) {
            obs->progress(prog);
            obs->candidatesUpdated(res.candidates);
        }
    }
    // The front's further settings become candidates of their own, numbered after the sigma, in
    // the order of their sigma and then of decreasing alpha (the same on every run and resume).
    std::stable_sort(frontExtra.begin(), frontExtra.end(),
                     [](const Extra& a, const Extra& b) { return a.sigma < b.sigma; });
    for (const Extra& x : frontExtra) {
        Candidate c;
        c.index = static_cast<int>(res.candidates.size());
        c.sigma = res.candidates[static_cast<size_t>(x.sigma)].sigma;
        c.solver = res.candidates[static_cast<size_t>(x.sigma)].solver;
        c.alphaHat = x.alpha;
        c.pi = piOf(c.sigma, x.alpha, o.bounds);
        c.status = Candidate::Status::Admissible;
        absorb(c, x.onA0);
        res.candidates.push_back(c);
    }
    if (!frontExtra.empty() && obs)
        obs->candidatesUpdated(res.candidates);
    res.excludedAfterBatch[0] = excludedCount();
    if (obs)
        obs->batchFinished(0, res.excludedAfterBatch[0]);

    // ---------------- phase 2: certification batch by batch ----------------
    prog.phase = 2;
    const size_t nb = static_cast<size_t>(o.nBatches);
    std::vector<int> pending; // positions in res.candidates (a re-certification's one candidate keeps its index)
    for (size_t i = 0; i < res.candidates.size(); ++i)
        if (res.candidates[i].status == Candidate::Status::Admissible)
            pending.push_back(static_cast<int>(i));
    // What the classifier sees of a setting: its margins on A0, as phase 1 left them.
    std::vector<SettingFeatures> features(learnedOrder ? res.candidates.size() : 0);
    if (learnedOrder)
        for (int pos : pending) {
            const Candidate& c = res.candidates[static_cast<size_t>(pos)];
            features[static_cast<size_t>(pos)] =
                featuresOf(c.pi, o.bounds, A0Margins{c.worstCCstr, c.worstCGamma, c.worstCRT}, o.eval.sim.cMax);
        }
    std::vector<int> exclusionsAt(nb, 0); // settings excluded at each batch so far (phase 2)
    int excludedSoFar = excludedCount();
    std::vector<double> closest(nb, -1e300);                     // the closest call of each batch's passing scenarios
    std::vector<double> lastSeconds(res.candidates.size(), 0.0); // each setting's last evaluation
    // excludedAfterBatch[b] is set once batch b has run (the first wave runs the batches in order)
    // and grows with later waves' exclusions at or before b; the observer hears of each entry set
    // or changed (with the paper's order, of batch b once, after its round).
    auto tell = [&](size_t b) {
        if (obs)
            obs->batchFinished(static_cast<int>(b), res.excludedAfterBatch[b]);
    };
    const size_t wave = learnedOrder ? static_cast<size_t>(std::max(kLearnedWave, executor.workers()))
                                     : std::max<size_t>(1, pending.size());
    const int rounds = static_cast<int>((pending.size() + wave - 1) / wave) * (o.nBatches - 1);
    int roundsDone = 0;
    bool firstWave = true;
    size_t fittedOn = 0; // examples of the classifier's last fit
    if (pending.empty()) // nobody to certify: the count after every batch is phase 1's
        for (size_t b = 1; b < nb; ++b) {
            res.excludedAfterBatch[b] = res.excludedAfterBatch[0];
            tell(b);
        }
    while (!pending.empty()) {
        // The classifier is fitted again, and the pending settings ranked by it, once it has 10 %
        // more verdicts than at its last fit: on a large study a fit per wave would cost more than
        // the work it orders. Between fits the ranking stands (settings leave it from the front).
        if (learnedOrder && (fittedOn == 0 || 10 * classifier.size() >= 11 * fittedOn)) {
            classifier.fit();
            fittedOn = std::max<size_t>(1, classifier.size());
            std::vector<double> risk(res.candidates.size(), 0.0);
            for (int pos : pending)
                risk[static_cast<size_t>(pos)] = classifier.probability(features[static_cast<size_t>(pos)]);
            std::stable_sort(pending.begin(), pending.end(),
                             [&](int a, int b) { return risk[static_cast<size_t>(a)] > risk[static_cast<size_t>(b)]; });
        }
        const std::vector<int> members(pending.begin(),
                                       pending.begin() + static_cast<std::ptrdiff_t>(std::min(wave, pending.size())));
        pending.erase(pending.begin(), pending.begin() + static_cast<std::ptrdiff_t>(members.size()));
        // Before the first wave nothing is known: it runs the batches in order, as the paper does.
        std::vector<int> order = learnedBatchOrder(exclusionsAt, closest);
        if (!learnedOrder || firstWave)
            std::sort(order.begin(), order.end());
        // Batches out of order: the members' sums are taken again in batch order after the wave
        // (until then the live tables show them in the order run).
        const bool resum = !std::is_sorted(order.begin(), order.end());
        std::vector<Candidate> beforeWave;
        if (resum)
            for (int pos : members)
                beforeWave.push_back(res.candidates[static_cast<size_t>(pos)]);
        for (int b : order) {
            prog.batch = b;
            std::vector<int> owners;
            for (int pos : members)
                if (res.candidates[static_cast<size_t>(pos)].status == Candidate::Status::Admissible)
                    owners.push_back(pos);
            // The slowest settings first (by their last batch), so that a round's tail is short: a
            // wave's rounds are small, and the workers wait for the last evaluation of each.
            std::stable_sort(owners.begin(), owners.end(), [&](int a, int c) {
                return lastSeconds[static_cast<size_t>(a)] > lastSeconds[static_cast<size_t>(c)];
            });
            std::vector<EvalRequest> reqs;
            for (int pos : owners) {
                const Candidate& c = res.candidates[static_cast<size_t>(pos)];
                reqs.push_back(EvalRequest{c.pi, b, EvalMode::All, c.solver});
            }
            const auto outcomes = evaluateRound(reqs);
            if (interrupted(outcomes))
                return res;
            int excludedHere = 0;
            for (size_t k = 0; k < owners.size(); ++k) {
                Candidate& c = res.candidates[static_cast<size_t>(owners[k])];
                const BatchEvaluation& e = *outcomes[k];
                lastSeconds[static_cast<size_t>(owners[k])] = e.seconds;
                const int bad = e.firstFailure();
                if (bad >= 0) {
                    exclude(c, b, e, bad, c.alphaHat);
                    ++excludedHere;
                } else {
                    absorb(c, e);
                    for (const ScenarioOutcome& sc : e.scenarios)
                        closest[static_cast<size_t>(b)] =
                            std::max(closest[static_cast<size_t>(b)], closestCall(sc, o.eval.sim.cMax));
                }
            }
            exclusionsAt[static_cast<size_t>(b)] += excludedHere;
            excludedSoFar += excludedHere;
            const auto at = static_cast<size_t>(b);
            if (firstWave) {
                res.excludedAfterBatch[at] = res.excludedAfterBatch[at - 1] + excludedHere;
                tell(at);
            } else if (excludedHere > 0) {
                for (size_t later = at; later < nb; ++later) {
                    res.excludedAfterBatch[later] += excludedHere;
                    tell(later);
                }
            }
            ++roundsDone;
            prog.excluded = excludedSoFar;
            prog.phase2Done = static_cast<double>(roundsDone) / rounds;
            if (obs) {
                obs->progress(prog);
                // The paper's order shows every round; the learned one, whose rounds are a wave's
                // few settings, every wave.
                if (!learnedOrder)
                    obs->candidatesUpdated(res.candidates);
            }
        }
        firstWave = false;
        for (size_t m = 0; m < beforeWave.size(); ++m) {
            // The batches it passed: all, or those it ran before the one it failed in.
            Candidate& c = res.candidates[static_cast<size_t>(members[m])];
            const bool excluded = c.status == Candidate::Status::Excluded;
            std::vector<int> ran(order.begin(),
                                 excluded ? std::find(order.begin(), order.end(), c.exclusion.batch) : order.end());
            std::sort(ran.begin(), ran.end());
            std::vector<const BatchEvaluation*> passed;
            for (int b : ran)
                passed.push_back(cache.find(EvalRequest{c.pi, b, EvalMode::All, c.solver}));
            reaggregate(c, beforeWave[m], passed);
        }
        if (learnedOrder) {
            for (int pos : members)
                classifier.add(features[static_cast<size_t>(pos)],
                               res.candidates[static_cast<size_t>(pos)].status == Candidate::Status::Excluded);
            if (obs)
                obs->candidatesUpdated(res.candidates);
        }
    }
    res.certifiedEta = certifiedEta(res.scenariosPerSurvivor, certificateTrials(o, res.candidates), o.delta,
                                    o.admittedFailures, o.certification);
    return res;
}

} // namespace mpct
