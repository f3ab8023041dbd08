#pragma once
/// \file AdmissibleScan.h
/// The admissible search (beyond the paper): when A0 fails at the real-time alpha, scan down
/// from it in steps of eps, to 0 included, for the first alpha at which A0 passes every condition.

#include "design/RealTimeDichotomy.h"

namespace mpct {

class AdmissibleScan final : public RealTimeDichotomy {
protected:
    void realTimeFound(Candidate& c, AlphaSearchContext& ctx) override;
    void further(Candidate& c, const BatchEvaluation& e, AlphaSearchContext& ctx) override;
    bool passesNumericalFailureAtZero() const override { return true; }

private:
    double m_realTimeAlpha = 0.0;
    BatchEvaluation m_atRealTime; ///< the failing outcome at the real-time alpha
};

} // namespace mpct
