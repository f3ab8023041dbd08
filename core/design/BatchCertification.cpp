#include "design/BatchCertification.h"

#include "design/FrontGrid.h"

#include <algorithm>

namespace mpct {

namespace {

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
            c.absorb(*e);
}

} // namespace

BatchCertification::BatchCertification(StudyRun& run, FailureClassifier* classifier,
                                       std::vector<AlphaSearchContext::FrontSetting> reserves)
    : m_run(run), m_classifier(classifier), m_nb(static_cast<size_t>(run.options.nBatches)), m_exclusionsAt(m_nb, 0),
      m_closest(m_nb, -1e300), m_lastSeconds(run.result.candidates.size(), 0.0), m_reserves(std::move(reserves))
{
    std::stable_sort(m_reserves.begin(), m_reserves.end(),
                     [](const auto& a, const auto& b) { return a.sigma < b.sigma; });
    const std::vector<Candidate>& candidates = run.result.candidates;
    for (size_t i = 0; i < candidates.size(); ++i)
        if (candidates[i].status == Candidate::Status::Admissible)
            m_pending.push_back(static_cast<int>(i));
    // What the classifier sees of a setting: its margins on A0, as phase 1 left them.
    if (m_classifier) {
        m_features.resize(candidates.size());
        const StudyOptions& o = run.options;
        for (int pos : m_pending) {
            const Candidate& c = candidates[static_cast<size_t>(pos)];
            m_features[static_cast<size_t>(pos)] =
                featuresOf(c.pi, o.bounds, A0Margins{c.worstCCstr, c.worstCGamma, c.worstCRT}, o.eval.sim.cMax);
        }
    }
    m_excludedSoFar = run.excludedCount();
    m_wave = m_classifier ? static_cast<size_t>(std::max(kLearnedWave, run.workers()))
                          : std::max<size_t>(1, m_pending.size());
    m_rounds = static_cast<int>((m_pending.size() + m_wave - 1) / m_wave) * (run.options.nBatches - 1);
}

bool BatchCertification::run()
{
    m_run.progress.phase = 2;
    StudyResult& res = m_run.result;
    // excludedAfterBatch[b] is set once batch b has run (the first wave runs the batches in order)
    // and grows with later waves' exclusions at or before b; the observer hears of each entry set
    // or changed (with the paper's order, of batch b once, after its round).
    if (m_pending.empty()) // nobody to certify: the count after every batch is phase 1's
        for (size_t b = 1; b < m_nb; ++b) {
            res.excludedAfterBatch[b] = res.excludedAfterBatch[0];
            m_run.reportBatch(b);
        }
    while (!m_pending.empty()) {
        if (m_classifier)
            rankPending();
        const std::vector<int> members(
            m_pending.begin(), m_pending.begin() + static_cast<std::ptrdiff_t>(std::min(m_wave, m_pending.size())));
        m_pending.erase(m_pending.begin(), m_pending.begin() + static_cast<std::ptrdiff_t>(members.size()));
        // Before the first wave nothing is known: it runs the batches in order, as the paper does.
        std::vector<int> order = learnedBatchOrder(m_exclusionsAt, m_closest);
        if (!m_classifier || m_firstWave)
            std::sort(order.begin(), order.end());
        // Batches out of order: the members' sums are taken again in batch order after the wave
        // (until then the live tables show them in the order run).
        std::vector<Candidate> beforeWave;
        if (!std::is_sorted(order.begin(), order.end()))
            for (int pos : members)
                beforeWave.push_back(res.candidates[static_cast<size_t>(pos)]);
        if (!runWave(members, order))
            return false;
        m_firstWave = false;
        if (!beforeWave.empty())
            resum(members, beforeWave, order);
        if (m_classifier) {
            for (int pos : members)
                m_classifier->add(m_features[static_cast<size_t>(pos)],
                                  res.candidates[static_cast<size_t>(pos)].status == Candidate::Status::Excluded);
            m_run.reportCandidates();
        }
        promoteReserves();
    }
    return true;
}

void BatchCertification::promoteReserves()
{
    if (m_reserves.empty() || !m_pending.empty())
        return; // a sigma's settings may all be excluded only once none of them is still to run
    std::vector<Candidate>& candidates = m_run.result.candidates;
    auto sameSigma = [&](const Candidate& c, int owner) {
        const Candidate& o = candidates[static_cast<size_t>(owner)];
        return c.sigma == o.sigma && c.solver == o.solver;
    };
    std::vector<AlphaSearchContext::FrontSetting> kept;
    for (size_t i = 0; i < m_reserves.size();) {
        const int owner = m_reserves[i].sigma;
        size_t end = i;
        while (end < m_reserves.size() && m_reserves[end].sigma == owner)
            ++end;
        const bool lost = std::none_of(candidates.begin(), candidates.end(), [&](const Candidate& c) {
            return sameSigma(c, owner) && c.status != Candidate::Status::Excluded;
        });
        if (!lost) {
            kept.insert(kept.end(), m_reserves.begin() + static_cast<long>(i),
                        m_reserves.begin() + static_cast<long>(end));
            i = end;
            continue;
        }
        // The non-dominated of its reserve on A0 go on; the rest wait for them.
        std::vector<std::pair<double, double>> points;
        for (size_t r = i; r < end; ++r)
            points.push_back(costLoadOnA0(m_reserves[r].onA0));
        const std::vector<size_t> front = nonDominated(points);
        for (size_t r = i; r < end; ++r) {
            const AlphaSearchContext::FrontSetting& x = m_reserves[r];
            if (std::find(front.begin(), front.end(), r - i) == front.end()) {
                kept.push_back(x);
                continue;
            }
            Candidate c;
            c.index = static_cast<int>(candidates.size());
            c.sigma = candidates[static_cast<size_t>(owner)].sigma;
            c.solver = candidates[static_cast<size_t>(owner)].solver;
            c.alphaHat = x.alpha;
            c.pi = piOf(c.sigma, x.alpha, m_run.options.bounds);
            c.status = Candidate::Status::Admissible;
            c.absorb(x.onA0);
            candidates.push_back(c);
            m_pending.push_back(c.index);
            m_lastSeconds.push_back(0.0);
            if (m_classifier) {
                m_features.resize(candidates.size());
                const StudyOptions& o = m_run.options;
                m_features.back() =
                    featuresOf(c.pi, o.bounds, A0Margins{c.worstCCstr, c.worstCGamma, c.worstCRT}, o.eval.sim.cMax);
            }
        }
        i = end;
    }
    m_reserves = std::move(kept);
    if (!m_pending.empty()) {
        if (!m_classifier) // the paper's order: one wave of all of them
            m_wave = std::max(m_wave, m_pending.size());
        m_rounds += static_cast<int>((m_pending.size() + m_wave - 1) / m_wave) * (m_run.options.nBatches - 1);
        m_run.reportCandidates();
    }
}

void BatchCertification::rankPending()
{
    // On a large study a fit per wave would cost more than the work it orders. Between fits the
    // ranking stands (settings leave it from the front).
    if (m_fittedOn != 0 && 10 * m_classifier->size() < 11 * m_fittedOn)
        return;
    m_classifier->fit();
    m_fittedOn = std::max<size_t>(1, m_classifier->size());
    std::vector<double> risk(m_run.result.candidates.size(), 0.0);
    for (int pos : m_pending)
        risk[static_cast<size_t>(pos)] = m_classifier->probability(m_features[static_cast<size_t>(pos)]);
    std::stable_sort(m_pending.begin(), m_pending.end(),
                     [&](int a, int b) { return risk[static_cast<size_t>(a)] > risk[static_cast<size_t>(b)]; });
}

bool BatchCertification::runWave(const std::vector<int>& members, const std::vector<int>& order)
{
    for (int b : order) {
        m_run.progress.batch = b;
        if (!runRound(b, members))
            return false;
        ++m_roundsDone;
        m_run.progress.excluded = m_excludedSoFar;
        m_run.progress.phase2Done = static_cast<double>(m_roundsDone) / m_rounds;
        m_run.reportProgress();
        // The paper's order shows every round; the learned one, whose rounds are a wave's few
        // settings, every wave.
        if (!m_classifier)
            m_run.reportCandidates();
    }
    return true;
}

bool BatchCertification::runRound(int b, const std::vector<int>& members)
{
    StudyResult& res = m_run.result;
    std::vector<int> owners;
    for (int pos : members)
        if (res.candidates[static_cast<size_t>(pos)].status == Candidate::Status::Admissible)
            owners.push_back(pos);
    // The slowest settings first (by their last batch), so that a round's tail is short: a wave's
    // rounds are small, and the workers wait for the last evaluation of each.
    std::stable_sort(owners.begin(), owners.end(), [&](int a, int c) {
        return m_lastSeconds[static_cast<size_t>(a)] > m_lastSeconds[static_cast<size_t>(c)];
    });
    std::vector<EvalRequest> reqs;
    for (int pos : owners) {
        const Candidate& c = res.candidates[static_cast<size_t>(pos)];
        reqs.push_back(EvalRequest{c.pi, b, EvalMode::All, c.solver});
    }
    const auto outcomes = m_run.evaluate(reqs);
    if (m_run.interrupted(outcomes))
        return false;
    const auto at = static_cast<size_t>(b);
    int excludedHere = 0;
    for (size_t k = 0; k < owners.size(); ++k) {
        Candidate& c = res.candidates[static_cast<size_t>(owners[k])];
        const BatchEvaluation& e = *outcomes[k];
        m_lastSeconds[static_cast<size_t>(owners[k])] = e.seconds;
        const int bad = e.firstFailure();
        if (bad >= 0) {
            c.exclude(b, e, bad, c.alphaHat);
            ++excludedHere;
        } else {
            c.absorb(e);
            for (const ScenarioOutcome& sc : e.scenarios)
                m_closest[at] = std::max(m_closest[at], closestCall(sc, m_run.options.eval.sim.cMax));
        }
    }
    m_exclusionsAt[at] += excludedHere;
    m_excludedSoFar += excludedHere;
    if (m_firstWave) {
        res.excludedAfterBatch[at] = res.excludedAfterBatch[at - 1] + excludedHere;
        m_run.reportBatch(at);
    } else if (excludedHere > 0) {
        for (size_t later = at; later < m_nb; ++later) {
            res.excludedAfterBatch[later] += excludedHere;
            m_run.reportBatch(later);
        }
    }
    return true;
}

void BatchCertification::resum(const std::vector<int>& members, const std::vector<Candidate>& beforeWave,
                               const std::vector<int>& order)
{
    for (size_t m = 0; m < beforeWave.size(); ++m) {
        // The batches it passed: all, or those it ran before the one it failed in.
        Candidate& c = m_run.result.candidates[static_cast<size_t>(members[m])];
        const bool excluded = c.status == Candidate::Status::Excluded;
        std::vector<int> ran(order.begin(),
                             excluded ? std::find(order.begin(), order.end(), c.exclusion.batch) : order.end());
        std::sort(ran.begin(), ran.end());
        std::vector<const BatchEvaluation*> passed;
        for (int b : ran)
            passed.push_back(m_run.cache().find(EvalRequest{c.pi, b, EvalMode::All, c.solver}));
        reaggregate(c, beforeWave[m], passed);
    }
}

} // namespace mpct
