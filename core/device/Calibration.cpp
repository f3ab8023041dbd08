#include "device/Calibration.h"

#include "base/Machine.h"
#include "ocp/OcpModel.h"
#include "solver/SolverRegistry.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace mpct {

namespace {

constexpr int kTerms = ModelClock::kTerms;

/// Non-negative least squares, min |A x - b| subject to x >= 0 (Lawson and Hanson's active-set
/// method; Eigen 3.4 has none, and eight unknowns need no more than this). Columns are scaled to
/// unit norm first; a zero column gets a zero coefficient.
Eigen::VectorXd nnls(const Eigen::MatrixXd& A0, const Eigen::VectorXd& b)
{
    const Eigen::Index n = A0.cols();
    Eigen::VectorXd scale = Eigen::VectorXd::Zero(n);
    for (Eigen::Index j = 0; j < n; ++j) {
        const double norm = A0.col(j).norm();
        scale(j) = norm > 0 ? 1.0 / norm : 0.0;
    }
    const Eigen::MatrixXd A = A0 * scale.asDiagonal();
    std::vector<bool> passive(static_cast<size_t>(n), false);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    const double tol = 1e-12 * std::max(1.0, b.norm());

    auto solvePassive = [&] {
        std::vector<Eigen::Index> idx;
        for (Eigen::Index j = 0; j < n; ++j)
            if (passive[static_cast<size_t>(j)])
                idx.push_back(j);
        Eigen::MatrixXd Ap(A.rows(), static_cast<Eigen::Index>(idx.size()));
        for (size_t k = 0; k < idx.size(); ++k)
            Ap.col(static_cast<Eigen::Index>(k)) = A.col(idx[k]);
        const Eigen::VectorXd sp = Ap.colPivHouseholderQr().solve(b);
        Eigen::VectorXd s = Eigen::VectorXd::Zero(n);
        for (size_t k = 0; k < idx.size(); ++k)
            s(idx[k]) = sp(static_cast<Eigen::Index>(k));
        return s;
    };

    for (int outer = 0; outer < 3 * n; ++outer) {
        const Eigen::VectorXd w = A.transpose() * (b - A * x);
        Eigen::Index best = -1;
        for (Eigen::Index j = 0; j < n; ++j)
            if (!passive[static_cast<size_t>(j)] && scale(j) > 0 && w(j) > tol && (best < 0 || w(j) > w(best)))
                best = j;
        if (best < 0)
            break;
        passive[static_cast<size_t>(best)] = true;
        for (int inner = 0; inner < 3 * n; ++inner) {
            const Eigen::VectorXd s = solvePassive();
            double step = 1.0;
            bool feasible = true;
            for (Eigen::Index j = 0; j < n; ++j)
                if (passive[static_cast<size_t>(j)] && s(j) <= 0) {
                    feasible = false;
                    step = std::min(step, x(j) / (x(j) - s(j)));
                }
            if (feasible) {
                x = s;
                break;
            }
            x += step * (s - x);
            for (Eigen::Index j = 0; j < n; ++j)
                if (passive[static_cast<size_t>(j)] && x(j) <= 1e-15) {
                    passive[static_cast<size_t>(j)] = false;
                    x(j) = 0.0;
                }
        }
    }
    return scale.asDiagonal() * x;
}

/// Nearest-rank quantile of `v` (sorted here), q in [0, 1].
double quantile(std::vector<double> v, double q)
{
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    const auto rank = static_cast<size_t>(std::ceil(q * static_cast<double>(v.size())));
    return v[std::min(v.size(), std::max<size_t>(rank, 1)) - 1];
}

/// Each closed loop's worst measured and worst predicted solve.
struct Worst {
    double measured = 0.0, predicted = 0.0;
};
std::vector<Worst> worstPerLoop(const ModelClock::Costs& costs, const std::vector<TimedSolve>& solves)
{
    std::map<int, Worst> byLoop;
    for (const TimedSolve& s : solves) {
        Worst& w = byLoop[s.loop];
        w.measured = std::max(w.measured, s.seconds);
        w.predicted = std::max(w.predicted, ModelClock::predict(costs, s.work));
    }
    std::vector<Worst> out;
    for (const auto& [loop, w] : byLoop)
        out.push_back(w);
    return out;
}

} // namespace

int defaultCalibrationSettings(SolverKind solver) { return solverInfo(solver).calibrationSettings; }

std::vector<TimedSolve> measureSolves(std::shared_ptr<const OcpModel> model, const CalibrationOptions& o,
                                      const std::function<void(int, int)>& progress,
                                      const std::function<bool()>& cancelled)
{
    if (o.settings < 1 || o.scenariosPerSetting < 1 || o.maxUpdates < 1)
        throw std::invalid_argument("calibration: settings, scenarios and updates must be at least 1");
    o.bounds.validate();
    const Problem& problem = model->model().problem();
    Rng rng(o.seed);
    const std::vector<Scenario> scenarios = drawScenarios(problem, o.seed, o.settings * o.scenariosPerSetting);
    const std::unique_ptr<Solver> solver = makeSolver(o.solver);
    const std::unique_ptr<SolverMemory> memory = solver->makeMemory();
    const ThreadCpuClock clock;
    std::vector<TimedSolve> out;
    const int total = o.settings * o.scenariosPerSetting;
    for (int i = 0; i < o.settings; ++i) {
        const Sigma sigma = sampleSigma(rng, o.bounds.sigmaMax);
        const DesignVector pi = piOf(sigma, rng.uniform(), o.bounds);
        SimOptions sim = o.sim;
        sim.T = std::min(o.T, o.maxUpdates * pi.tauU(problem.tau));
        // Every solve runs to its own end (no budget), as the study's solves that decide C_RT do.
        sim.abortOnBudget = sim.stopOnRealTimeFailure = sim.stopAtFirstFailure = false;
        for (int j = 0; j < o.scenariosPerSetting; ++j) {
            const int loop = i * o.scenariosPerSetting + j;
            const ClosedLoopResult r = simulate(model, pi, scenarios[static_cast<size_t>(loop)], sim, *solver, *memory,
                                                clock, o.solverOptions);
            for (size_t k = 0; k < r.tSolver.size(); ++k)
                out.push_back(TimedSolve{loop, r.work[k], r.tSolver[k]});
            if (progress)
                progress(loop + 1, total);
            if (cancelled && cancelled())
                throw CalibrationCancelled{};
        }
    }
    return out;
}

ModelClock::Costs fitCosts(const std::vector<TimedSolve>& solves)
{
    std::vector<const TimedSolve*> rows;
    for (const TimedSolve& s : solves)
        if (std::isfinite(s.seconds) && s.seconds > 0)
            rows.push_back(&s);
    if (rows.size() < static_cast<size_t>(kTerms))
        throw std::invalid_argument("calibration: " + std::to_string(rows.size()) + " timed solves, at least " +
                                    std::to_string(kTerms) + " needed");
    const auto n = static_cast<Eigen::Index>(rows.size());
    // Relative errors: each row divided by its measured time (solve times span decades, and a
    // budget is a relative matter).
    Eigen::MatrixXd A(n, kTerms);
    for (Eigen::Index i = 0; i < n; ++i) {
        const auto t = ModelClock::terms(rows[static_cast<size_t>(i)]->work);
        for (int j = 0; j < kTerms; ++j)
            A(i, j) = t[static_cast<size_t>(j)] / rows[static_cast<size_t>(i)]->seconds;
    }
    Eigen::VectorXd weight = Eigen::VectorXd::Ones(n);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(kTerms);
    // Huber's loss by reweighting: residuals beyond 1.345 robust standard deviations count
    // linearly, so a few solves disturbed by the machine do not pull the fit.
    for (int iter = 0; iter < 20; ++iter) {
        const Eigen::VectorXd sw = weight.cwiseSqrt();
        const Eigen::VectorXd next = nnls(sw.asDiagonal() * A, sw);
        const bool converged = iter > 0 && (next - x).norm() <= 1e-9 * std::max(1e-30, next.norm());
        x = next;
        if (converged)
            break;
        const Eigen::VectorXd r = A * x - Eigen::VectorXd::Ones(n);
        std::vector<double> absR(r.data(), r.data() + r.size());
        for (double& v : absR)
            v = std::abs(v);
        const double sigma = std::max(1.4826 * quantile(absR, 0.5), 1e-6);
        const double delta = 1.345 * sigma;
        for (Eigen::Index i = 0; i < n; ++i)
            weight(i) = std::abs(r(i)) <= delta ? 1.0 : delta / std::abs(r(i));
    }
    std::array<double, kTerms> c{};
    for (int j = 0; j < kTerms; ++j)
        c[static_cast<size_t>(j)] = std::max(0.0, x(j));
    return ModelClock::Costs::fromArray(c);
}

ProfileValidation validateCosts(const ModelClock::Costs& costs, double margin, const std::vector<TimedSolve>& solves)
{
    ProfileValidation v;
    std::vector<double> err;
    for (const TimedSolve& s : solves)
        if (s.seconds > 0)
            err.push_back(std::abs(ModelClock::predict(costs, s.work) - s.seconds) / s.seconds);
    v.solves = static_cast<int>(err.size());
    v.solveMedianError = quantile(err, 0.5);
    v.solveP95Error = quantile(err, 0.95);
    std::vector<double> werr, ratio;
    int covered = 0;
    for (const Worst& w : worstPerLoop(costs, solves)) {
        if (!(w.measured > 0 && w.predicted > 0))
            continue;
        werr.push_back(std::abs(w.predicted - w.measured) / w.measured);
        ratio.push_back(w.measured / w.predicted);
        covered += w.measured <= margin * w.predicted ? 1 : 0;
    }
    v.closedLoops = static_cast<int>(ratio.size());
    v.worstMedianError = quantile(werr, 0.5);
    v.worstP95Error = quantile(werr, 0.95);
    v.worstRatioMedian = quantile(ratio, 0.5);
    v.worstRatioP95 = quantile(ratio, 0.95);
    v.worstRatioP99 = quantile(ratio, 0.99);
    v.worstRatioMax = quantile(ratio, 1.0);
    v.coverage = ratio.empty() ? 0.0 : static_cast<double>(covered) / static_cast<double>(ratio.size());
    return v;
}

DeviceProfile profileFromSolves(const std::vector<TimedSolve>& solves, SolverKind solver, const std::string& modelHash,
                                double coverage)
{
    std::map<int, int> part; // loop -> 0, 1: fit; 2: margin; 3: validation
    for (const TimedSolve& s : solves)
        part.emplace(s.loop, 0);
    if (part.size() < 4)
        throw std::invalid_argument("calibration: " + std::to_string(part.size()) +
                                    " closed loops, at least 4 needed (half to fit, a quarter each to choose and "
                                    "check the margin)");
    int k = 0;
    for (auto& [loop, p] : part)
        p = k++ % 4;
    std::vector<TimedSolve> fit, marginSet, check;
    for (const TimedSolve& s : solves) {
        const int p = part[s.loop];
        (p < 2 ? fit : p == 2 ? marginSet : check).push_back(s);
    }
    DeviceProfile d;
    d.solver = solver;
    d.modelHash = modelHash;
    d.costs = fitCosts(fit);
    std::vector<double> ratio;
    for (const Worst& w : worstPerLoop(d.costs, marginSet))
        if (w.measured > 0 && w.predicted > 0)
            ratio.push_back(w.measured / w.predicted);
    d.margin = std::clamp(quantile(ratio, coverage), 1.0, 1000.0);
    d.validation = validateCosts(d.costs, d.margin, check);
    return d;
}

DeviceProfile calibrateThisMachine(std::shared_ptr<const OcpModel> model, const CalibrationOptions& options,
                                   const std::string& name, const std::function<void(int, int)>& progress,
                                   const std::function<bool()>& cancelled, std::vector<TimedSolve>* solvesOut)
{
    const std::string hash = model->model().hash();
    std::vector<TimedSolve> solves = measureSolves(std::move(model), options, progress, cancelled);
    DeviceProfile d = profileFromSolves(solves, options.solver, hash, options.coverage);
    d.name = name;
    d.processor = machineDescription();
    d.source = "measured on this machine (thread CPU time), " + std::to_string(solves.size()) + " solves";
    d.date = utcTimestamp();
    if (solvesOut)
        *solvesOut = std::move(solves);
    return d;
}

} // namespace mpct
