#pragma once
/// \file IpoptSolver.h
/// Ipopt (interior point, MUMPS) on the box-constrained OCP, as in the paper.
/// Ipopt 3.11 with MUMPS is not thread-safe: at most one thread of a process may solve with Ipopt
/// at a time (parallel studies use worker processes). The Ipopt application lives in the
/// caller's memory (makeMemory). No Ipopt header leaks out of this file.

#include "solver/Solver.h"

namespace mpct {

class IpoptSolver final : public Solver {
public:
    SolverKind kind() const override { return SolverKind::Ipopt; }
    std::unique_ptr<SolverMemory> makeMemory() const override;
    SolveResult solve(const Ocp& ocp, const OcpContext& ctx, OcpWorkspace& ws, SolverMemory& mem,
                      const std::vector<double>& z0, const SolverOptions& opt, const Clock& clock) const override;
};

} // namespace mpct
