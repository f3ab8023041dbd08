#pragma once
/// \file RealTimeDichotomy.h
/// Phase 1 for one sigma (method.md §6): the paper's dichotomy on alpha for real-time
/// feasibility on A0, and the interface the other alpha searches (AdmissibleScan, FrontGrid)
/// extend with what they do once the real-time interval [0, alpha_hat] is known.

#include "design/Study.h"

#include <memory>
#include <vector>

namespace mpct {

class FailureClassifier;

/// What phase 1's searches share beyond their own sigma.
struct AlphaSearchContext {
    const StudyOptions& options;
    StudyResult& result;
    /// The learned order's classifier, which learns from every verdict phase 1 reaches with all
    /// conditions (null with the paper's order).
    FailureClassifier* classifier = nullptr;
    /// A further setting of the front search: a candidate of its own after phase 1.
    struct FrontSetting {
        int sigma; ///< position of the sigma's candidate
        double alpha;
        BatchEvaluation onA0;
    };
    std::vector<FrontSetting> frontSettings;
    /// Settings of the front search that passed A0 but that another of their sigma dominated there:
    /// held back, they enter phase 2 when every setting of their sigma has been excluded
    /// (BatchCertification; a dominance on A0's few scenarios must not discard what phase 2 keeps).
    std::vector<FrontSetting> reserves;

    /// Tells the classifier (if any) the verdict of `c`'s sigma at `alpha` on A0.
    void learn(const Candidate& c, double alpha, const BatchEvaluation& onA0);
};

/// The paper's search: alpha = 0, alpha = 1, then bisection until the real-time interval is
/// known within eps; alpha_hat is its upper end, where constraints and contraction are checked.
class RealTimeDichotomy {
public:
    virtual ~RealTimeDichotomy() = default;
    bool done() const { return m_stage == Stage::Done; }
    /// The request to evaluate next for `c` (while not done).
    EvalRequest next(const Candidate& c, const StudyOptions& o);
    /// Takes the outcome of the last next(); concludes `c` (admissible or excluded) when done.
    void take(Candidate& c, const BatchEvaluation& e, AlphaSearchContext& ctx);

protected:
    enum class Stage { AtZero, AtOne, Bisect, Further, Done };
    /// The real-time interval is [0, m_lo] (m_atLo: its outcome at m_lo). The paper concludes
    /// there; the other searches go on (Stage::Further).
    virtual void realTimeFound(Candidate& c, AlphaSearchContext& ctx);
    /// The outcome of a request of Stage::Further (with every condition).
    virtual void further(Candidate&, const BatchEvaluation&, AlphaSearchContext&) {}
    /// Whether a numerical failure at alpha = 0 lets the search go on from larger alphas: the
    /// paper's search stops there, the others move along alpha anyway.
    virtual bool passesNumericalFailureAtZero() const { return false; }
    /// alpha_hat = m_lo: admissible or excluded by m_atLo; `learn`: whether that verdict is new
    /// to the classifier.
    void concludeAtLo(Candidate& c, AlphaSearchContext& ctx, bool learn);

    Stage m_stage = Stage::AtZero;
    double m_lo = 0.0, m_hi = 1.0;
    double m_pending = 0.0; ///< alpha of the outstanding request
    BatchEvaluation m_atLo; ///< outcome at m_lo (real-time feasible)
};

/// The search `kind` for one sigma.
std::unique_ptr<RealTimeDichotomy> makeAlphaSearch(AlphaSearch kind);

} // namespace mpct
