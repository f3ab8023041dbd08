// The TNLP adapter: forwards Ipopt's callbacks to the Ocp, counts evaluations, charges the
// clock, and stops the solve once the real-time budget is spent.
//
//   min J(z)  s.t.  zMin <= z <= zMax      (no general constraints, m = 0)
//
// Start point: the caller's z0 (warm start). Hessian: the Ocp's Gauss-Newton or exact matrix
// (both given to Ipopt as its "exact" Hessian), or Ipopt's own limited-memory approximation.
#include "solver/IpoptSolver.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <chrono>
#include <cmath>

namespace mpct {

namespace {

using Ipopt::Index;
using Ipopt::Number;

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

class OcpTnlp final : public Ipopt::TNLP {
public:
    OcpTnlp(const Ocp& ocp, const OcpContext& ctx, const std::vector<double>& z0, const SolverOptions& opt,
            const Clock& clock, OcpWorkspace& ws)
        : m_ocp(ocp), m_ctx(ctx), m_z0(z0), m_opt(opt), m_timer(clock), m_ws(ws), m_n(ocp.nz()),
          m_grad(static_cast<size_t>(m_n)), m_hess(static_cast<size_t>(m_n * m_n)),
          m_lastZ(static_cast<size_t>(m_n), std::nan(""))
    {
        m_result.z = z0;
        m_result.stats.work.subSteps = ocp.subSteps();
        m_result.stats.work.steps = ocp.steps();
        m_result.stats.work.nz = m_n;
    }

    SolveResult& result() { return m_result; }
    const SolveTimer& timer() const { return m_timer; }

    bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& index_style) override
    {
        n = m_n;
        m = 0;
        nnz_jac_g = 0;
        nnz_h_lag = m_opt.hessian == HessianMode::LimitedMemory ? 0 : m_n * (m_n + 1) / 2;
        index_style = C_STYLE;
        return true;
    }

    bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index, Number*, Number*) override
    {
        for (Index i = 0; i < n; ++i) {
            x_l[i] = m_ocp.zMin()[static_cast<size_t>(i)];
            x_u[i] = m_ocp.zMax()[static_cast<size_t>(i)];
        }
        return true;
    }

    bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index, bool init_lambda,
                            Number*) override
    {
        if (init_x)
            std::copy(m_z0.begin(), m_z0.end(), x);
        return !init_z && !init_lambda;
    }

    bool eval_f(Index, const Number* x, bool new_x, Number& obj_value) override
    {
        if (!new_x && m_haveCost && same(x)) {
            obj_value = m_cost;
            return std::isfinite(m_cost);
        }
        const double t0 = now();
        m_cost = m_ocp.cost(x, m_ctx, m_ws);
        m_result.stats.evalSeconds += now() - t0;
        ++m_result.stats.work.costEvaluations;
        remember(x, false);
        obj_value = m_cost;
        return std::isfinite(m_cost);
    }

    bool eval_grad_f(Index n, const Number* x, bool new_x, Number* grad_f) override
    {
        if (!(m_haveGrad && same(x))) {
            const double t0 = now();
            if (m_opt.hessian != HessianMode::LimitedMemory) {
                // Ipopt asks for the Hessian at every point where it asks for the gradient (the
                // accepted iterate); one pass gives both.
                m_cost = evaluateWithHessian(m_ocp, m_opt.hessian, x, m_ctx, m_ws, m_grad.data(), m_hess.data());
                ++m_result.stats.work.hessianEvaluations;
            } else {
                m_cost = m_ocp.costGradient(x, m_ctx, m_ws, m_grad.data());
                ++m_result.stats.work.gradientEvaluations;
            }
            m_result.stats.evalSeconds += now() - t0;
            remember(x, true);
            m_haveHess = m_opt.hessian != HessianMode::LimitedMemory;
        }
        std::copy(m_grad.begin(), m_grad.end(), grad_f);
        for (Index i = 0; i < n; ++i)
            if (!std::isfinite(grad_f[i]))
                return false;
        return true;
    }

    bool eval_g(Index, const Number*, bool, Index, Number*) override { return true; }

    bool eval_jac_g(Index, const Number*, bool, Index, Index, Index*, Index*, Number*) override { return true; }

    bool eval_h(Index n, const Number* x, bool, Number obj_factor, Index, const Number*, bool, Index, Index* iRow,
                Index* jCol, Number* values) override
    {
        if (!values) { // structure: dense lower triangle, row by row
            Index k = 0;
            for (Index i = 0; i < n; ++i)
                for (Index j = 0; j <= i; ++j) {
                    iRow[k] = i;
                    jCol[k] = j;
                    ++k;
                }
            return true;
        }
        if (!(m_haveHess && same(x))) {
            const double t0 = now();
            m_cost = evaluateWithHessian(m_ocp, m_opt.hessian, x, m_ctx, m_ws, m_grad.data(), m_hess.data());
            m_result.stats.evalSeconds += now() - t0;
            ++m_result.stats.work.hessianEvaluations;
            remember(x, true);
            m_haveHess = true;
        }
        Index k = 0;
        for (Index i = 0; i < n; ++i)
            for (Index j = 0; j <= i; ++j) {
                values[k] = obj_factor * m_hess[static_cast<size_t>(j * n + i)];
                if (!std::isfinite(values[k]))
                    return false;
                ++k;
            }
        return true;
    }

    bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number, Number, Number, Number,
                               Number, Index, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override
    {
        m_result.stats.work.iterations = iter;
        m_result.stats.work.factorisations = iter; // one factorisation of the KKT system per iteration
        if (m_timer.exceeds(m_opt.timeBudget, m_result.stats.work)) {
            m_budgetExceeded = true;
            return false;
        }
        return true;
    }

    void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                           const Number*, const Number*, Number obj_value, const Ipopt::IpoptData*,
                           Ipopt::IpoptCalculatedQuantities*) override
    {
        if (x) {
            m_result.z.assign(x, x + n);
            m_result.cost = obj_value;
            m_finalized = true;
        }
    }

    bool budgetExceeded() const { return m_budgetExceeded; }
    bool finalized() const { return m_finalized; }

private:
    bool same(const Number* x) const
    {
        for (Index i = 0; i < m_n; ++i)
            if (x[i] != m_lastZ[static_cast<size_t>(i)])
                return false;
        return true;
    }
    void remember(const Number* x, bool withGrad)
    {
        const bool sameAsBefore = same(x);
        std::copy(x, x + m_n, m_lastZ.begin());
        m_haveCost = true;
        m_haveGrad = withGrad || (sameAsBefore && m_haveGrad);
        m_haveHess = sameAsBefore && m_haveHess;
    }

    const Ocp& m_ocp;
    const OcpContext& m_ctx;
    const std::vector<double>& m_z0;
    const SolverOptions& m_opt;
    SolveTimer m_timer; ///< started when the adapter is made, just before Ipopt runs
    OcpWorkspace& m_ws;
    Index m_n;
    std::vector<double> m_grad, m_hess, m_lastZ;
    double m_cost = 0.0;
    bool m_haveCost = false, m_haveGrad = false, m_haveHess = false;
    bool m_budgetExceeded = false, m_finalized = false;
    SolveResult m_result;
};

SolveStatus mapStatus(Ipopt::ApplicationReturnStatus s, bool budgetExceeded, std::string& message)
{
    using namespace Ipopt;
    switch (s) {
    case Solve_Succeeded:
    case Solved_To_Acceptable_Level:
    case Feasible_Point_Found: return SolveStatus::Converged;
    case Maximum_Iterations_Exceeded: return SolveStatus::MaxIterations;
    case Maximum_CpuTime_Exceeded: return SolveStatus::TimeBudgetExceeded;
    case User_Requested_Stop:
        if (budgetExceeded)
            return SolveStatus::TimeBudgetExceeded;
        message = "stopped by request";
        return SolveStatus::Failed;
    case Invalid_Number_Detected:
        message = "Ipopt: invalid number (NaN or Inf) in the cost or its derivatives";
        return SolveStatus::EvaluationError;
    case Infeasible_Problem_Detected: message = "Ipopt: infeasible problem detected"; break;
    case Search_Direction_Becomes_Too_Small: message = "Ipopt: search direction too small"; break;
    case Diverging_Iterates: message = "Ipopt: diverging iterates"; break;
    case Restoration_Failed: message = "Ipopt: restoration phase failed"; break;
    case Error_In_Step_Computation: message = "Ipopt: error in step computation"; break;
    case Not_Enough_Degrees_Of_Freedom: message = "Ipopt: not enough degrees of freedom"; break;
    case Invalid_Problem_Definition: message = "Ipopt: invalid problem definition"; break;
    case Invalid_Option: message = "Ipopt: invalid option"; break;
    default: message = "Ipopt: return status " + std::to_string(static_cast<int>(s)); break;
    }
    return SolveStatus::Failed;
}

/// The Ipopt application, made and initialised once per memory.
struct IpoptMemory final : SolverMemory {
    IpoptMemory()
    {
        app = IpoptApplicationFactory();
        auto opts = app->Options();
        opts->SetStringValue("sb", "yes"); // no banner
        opts->SetIntegerValue("print_level", 0);
        opts->SetStringValue("linear_solver", "mumps"); // the only one built in; others exit(1)
        // Initialize("") reads no ipopt.opt from the working directory.
        const Ipopt::ApplicationReturnStatus st = app->Initialize("");
        initialized = st == Ipopt::Solve_Succeeded;
        if (!initialized)
            initError = "Ipopt failed to initialise (status " + std::to_string(static_cast<int>(st)) + ")";
    }
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
    bool initialized = false;
    std::string initError;
};

} // namespace

std::unique_ptr<SolverMemory> IpoptSolver::makeMemory() const { return std::make_unique<IpoptMemory>(); }

SolveResult IpoptSolver::solve(const Ocp& ocp, const OcpContext& ctx, OcpWorkspace& ws, SolverMemory& mem,
                               const std::vector<double>& z0, const SolverOptions& opt, const Clock& clock) const
{
    const double t0 = now();
    IpoptMemory& m = static_cast<IpoptMemory&>(mem);
    if (!m.initialized) {
        SolveResult r;
        r.z = z0;
        r.message = m.initError;
        return r;
    }
    auto opts = m.app->Options();
    opts->SetIntegerValue("max_iter", opt.maxIter);
    opts->SetNumericValue("tol", opt.tol);
    opts->SetStringValue("hessian_approximation",
                         opt.hessian == HessianMode::LimitedMemory ? "limited-memory" : "exact");

    Ipopt::SmartPtr<OcpTnlp> nlp = new OcpTnlp(ocp, ctx, z0, opt, clock, ws);
    SolveResult r;
    try {
        const Ipopt::ApplicationReturnStatus st = m.app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
        r = nlp->result();
        r.status = mapStatus(st, nlp->budgetExceeded(), r.message);
        // Ipopt's iteration count is authoritative when it reports statistics.
        if (auto stats = m.app->Statistics(); Ipopt::IsValid(stats))
            r.stats.work.iterations = stats->IterationCount();
        r.stats.work.factorisations = r.stats.work.iterations;
    } catch (const std::exception& e) {
        r = nlp->result();
        r.status = SolveStatus::Failed;
        r.message = std::string("Ipopt threw: ") + e.what();
    } catch (...) {
        r = nlp->result();
        r.status = SolveStatus::Failed;
        r.message = "Ipopt threw an unknown exception";
    }
    // J at the returned point, by our own evaluation (consistent whatever the status).
    r.cost = ocp.cost(r.z.data(), ctx, ws);
    if (!std::isfinite(r.cost) && r.status != SolveStatus::Failed) {
        r.status = SolveStatus::EvaluationError;
        r.message = "cost is not finite at the returned point";
    }
    r.stats.clockSeconds = nlp->timer().elapsed(r.stats.work);
    r.stats.totalSeconds = now() - t0;
    return r;
}

} // namespace mpct
