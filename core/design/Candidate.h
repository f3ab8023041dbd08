#pragma once
/// \file Candidate.h
/// A setting of the study (method.md §6): the sigma it was sampled as, its alpha_hat and pi, its
/// verdict and indicators so far, and the views the reports take of a list of them.

#include "design/DesignSpace.h"
#include "design/Evaluation.h"

#include <string>
#include <utility>
#include <vector>

namespace mpct {

/// Why and where a candidate was excluded.
struct Exclusion {
    int batch = -1;    ///< 0-based; 0 is A0 (phase 1)
    int scenario = -1; ///< 0-based within the batch
    Condition condition = Condition::None;
    std::string detail; ///< the failure, or where the long run failed ("" when nothing more is known)
    double alpha = 0.0; ///< the alpha evaluated
    /// "constraints", "does not settle: not settled by T_max = 10 s: ...", "numerical failure: ...".
    std::string describe() const;
    bool operator==(const Exclusion&) const = default;
};

struct Candidate {
    enum class Status { Pending, Admissible, Excluded };
    int index = 0;
    Sigma sigma{};
    SolverKind solver = SolverKind::Ipopt; ///< the candidate's solver (the study's, or drawn with sampleSolver)
    Status status = Status::Pending;
    double alphaHat = 0.0;
    DesignVector pi;            ///< pi(alpha_hat)
    double cumulatedCost = 0.0; ///< sum of closed-loop costs over the scenarios passed
    int scenariosPassed = 0;
    int batchesPassed = 0;
    double worstCRT = -1e300, worstCGamma = -1e300, worstCCstr = 0.0;
    Exclusion exclusion;          ///< when excluded
    int dichotomyEvaluations = 0; ///< phase-1 evaluations requested (cache hits included)

    double meanCost() const { return scenariosPassed ? cumulatedCost / scenariosPassed : 0.0; }
    /// Passed `e`: its scenarios count in the cost and the worst indicators.
    void absorb(const BatchEvaluation& e);
    /// Excluded at `batch` for what scenario `scenario` of `e` failed (a real-time failure when
    /// there is none: an evaluation that ran no scenario), at `alpha`.
    void exclude(int batch, const BatchEvaluation& e, int scenario, double alpha);
    /// Computational load: the worst solve time over its budget (C_RT + 1) on the scenarios passed.
    double load() const { return worstCRT + 1.0; }
    bool operator==(const Candidate&) const = default;
};

template <>
struct EnumNames<Candidate::Status> {
    static constexpr const char* what = "candidate status";
    static constexpr std::pair<Candidate::Status, const char*> names[] = {{Candidate::Status::Pending, "pending"},
                                                                          {Candidate::Status::Admissible, "admissible"},
                                                                          {Candidate::Status::Excluded, "excluded"}};
};

/// The admissible candidates of `candidates`, lowest mean cost first (ties in index order).
std::vector<const Candidate*> admissibleByCost(const std::vector<Candidate>& candidates);

/// Indices of the points (cost, load) that no other point dominates (no higher cost and no
/// higher load, one of them lower), in the order given; equal points are all kept.
std::vector<size_t> nonDominated(const std::vector<std::pair<double, double>>& costLoad);

/// The certified front: the admissible candidates no other admissible one dominates in (mean
/// cost, load), lowest load first; for each load level, the cheapest certified setting.
std::vector<const Candidate*> certifiedFront(const std::vector<Candidate>& candidates);

/// Identical settings among `settings` (the same effective pi and solver, as the evaluation
/// cache keys them: several sigma can reach one setting), each once, in order, with how many of
/// `settings` are it.
std::vector<std::pair<const Candidate*, int>> distinctSettings(const std::vector<const Candidate*>& settings);

} // namespace mpct
