#pragma once
/// \file IpoptSolver.h
/// Ipopt (interior point, MUMPS) on the box-constrained OCP, as in the paper.
/// Ipopt 3.11 with MUMPS is not thread-safe: use at most one IpoptSolver per process at a time
/// (parallel studies use worker processes). No Ipopt header leaks out of this file.

#include "solver/Solver.h"

#include <memory>

namespace mpct {

class IpoptSolver final : public Solver {
public:
    IpoptSolver();
    ~IpoptSolver() override;
    IpoptSolver(const IpoptSolver&) = delete;
    IpoptSolver& operator=(const IpoptSolver&) = delete;

    std::string name() const override { return "ipopt"; }
    SolveResult solve(const Ocp& ocp, const OcpContext& ctx, OcpWorkspace& ws,
                      const std::vector<double>& z0, const SolverOptions& opt,
                      const Clock& clock) override;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace mpct
