#include "solver/FastSolver.h"

#include <Eigen/Cholesky>
#include <Eigen/Dense>

#include <cmath>

namespace mpct {

namespace {
/// A predicted decrease below this share of |J| cannot be told from rounding in J (a sum of a few
/// hundred terms, each rounded to 1.1e-16).
constexpr double kMeasurable = 1e-13;

struct FastMemory final : SolverMemory {
    int n = -1;
    Eigen::VectorXd z, g, gTrial, d, trial, best, lo, hi, gFree, dFree, step, Hstep;
    Eigen::MatrixXd H, HTrial, Hff;
    std::vector<int> freeIdx;
    double lambda = 1e-3; ///< Levenberg-Marquardt damping, per solve

    void resize(int size)
    {
        if (size == n)
            return;
        n = size;
        for (Eigen::VectorXd* v : {&z, &g, &gTrial, &d, &trial, &best, &lo, &hi, &gFree, &dFree, &step, &Hstep})
            v->setZero(n);
        H.setZero(n, n);
        HTrial.setZero(n, n);
        Hff.setZero(n, n);
        freeIdx.reserve(static_cast<size_t>(n));
    }
};

} // namespace

std::unique_ptr<SolverMemory> FastSolver::makeMemory() const { return std::make_unique<FastMemory>(); }

SolveResult FastSolver::solve(const Ocp& ocp, const OcpContext& ctx, OcpWorkspace& ws, SolverMemory& mem,
                              const std::vector<double>& z0, const SolverOptions& opt, const Clock& clock) const
{
    const double tStart = WallClock::now();
    const SolveTimer timer(clock);
    FastMemory& m = static_cast<FastMemory&>(mem);
    const int n = ocp.nz();
    m.resize(n);
    m.lambda = 1e-3;
    SolveResult r;
    SolveWork& w = r.stats.work;
    w.subSteps = ocp.subSteps();
    w.steps = ocp.steps();
    w.nz = n;
    for (int i = 0; i < n; ++i) {
        m.lo[i] = ocp.zMin()[static_cast<size_t>(i)];
        m.hi[i] = ocp.zMax()[static_cast<size_t>(i)];
        m.z[i] = std::clamp(z0[static_cast<size_t>(i)], m.lo[i], m.hi[i]);
    }
    auto timed = [&](auto&& f) {
        const double t0 = WallClock::now();
        const double v = f();
        r.stats.evalSeconds += WallClock::now() - t0;
        return v;
    };
    auto cost = [&](const Eigen::VectorXd& z) {
        ++w.costEvaluations;
        return timed([&] { return ocp.cost(z.data(), ctx, ws); });
    };
    auto project = [&](Eigen::VectorXd& v) { v = v.cwiseMax(m.lo).cwiseMin(m.hi); };

    // Limited-memory is Ipopt's own; the fast solver then uses Gauss-Newton.
    const HessianMode mode = opt.hessian == HessianMode::Exact ? HessianMode::Exact : HessianMode::GaussNewton;
    double J = timed([&] { return evaluateWithHessian(ocp, mode, m.z.data(), ctx, ws, m.g.data(), m.H.data()); });
    ++w.hessianEvaluations;
    double bestJ = J;
    m.best = m.z;
    r.status = SolveStatus::MaxIterations;
    if (!std::isfinite(J) || !m.g.allFinite()) {
        r.status = SolveStatus::EvaluationError;
        r.message = "the cost or its gradient is not finite at the initial point";
    }

    bool fuseFirstTrial = true;
    while (r.status == SolveStatus::MaxIterations) {
        // Converged? (projected gradient, scaled like Ipopt's relative tolerance)
        m.trial = m.z - m.g;
        project(m.trial);
        if ((m.trial - m.z).lpNorm<Eigen::Infinity>() <= opt.tol * std::max(1.0, std::fabs(J))) {
            r.status = SolveStatus::Converged;
            break;
        }
        if (w.iterations >= opt.maxIter)
            break;
        ++w.iterations;

        // Free variables: not at a bound that the gradient pushes against.
        m.freeIdx.clear();
        const double atBound = 1e-12;
        for (int i = 0; i < n; ++i) {
            const bool lower = m.z[i] <= m.lo[i] + atBound * std::max(1.0, std::fabs(m.lo[i])) && m.g[i] > 0;
            const bool upper = m.z[i] >= m.hi[i] - atBound * std::max(1.0, std::fabs(m.hi[i])) && m.g[i] < 0;
            if (!lower && !upper)
                m.freeIdx.push_back(i);
        }
        const int nf = static_cast<int>(m.freeIdx.size());
        auto Hff = m.Hff.topLeftCorner(nf, nf);
        for (int a = 0; a < nf; ++a)
            m.gFree[a] = m.g[m.freeIdx[static_cast<size_t>(a)]];
        double scale = 1e-12;
        for (int a = 0; a < nf; ++a)
            scale =
                std::max(scale, std::fabs(m.H(m.freeIdx[static_cast<size_t>(a)], m.freeIdx[static_cast<size_t>(a)])));

        // Levenberg-Marquardt on the free variables: (H_FF + lambda D) d = -g_F, D the diagonal
        // of H_FF. lambda adapts to how well the Gauss-Newton model predicted the decrease,
        // which keeps steps sensible far from the optimum (cold starts, stiff penalties).
        // While first trials keep being accepted, the first trial is evaluated with its
        // derivatives, which are then the next iteration's at no extra cost; after a rejection
        // the first trial costs only J again (the penalty kinks make runs of rejections).
        bool accepted = false, haveDerivatives = false, firstAttempt = false, stalled = false;
        double Jt = J;
        for (int attempt = 0; attempt < 25 && nf > 0; ++attempt) {
            for (int a = 0; a < nf; ++a)
                for (int b = 0; b < nf; ++b)
                    Hff(a, b) = m.H(m.freeIdx[static_cast<size_t>(a)], m.freeIdx[static_cast<size_t>(b)]);
            for (int a = 0; a < nf; ++a)
                Hff(a, a) += m.lambda * std::max(Hff(a, a), 1e-9 * scale) + 1e-14 * scale;
            // In place on the preallocated block: no allocation whatever the free-set size.
            Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(Hff);
            ++w.factorisations;
            if (llt.info() != Eigen::Success) {
                m.lambda = std::max(m.lambda * 10, 1e-6);
                continue;
            }
            auto rhs = m.dFree.head(nf);
            rhs = -m.gFree.head(nf);
            llt.solveInPlace(rhs);
            m.d.setZero();
            for (int a = 0; a < nf; ++a)
                m.d[m.freeIdx[static_cast<size_t>(a)]] = m.dFree[a];
            m.trial = m.z + m.d;
            project(m.trial);
            m.step = m.trial - m.z;
            m.Hstep.noalias() = m.H * m.step;
            const double predicted = -(m.g.dot(m.step) + 0.5 * m.step.dot(m.Hstep));
            haveDerivatives = attempt == 0 && fuseFirstTrial;
            if (haveDerivatives) {
                Jt = timed([&] {
                    return evaluateWithHessian(ocp, mode, m.trial.data(), ctx, ws, m.gTrial.data(), m.HTrial.data());
                });
                ++w.hessianEvaluations;
            } else {
                Jt = cost(m.trial);
            }
            if (std::isfinite(Jt) && Jt < J && predicted > 0) {
                // A good prediction lowers the damping: fast (/20) while steps keep being
                // accepted at the first try (the trials that carry their derivatives), gently
                // (/3) just after retries, where the model was wrong a moment ago. Over 720 seeded cold starts (PVTOL, CSTR, 5 and 10
                // iterations) this ends at an equal or lower cost than Ipopt in 68-72 % of the
                // cases, against 62-67 % with /3 always, and with no more evaluations; /20
                // always reaches 72-76 % but retries so often near the optimum that a solve
                // takes 18 % longer.
                const double rho = (J - Jt) / predicted;
                if (rho > 0.75)
                    m.lambda = std::max(m.lambda / (haveDerivatives ? 20.0 : 3.0), 1e-12);
                else if (rho < 0.25)
                    m.lambda *= 2;
                accepted = true;
                firstAttempt = attempt == 0;
                break;
            }
            m.Hstep.noalias() = m.H * m.d; // the step before projection onto the bounds
            if (-(m.g.dot(m.d) + 0.5 * m.d.dot(m.Hstep)) <= kMeasurable * std::max(1.0, std::fabs(J))) {
                // Rejected, and the model promised less than J can resolve even before the
                // projection: more damping only shrinks the promise. Either the gradient is at the level of rounding (a
                // stationary point to the precision of J) or a step this small could not
                // show a decrease anyway.
                stalled = true;
                break;
            }
            m.lambda = std::min(std::max(m.lambda * 3, 1e-6), 1e12);
        }
        fuseFirstTrial = accepted && firstAttempt;
        if (stalled) {
            r.status = SolveStatus::Converged;
            break;
        }
        if (!accepted) {
            // Projected gradient step with Armijo backtracking.
            haveDerivatives = false;
            double t = 1.0 / std::max(1.0, scale);
            for (int ls = 0; ls < 40 && !accepted; ++ls, t *= 0.5) {
                m.trial = m.z - t * m.g;
                project(m.trial);
                Jt = cost(m.trial);
                // Strictly lower: an "accepted" step that leaves J where it was is no progress.
                accepted = std::isfinite(Jt) && Jt < J && Jt <= J + 1e-4 * m.g.dot(m.trial - m.z);
            }
        }
        if (!accepted) {
            r.status = (m.trial - m.z).lpNorm<Eigen::Infinity>() < 1e-14 ? SolveStatus::Converged : SolveStatus::Failed;
            if (r.status == SolveStatus::Failed)
                r.message = "no descent step found";
            break;
        }
        m.z = m.trial;
        if (haveDerivatives) {
            J = Jt;
            m.g.swap(m.gTrial);
            m.H.swap(m.HTrial);
        } else {
            J = timed([&] { return evaluateWithHessian(ocp, mode, m.z.data(), ctx, ws, m.g.data(), m.H.data()); });
            ++w.hessianEvaluations;
        }
        if (!std::isfinite(J) || !m.g.allFinite()) {
            r.status = SolveStatus::EvaluationError;
            r.message = "the cost or its gradient is not finite";
            break;
        }
        if (J < bestJ) {
            bestJ = J;
            m.best = m.z;
        }
        if (timer.exceeds(opt.timeBudget, w)) {
            r.status = SolveStatus::TimeBudgetExceeded;
            break;
        }
    }
    r.z.assign(m.best.data(), m.best.data() + n);
    r.cost = bestJ;
    r.stats.clockSeconds = timer.elapsed(w);
    r.stats.totalSeconds = WallClock::now() - tStart;
    return r;
}

} // namespace mpct
