#include "design/Study.h"

#include "design/BatchCertification.h"
#include "design/FailureClassifier.h"
#include "design/RealTimeDichotomy.h"
#include "design/StudyRun.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace mpct {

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

std::vector<int> StudyResult::admissibleByCost() const
{
    std::vector<int> idx;
    for (const Candidate* c : mpct::admissibleByCost(candidates))
        idx.push_back(c->index);
    return idx;
}

namespace {

/// The candidates a study starts from: one per sigma, or the one setting re-certified, as it was.
std::vector<Candidate> startingCandidates(const StudyOptions& o, const std::vector<Sigma>& sigmas)
{
    std::vector<Candidate> out;
    if (!o.recertified.empty()) {
        const Candidate& from = o.recertified.front();
        Candidate c;
        c.index = from.index;
        c.sigma = from.sigma;
        c.alphaHat = from.alphaHat;
        c.pi = from.pi;
        c.solver = o.eval.solverKind;
        out.push_back(c);
        return out;
    }
    const auto solvers = candidateSolvers(o);
    for (size_t i = 0; i < sigmas.size(); ++i) {
        Candidate c;
        c.index = static_cast<int>(i);
        c.sigma = sigmas[i];
        c.solver = i < solvers.size() ? solvers[i] : o.eval.solverKind;
        out.push_back(c);
    }
    return out;
}

/// A re-certification's A0: the fixed setting with every condition, no dichotomy. False when
/// cancelled.
bool recertifyOnA0(StudyRun& run)
{
    Candidate& c = run.result.candidates.front();
    const auto outcomes = run.evaluate({EvalRequest{c.pi, 0, EvalMode::All, c.solver}});
    if (run.interrupted(outcomes))
        return false;
    const int bad = outcomes.front()->firstFailure();
    if (bad >= 0) {
        c.exclude(0, *outcomes.front(), bad, c.alphaHat);
    } else {
        c.status = Candidate::Status::Admissible;
        c.absorb(*outcomes.front());
    }
    run.reportCandidates();
    return true;
}

/// Phase 1: each sigma's alpha search on A0, one request per sigma and round, until every
/// search is done. False when cancelled.
bool searchAlphas(StudyRun& run, AlphaSearchContext& ctx)
{
    std::vector<Candidate>& candidates = run.result.candidates;
    std::vector<std::unique_ptr<RealTimeDichotomy>> searches;
    for (size_t i = 0; i < candidates.size(); ++i)
        searches.push_back(makeAlphaSearch(run.options.alphaSearch));
    for (;;) {
        std::vector<EvalRequest> reqs;
        std::vector<size_t> owners;
        for (size_t i = 0; i < searches.size(); ++i)
            if (!searches[i]->done()) {
                reqs.push_back(searches[i]->next(candidates[i], run.options));
                owners.push_back(i);
            }
        if (reqs.empty())
            return true;
        const auto outcomes = run.evaluate(reqs);
        if (run.interrupted(outcomes))
            return false;
        for (size_t k = 0; k < owners.size(); ++k)
            searches[owners[k]]->take(candidates[owners[k]], *outcomes[k], ctx);
        run.progress.excluded = run.excludedCount();
        run.reportProgress();
        run.reportCandidates();
    }
}

/// The front's further settings become candidates of their own, numbered after the sigma, in the
/// order of their sigma and then of decreasing alpha (the same on every run and resume).
void addFrontSettings(StudyRun& run, std::vector<AlphaSearchContext::FrontSetting> settings)
{
    std::stable_sort(settings.begin(), settings.end(), [](const auto& a, const auto& b) { return a.sigma < b.sigma; });
    std::vector<Candidate>& candidates = run.result.candidates;
    for (const auto& x : settings) {
        Candidate c;
        c.index = static_cast<int>(candidates.size());
        c.sigma = candidates[static_cast<size_t>(x.sigma)].sigma;
        c.solver = candidates[static_cast<size_t>(x.sigma)].solver;
        c.alphaHat = x.alpha;
        c.pi = piOf(c.sigma, x.alpha, run.options.bounds);
        c.status = Candidate::Status::Admissible;
        c.absorb(x.onA0);
        candidates.push_back(c);
    }
    if (!settings.empty())
        run.reportCandidates();
}

} // namespace

StudyResult runStudy(const StudyOptions& o, const std::vector<Sigma>& sigmas, Executor& executor,
                     EvaluationCache& cache, StudyObserver* obs)
{
    o.validate();
    StudyRun run(o, executor, cache, obs);
    StudyResult& res = run.result;
    res.delta = o.delta;
    res.scenariosPerSurvivor = static_cast<long>(o.nBatches) * o.batchSize;
    res.excludedAfterBatch.assign(static_cast<size_t>(o.nBatches), 0);
    res.candidates = startingCandidates(o, sigmas);
    const bool recertification = !o.recertified.empty();
    const int n = recertification ? 0 : static_cast<int>(sigmas.size()); // candidates of the dichotomy
    run.progress.evaluationsPlanned =
        recertification ? o.nBatches
                        : n * (2 + static_cast<int>(std::ceil(std::log2(1.0 / o.eps)))) / 2 + n * (o.nBatches - 1) / 4;
    run.progress.phase = 1;

    // The learned order's classifier starts from every verdict phase 1 reaches with all conditions.
    FailureClassifier classifier;
    FailureClassifier* learned = o.workOrder == WorkOrder::Learned ? &classifier : nullptr;
    AlphaSearchContext ctx{o, res, learned, {}, {}};
    if (recertification ? !recertifyOnA0(run) : !searchAlphas(run, ctx))
        return std::move(run.result);
    addFrontSettings(run, std::move(ctx.frontSettings));
    res.excludedAfterBatch[0] = run.excludedCount();
    run.reportBatch(0);

    if (!BatchCertification(run, learned, std::move(ctx.reserves)).run())
        return std::move(run.result);
    res.certifiedEta = certifiedEta(res.scenariosPerSurvivor, certificateTrials(o, res.candidates), o.delta,
                                    o.admittedFailures, o.certification);
    return std::move(run.result);
}

} // namespace mpct
