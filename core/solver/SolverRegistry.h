#pragma once
/// \file SolverRegistry.h
/// What each solver can do, in one table: everything above asks the registry instead of
/// comparing solver names.

#include "solver/Solver.h"

#include <memory>

namespace mpct {

struct SolverInfo {
    SolverKind kind;
    /// Threads of one process may solve in parallel, one memory each (else: worker processes,
    /// as for Ipopt with MUMPS).
    bool threadSafe;
    /// Its closed loops can be exported as dependency-free C code.
    bool exportable;
    /// What the deterministic model clock charges for this solver's work, calibrated on this
    /// project's reference machine (README, Benchmarks).
    ModelClock::Costs modelClock;
};

const SolverInfo& solverInfo(SolverKind kind);
std::unique_ptr<Solver> makeSolver(SolverKind kind);
/// A clock of `kind`, the model clock with `solver`'s costs.
std::unique_ptr<Clock> makeClock(ClockKind kind, SolverKind solver);

} // namespace mpct
