#pragma once
/// \file ControllerExport.h
/// The certified controller as code (`export --format controller`): a directory that builds with
/// a C99 compiler and libm alone and computes what the study simulated, bit for bit.
///
/// - mpct_controller.h / .c: the model's sweeps and derivatives (the text the study's native
///   sweeps are compiled from, OcpNative.h), the fast solver's iteration (the C file the study's
///   solver runs, mpct_fast_solver.c), the setting, the control bounds and the first guess baked
///   in; all state in one caller-allocated struct, no heap, no globals, no I/O;
/// - replay.c: the closed loop of the study (plant by RK4 at tau) or a replay of measured states,
///   writing u(k), the solve times and the work counters as CSV (`calibrate --from-times`);
/// - README.md (the setting, the certificate and its conditions) and a Makefile.
///
/// Only settings certified with the fast solver and the Gauss-Newton Hessian have such code
/// (Ipopt is not dependency-free); exporting another is refused with what to do instead.

#include "export/Export.h"
#include "model/Model.h"

#include <memory>
#include <string>
#include <vector>

namespace mpct {

struct ExportedFile {
    std::string name; ///< relative to the export directory
    std::string text;
};

/// The controller of candidate `c` for `model` (compiled from ctx.problem). Throws StoreError
/// when the candidate was not certified with the fast solver and Gauss-Newton.
std::vector<ExportedFile> exportController(const ExportContext& ctx, const Candidate& c,
                                           std::shared_ptr<const Model> model);

/// The same for study `studyId` of `store` (candidate < 0: the admissible setting of lowest cost).
std::vector<ExportedFile> exportControllerFromProject(const ProjectStore& store, long studyId, int candidate = -1);

/// Writes `files` into `directory` (created if missing; files of the same names are replaced, each
/// written whole or not at all). Throws StoreError naming the path.
void writeExportedFiles(const std::string& directory, const std::vector<ExportedFile>& files);

} // namespace mpct
