#include "design/AdmissibleScan.h"

#include <algorithm>

namespace mpct {

void AdmissibleScan::realTimeFound(Candidate& c, AlphaSearchContext& ctx)
{
    if (m_atLo.firstFailure() < 0 || m_lo <= 0.0) {
        concludeAtLo(c, ctx, true);
        return;
    }
    ctx.learn(c, m_lo, m_atLo);
    m_stage = Stage::Further;
    m_realTimeAlpha = m_lo;
    m_atRealTime = m_atLo;
    m_pending = std::max(0.0, m_lo - ctx.options.eps);
}

void AdmissibleScan::further(Candidate& c, const BatchEvaluation& e, AlphaSearchContext& ctx)
{
    if (e.firstFailure() < 0) {
        m_lo = m_pending;
        m_atLo = e;
        concludeAtLo(c, ctx, true);
        return;
    }
    ctx.learn(c, m_pending, e);
    if (m_pending > 0.0) {
        m_pending = std::max(0.0, m_pending - ctx.options.eps);
        return;
    }
    // Nothing below passes either: excluded for what failed at the real-time alpha, whose
    // verdict the classifier has already learned.
    m_lo = m_realTimeAlpha;
    m_atLo = m_atRealTime;
    concludeAtLo(c, ctx, false);
}

} // namespace mpct
