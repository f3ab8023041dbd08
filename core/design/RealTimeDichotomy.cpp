#include "design/RealTimeDichotomy.h"

#include "design/AdmissibleScan.h"
#include "design/FailureClassifier.h"
#include "design/FrontGrid.h"

namespace mpct {

void AlphaSearchContext::learn(const Candidate& c, double alpha, const BatchEvaluation& onA0)
{
    if (classifier)
        classifier->add(featuresOf(piOf(c.sigma, alpha, options.bounds), options.bounds, A0Margins::of(onA0),
                                   options.eval.sim.cMax),
                        onA0.firstFailure() >= 0);
}

namespace {

int firstNotRealTime(const BatchEvaluation& e)
{
    for (size_t i = 0; i < e.scenarios.size(); ++i)
        if (stopsAfter(EvalMode::RealTime, e.scenarios[i]))
            return static_cast<int>(i);
    return -1;
}

} // namespace

EvalRequest RealTimeDichotomy::next(const Candidate& c, const StudyOptions& o)
{
    const bool everyCondition = m_stage == Stage::Further;
    if (!everyCondition)
        m_pending = m_stage == Stage::AtZero ? 0.0 : m_stage == Stage::AtOne ? 1.0 : 0.5 * (m_lo + m_hi);
    return EvalRequest{piOf(c.sigma, m_pending, o.bounds), 0, everyCondition ? EvalMode::All : EvalMode::RealTime,
                       c.solver};
}

void RealTimeDichotomy::take(Candidate& c, const BatchEvaluation& e, AlphaSearchContext& ctx)
{
    ++c.dichotomyEvaluations;
    const double eps = ctx.options.eps;
    const bool rt = e.allRealTime();
    switch (m_stage) {
    case Stage::AtZero:
        if (!rt) {
            // Not real-time, or a numerical failure (NaN, Inf, a solver error), which is said as
            // such. Every sigma shares the alpha = 0 setting: where it fails numerically (too
            // crude, not too slow), the admissible and front searches go on from larger alphas,
            // and the candidate is excluded for it only if no larger alpha is real-time (m_lo
            // stays 0 with this outcome).
            const int bad = firstNotRealTime(e);
            const bool numerical = bad >= 0 && e.scenarios[static_cast<size_t>(bad)].failed;
            if (numerical && passesNumericalFailureAtZero()) {
                if (ctx.result.alphaZeroFailures++ == 0)
                    ctx.result.alphaZeroFailure = e.scenarios[static_cast<size_t>(bad)].failure;
                m_atLo = e;
                m_stage = Stage::AtOne;
                return;
            }
            c.pi = piOf(c.sigma, 0.0, ctx.options.bounds); // the setting that failed
            c.exclude(0, e, bad, 0.0);
            m_stage = Stage::Done;
            return;
        }
        m_atLo = e;
        m_stage = Stage::AtOne;
        return;
    case Stage::AtOne:
        if (rt) {
            m_lo = 1.0;
            m_atLo = e;
            break;
        }
        m_stage = Stage::Bisect;
        if (m_hi - m_lo > eps)
            return;
        break;
    case Stage::Bisect:
        if (rt) {
            m_lo = m_pending;
            m_atLo = e;
        } else {
            m_hi = m_pending;
        }
        if (m_hi - m_lo > eps)
            return;
        break;
    case Stage::Further: further(c, e, ctx); return;
    case Stage::Done: return;
    }
    realTimeFound(c, ctx);
}

void RealTimeDichotomy::realTimeFound(Candidate& c, AlphaSearchContext& ctx) { concludeAtLo(c, ctx, true); }

void RealTimeDichotomy::concludeAtLo(Candidate& c, AlphaSearchContext& ctx, bool learn)
{
    if (learn)
        ctx.learn(c, m_lo, m_atLo);
    m_stage = Stage::Done;
    c.alphaHat = m_lo;
    c.pi = piOf(c.sigma, m_lo, ctx.options.bounds);
    const int bad = m_atLo.firstFailure();
    if (bad >= 0) {
        c.exclude(0, m_atLo, bad, m_lo);
    } else {
        c.status = Candidate::Status::Admissible;
        c.absorb(m_atLo);
    }
}

std::unique_ptr<RealTimeDichotomy> makeAlphaSearch(AlphaSearch kind)
{
    switch (kind) {
    case AlphaSearch::Admissible: return std::make_unique<AdmissibleScan>();
    case AlphaSearch::Front: return std::make_unique<FrontGrid>();
    case AlphaSearch::RealTime: break;
    }
    return std::make_unique<RealTimeDichotomy>();
}

} // namespace mpct
