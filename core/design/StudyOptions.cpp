#include "design/StudyOptions.h"
#include "solver/SolverRegistry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace mpct {

void StudyOptions::validate() const
{
    auto need = [](bool ok, const char* what) {
        if (!ok)
            throw std::invalid_argument(what);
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
    for (SolverKind k : solvers())
        checkHessian(k, eval.solver.hessian);
    eval.checkDevices("");
    if (!eval.devices.empty()) {
        for (SolverKind k : solvers())
            if (!eval.deviceFor(k))
                throw std::invalid_argument(std::string("the device profiles have none for the solver ") + toString(k) +
                                            " (calibrate it: mpctuner calibrate --solver " + toString(k) + ")");
    }
}

double defaultWindow(const Problem& problem, const DesignBounds& bounds)
{
    const double T = std::max(25.0 * problem.tau, 2.5 * bounds.kappaMax * problem.tau);
    return std::min(T, 0.5 * problem.settleTMax());
}

void checkStudyForProblem(const Problem& problem, const StudyOptions& o)
{
    checkHorizon(problem, o.eval.sim);
    if (o.eval.sim.horizon != Horizon::Window) {
        // A window of the long run holds at least one update of every setting.
        const double tauU = o.bounds.kappaMax * problem.tau;
        if (o.eval.sim.T < tauU * (1 - 1e-9)) {
            char b[400];
            std::snprintf(b, sizeof b,
                          "T (--T) = %g%s is shorter than one updating period of the slowest setting (kappa %d: "
                          "tau_u = %g%s): a contraction window must hold one update at least; use --T %g (the "
                          "default for this problem) or --kappa-max %d",
                          o.eval.sim.T, problem.unitSuffix().c_str(), o.bounds.kappaMax, tauU,
                          problem.unitSuffix().c_str(), defaultWindow(problem, o.bounds),
                          std::max(1, static_cast<int>(o.eval.sim.T / problem.tau)));
            throw std::invalid_argument(b);
        }
        return;
    }
    // The slowest setting of the search space has the fewest updates in T.
    const double tauU = o.bounds.kappaMax * problem.tau;
    if (std::lround(o.eval.sim.T / tauU) >= 2)
        return;
    int kappa = o.bounds.kappaMax;
    while (kappa > 1 && std::lround(o.eval.sim.T / (kappa * problem.tau)) < 2)
        --kappa;
    char b[400];
    std::snprintf(
        b, sizeof b,
        "T (--T) = %g%s is shorter than 1.5 updating periods of the slowest setting (kappa %d: tau_u = %g%s): "
        "it would get one update, and the paper's contraction J_ol(m) <= gamma J_ol(1) cannot hold with "
        "m = 1; use --T %g or more, --kappa-max %d, or the long run (--horizon long-run)",
        o.eval.sim.T, problem.unitSuffix().c_str(), o.bounds.kappaMax, tauU, problem.unitSuffix().c_str(), 1.5 * tauU,
        kappa);
    throw std::invalid_argument(b);
}

long long StudyOptions::maxCandidates() const
{
    // The front's grid: alpha_hat, alpha_hat - eps, ..., and 0: at most floor(1 / eps) + 2 points.
    const long long perSigma = alphaSearch == AlphaSearch::Front ? static_cast<long long>(1.0 / eps) + 2 : 1;
    return static_cast<long long>(nTrials) * perSigma;
}

double StudyOptions::maxClosedLoops() const
{
    const double phase1 = 3.0 + std::ceil(std::log2(1.0 / eps)) + std::ceil(1.0 / eps);
    return batchSize * (static_cast<double>(nTrials) * phase1 + static_cast<double>(maxCandidates()) * (nBatches - 1));
}

int certificateTrials(const StudyOptions& options, const std::vector<Candidate>& candidates)
{
    return std::max(options.nTrials, static_cast<int>(candidates.size()));
}

std::vector<SolverKind> StudyOptions::solvers() const
{
    if (!sampleSolver)
        return {eval.solverKind};
    std::vector<SolverKind> all;
    for (const SolverInfo& s : mpct::solvers())
        all.push_back(s.kind);
    return all;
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
    // The loop as a real-time controller runs it: a solve's control applies at the next instant,
    // the controller predicting the state there (method.md §5, "The loop as deployed").
    o.eval.sim.delay = Delay::Update;
    // ... and meets what the document says the target meets: measurement noise, disturbances,
    // set-point steps.
    o.eval.sim.scenarioSignals = true;
    return o;
}

StudyOptions paperStudyOptions()
{
    StudyOptions o; // the struct's defaults are the paper's sizes and conditions
    o.eval.solverKind = SolverKind::Ipopt;
    o.alphaSearch = AlphaSearch::RealTime;
    o.eval.sim.horizon = Horizon::Window;
    o.eval.sim.delay = Delay::None;
    o.eval.sim.scenarioSignals = false;
    return o;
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
        // One draw among the registry's solvers per trial (its order: Ipopt, then fast).
        const std::vector<SolverKind> all = o.solvers();
        Rng rng(o.seed ^ 0x50173E5D50173E5Dull);
        for (auto& s : out)
            s = all[static_cast<size_t>(rng.uniformInt(0, static_cast<int>(all.size()) - 1))];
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

} // namespace mpct
