#pragma once
/// \file SolverRegistry.h
/// What each solver can do, in one table: everything above asks the registry instead of
/// comparing solver names.

#include "solver/Solver.h"

#include <memory>
#include <string>
#include <vector>

namespace mpct {

struct SolverInfo {
    SolverKind kind;
    /// As a person reads it ("Ipopt", "fast"), and what it is, for a choice in a list: English
    /// phrases (base/Phrase.h) the workbench translates.
    const char* name;
    const char* label;
    /// Threads of one process may solve in parallel, one memory each (else: worker processes,
    /// as for Ipopt with MUMPS).
    bool threadSafe;
    /// Its closed loops can be exported as dependency-free C code.
    bool exportable;
    /// It takes the limited-memory (quasi-Newton) Hessian besides Gauss-Newton and exact.
    bool limitedMemory;
    /// Its own source is compiled into this build (the fast solver's C): what a unit of its work
    /// costs changes with that text, so this machine's cached profile is keyed by it.
    bool ownSource;
    /// Settings a calibration draws by default, so that one takes well under a minute on PVTOL
    /// (an Ipopt solve costs a hundred times a fast one).
    int calibrationSettings;
    /// What the deterministic model clock charges for this solver's work, calibrated on this
    /// project's reference machine (README, Benchmarks).
    ModelClock::Costs modelClock;
};

const SolverInfo& solverInfo(SolverKind kind);
/// Every solver, in the order a list offers them.
const std::vector<SolverInfo>& solvers();
/// Throws std::invalid_argument when `solver` does not take `hessian`, saying which ones it takes.
void checkHessian(SolverKind solver, HessianMode hessian);
/// "ipopt | fast": the names the command line takes, for its help.
std::string solverChoices();
std::unique_ptr<Solver> makeSolver(SolverKind kind);
/// A clock of `kind`, the model clock with `solver`'s costs.
std::unique_ptr<Clock> makeClock(ClockKind kind, SolverKind solver);

} // namespace mpct
