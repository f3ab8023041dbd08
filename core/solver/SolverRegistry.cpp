#include "solver/SolverRegistry.h"

#include "base/Phrase.h"
#include "solver/FastSolver.h"
#include "solver/IpoptSolver.h"

#include <stdexcept>

namespace mpct {

namespace {

// Ipopt: the set-up of MUMPS and Ipopt's own linear algebra per solve and per iteration. The fast
// solver has no linear-solver set-up; what remains is the dense factorisation per iteration.
// The sub-step costs (values, and the extra of a gradient or Gauss-Newton evaluation) are the
// native sweeps', the same for both.
constexpr ModelClock::Costs kIpoptCosts{1.5e-3, 4.5e-4, 5.2e-8, 6.8e-8, 6.4e-8};
constexpr ModelClock::Costs kFastCosts{5e-6, 3e-6, 5.2e-8, 6.8e-8, 6.4e-8};

} // namespace

const std::vector<SolverInfo>& solvers()
{
    static const std::vector<SolverInfo> all{
        {SolverKind::Ipopt, MPCT_PHRASE("Phrase", "Ipopt"), MPCT_PHRASE("Phrase", "Ipopt (as in the paper)"), false,
         false, true, false, 120, kIpoptCosts},
        {SolverKind::Fast, MPCT_PHRASE("Phrase", "fast"), MPCT_PHRASE("Phrase", "fast dense solver (thread-safe)"),
         true, true, false, true, 200, kFastCosts},
    };
    return all;
}

const SolverInfo& solverInfo(SolverKind kind)
{
    for (const SolverInfo& s : solvers())
        if (s.kind == kind)
            return s;
    throw std::invalid_argument("solverInfo: no such solver");
}

void checkHessian(SolverKind solver, HessianMode hessian)
{
    if (hessian == HessianMode::LimitedMemory && !solverInfo(solver).limitedMemory)
        throw std::invalid_argument("the " + std::string(toString(solver)) +
                                    " solver takes the gauss-newton or the exact Hessian (--hessian); limited-memory "
                                    "is Ipopt's");
}

std::string solverChoices()
{
    std::string s;
    for (const SolverInfo& i : solvers())
        s.append(s.empty() ? "" : " | ").append(toString(i.kind));
    return s;
}

std::unique_ptr<Solver> makeSolver(SolverKind kind)
{
    switch (kind) {
    case SolverKind::Ipopt: return std::make_unique<IpoptSolver>();
    case SolverKind::Fast: return std::make_unique<FastSolver>();
    }
    throw std::invalid_argument("makeSolver: no such solver");
}

std::unique_ptr<Clock> makeClock(ClockKind kind, SolverKind solver)
{
    return makeClock(kind, solverInfo(solver).modelClock);
}

} // namespace mpct
