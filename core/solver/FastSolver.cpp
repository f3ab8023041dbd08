#include "solver/FastSolver.h"

#include "solver/mpct_fast_solver.h"

#include <cmath>

namespace mpct {

namespace {

struct FastMemory final : SolverMemory {
    std::vector<double> scratch;
    std::vector<int> freeIdx;
    std::vector<double> z, lo, hi;

    void resize(int n)
    {
        const size_t size = static_cast<size_t>(n);
        if (z.size() == size && !scratch.empty())
            return;
        scratch.assign(MPCT_FAST_MEMORY_DOUBLES(n), 0.0);
        freeIdx.assign(size, 0);
        z.assign(size, 0.0);
        lo.assign(size, 0.0);
        hi.assign(size, 0.0);
    }
};

/// What the C iteration calls back: the Ocp's evaluations (timed) and the time budget.
struct Callbacks {
    const Ocp& ocp;
    const OcpContext& ctx;
    OcpWorkspace& ws;
    HessianMode mode;
    const SolveTimer& timer;
    double budget;
    SolveResult& r;

    template <class F>
    double timed(F&& f)
    {
        const double t0 = WallClock::now();
        const double v = f();
        r.stats.evalSeconds += WallClock::now() - t0;
        return v;
    }
    void count(const mpct_fast_work& w)
    {
        SolveWork& s = r.stats.work;
        s.iterations = w.iterations;
        s.costEvaluations = w.cost_evaluations;
        s.hessianEvaluations = w.hessian_evaluations;
        s.factorisations = w.factorisations;
        s.qpSteps = w.qp_steps;
    }
    static double evaluate(void* user, const double* z, double* grad, double* hess)
    {
        Callbacks& c = *static_cast<Callbacks*>(user);
        return c.timed([&] { return evaluateWithHessian(c.ocp, c.mode, z, c.ctx, c.ws, grad, hess); });
    }
    static double cost(void* user, const double* z)
    {
        Callbacks& c = *static_cast<Callbacks*>(user);
        return c.timed([&] { return c.ocp.cost(z, c.ctx, c.ws); });
    }
    static int stop(void* user, const mpct_fast_work* w)
    {
        Callbacks& c = *static_cast<Callbacks*>(user);
        c.count(*w);
        return c.timer.exceeds(c.budget, c.r.stats.work) ? 1 : 0;
    }
};

SolveStatus statusOf(mpct_fast_status s)
{
    switch (s) {
    case MPCT_FAST_CONVERGED: return SolveStatus::Converged;
    case MPCT_FAST_MAX_ITERATIONS: return SolveStatus::MaxIterations;
    case MPCT_FAST_STOPPED: return SolveStatus::TimeBudgetExceeded;
    case MPCT_FAST_EVALUATION_ERROR: return SolveStatus::EvaluationError;
    case MPCT_FAST_FAILED: break;
    }
    return SolveStatus::Failed;
}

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
    SolveResult r;
    SolveWork& w = r.stats.work;
    w.subSteps = ocp.subSteps();
    w.steps = ocp.steps();
    w.nz = n;
    std::copy(ocp.zMin().begin(), ocp.zMin().end(), m.lo.begin());
    std::copy(ocp.zMax().begin(), ocp.zMax().end(), m.hi.begin());
    std::copy(z0.begin(), z0.begin() + n, m.z.begin());

    // Limited-memory is Ipopt's own; the fast solver then uses Gauss-Newton.
    const HessianMode mode = opt.hessian == HessianMode::Exact ? HessianMode::Exact : HessianMode::GaussNewton;
    Callbacks cb{ocp, ctx, ws, mode, timer, opt.timeBudget, r};
    const mpct_fast_problem problem{&Callbacks::evaluate, &Callbacks::cost,
                                    std::isinf(opt.timeBudget) ? nullptr : &Callbacks::stop, &cb};
    mpct_fast_work work{};
    const char* message = "";
    double J = 0.0;
    const mpct_fast_status s = mpct_fast_solve(&problem, n, m.lo.data(), m.hi.data(), m.z.data(), &J, opt.maxIter,
                                               opt.tol, m.scratch.data(), m.freeIdx.data(), &work, &message);
    cb.count(work);
    r.status = statusOf(s);
    r.message = message;
    r.z.assign(m.z.begin(), m.z.end());
    r.cost = J;
    r.stats.clockSeconds = timer.elapsed(w);
    r.stats.totalSeconds = WallClock::now() - tStart;
    return r;
}

} // namespace mpct
