#pragma once
/// \file WorkbenchOptions.h
/// How the workbench runs, decided by its main() (app/Environment.h turns the environment into
/// these) and passed to the window: nothing in widgets/ reads the environment.

#include "ocp/OcpBackend.h"

namespace mpct::gui {

struct WorkbenchOptions {
    /// false: no modal box opens (tests, screenshots). An error is said in the status bar and
    /// logged, a question gets its safe answer (a very large study is not run, unsaved edits
    /// are dropped, a running job is cancelled on quit), and the file dialogs stay shut.
    bool dialogs = true;
    /// How the OCP sweeps of everything the window starts run (MPCT_NATIVE=0: interpreted).
    OcpBackend backend = OcpBackend::Native;
};

} // namespace mpct::gui
