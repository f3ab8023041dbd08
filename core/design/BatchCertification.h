#pragma once
/// \file BatchCertification.h
/// Phase 2 (method.md §6): the settings phase 1 admitted, at their frozen alpha_hat, on the
/// batches A[1..nb-1] with every condition; any failure excludes. In the paper's order every
/// survivor runs batch 1, then batch 2, and so on; in the learned order (WorkOrder::Learned)
/// waves of the likeliest to fail run the batches that excluded the most settings first, and
/// their sums are taken again in batch order, so that the certified set and its indicators are
/// the paper order's.

#include "design/FailureClassifier.h"
#include "design/RealTimeDichotomy.h"
#include "design/StudyRun.h"

#include <vector>

namespace mpct {

class BatchCertification {
public:
    /// `classifier`: the learned order's, trained by phase 1 (null: the paper's order);
    /// `reserves`: the front search's settings held back (AlphaSearchContext::reserves).
    BatchCertification(StudyRun& run, FailureClassifier* classifier,
                       std::vector<AlphaSearchContext::FrontSetting> reserves = {});
    /// False when the study was cancelled.
    bool run();

private:
    /// Fits the classifier again and ranks the pending settings by it, once it has 10 % more
    /// verdicts than at its last fit.
    void rankPending();
    /// The settings `members` on every batch in `order`; false when cancelled.
    bool runWave(const std::vector<int>& members, const std::vector<int>& order);
    /// The settings of `members` still admissible on batch `b`; false when cancelled.
    bool runRound(int b, const std::vector<int>& members);
    /// After a wave: each sigma whose every setting is now excluded sends on the non-dominated ones
    /// (on A0) of its reserve, new candidates in sigma order, to the next wave.
    void promoteReserves();
    /// After a wave out of batch order: each member's sums as the paper order takes them.
    void resum(const std::vector<int>& members, const std::vector<Candidate>& beforeWave,
               const std::vector<int>& order);

    StudyRun& m_run;
    FailureClassifier* m_classifier;
    const size_t m_nb;
    std::vector<int> m_pending;              ///< positions in the result's candidates, in the order they will run
    std::vector<SettingFeatures> m_features; ///< what the classifier sees of each setting (learned order)
    std::vector<int> m_exclusionsAt;         ///< settings excluded at each batch so far (phase 2)
    std::vector<double> m_closest;           ///< the closest call of each batch's passing scenarios
    std::vector<double> m_lastSeconds;       ///< each setting's last evaluation
    size_t m_wave = 1;
    int m_rounds = 0, m_roundsDone = 0;
    int m_excludedSoFar = 0;
    bool m_firstWave = true;
    size_t m_fittedOn = 0; ///< examples of the classifier's last fit
    std::vector<AlphaSearchContext::FrontSetting> m_reserves;
};

} // namespace mpct
