#pragma once
/// \file Environment.h
/// The environment variables that change what the two programs do, read here and nowhere else:
/// main() of mpctuner and of the workbench turn them into typed options and pass those down
/// (core/ and widgets/ read none of them). Locations (MPCT_CACHE_DIR, XDG_CACHE_HOME, TMPDIR)
/// and the compiler of the native code (CC) are read where they are used.

#include "ocp/OcpBackend.h"

namespace mpct::app {

/// MPCT_NATIVE=0: the OCP sweeps interpreted instead of compiled for the model (the same
/// results, slower: for a machine without a C compiler, or to compare).
OcpBackend ocpBackendFromEnvironment();

/// MPCT_NO_DIALOGS set (to anything): the workbench opens no modal box (tests, screenshots).
bool noDialogsFromEnvironment();

} // namespace mpct::app
