#pragma once
/// \file Environment.h
/// The environment variables that change what the two programs do, read here and nowhere else:
/// main() of mpctuner and of the workbench turn them into typed options and pass those down
/// (core/ and widgets/ read none of them), except where the native code's compiler and cache
/// live (MPCT_CC, MPCT_CACHE_DIR, XDG_CACHE_HOME, HOME, TMPDIR), which core/base reads itself:
/// see docs/architecture.md, "Switches".

#include "ocp/OcpBackend.h"

namespace mpct::app {

/// MPCT_NATIVE=0: the OCP sweeps interpreted instead of compiled for the model (the same
/// results, slower: for a machine without a C compiler, or to compare).
OcpBackend ocpBackendFromEnvironment();

/// MPCT_NO_DIALOGS set (to anything): the workbench opens no modal box (tests, screenshots).
bool noDialogsFromEnvironment();

/// What an MPI launcher told this process: Open MPI's mpirun sets OMPI_COMM_WORLD_SIZE, PMI and
/// PMIx launchers (srun, hydra) PMI_SIZE or PMIX_RANK.
struct MpiLaunch {
    bool started = false; ///< a launcher started this process
    int ranks = 0;        ///< the rank count it announced, 0 if none
};
MpiLaunch mpiLaunchFromEnvironment();

} // namespace mpct::app
