#pragma once
/// \file Export.h
/// Exports of a study's results: the chosen setting as JSON or as a C header (for the
/// controller's deployment), and the admissible settings or per-scenario indicators as CSV.
/// The command line and the workbench's export dialog both call these.

#include "codec/Codec.h"
#include "design/Study.h"
#include "problem/Problem.h"

#include <string>
#include <vector>

namespace mpct {

/// What an export needs to know about the study.
struct ExportContext {
    const Problem& problem;
    std::string problemHash; ///< ProjectStore::hashText of the document
    long studyId = 0;
    const StudyOptions& options;
    long scenariosPerSurvivor = 0;
    double certifiedEta = 1.0;
    int certificateTrials = 0; ///< the certificate's N_trials (design/Study.h)
    std::string project;       ///< the project file's path, for the commands a message suggests
};
/// How `c` computes its control: solver, Hessian, transcription, bounds, device (codec/Codec.h).
ExportedController describeController(const ExportContext& ctx, const Candidate& c);
/// Every pi component, n_steps, tau, tau_u, T_pred, the problem's name and text hash, and the
/// study's certificate.
std::string exportSettingJson(const ExportContext& ctx, const Candidate& c);
/// A C header: `#define`s and a `static const struct` with the same content.
std::string exportSettingHeader(const ExportContext& ctx, const Candidate& c);
/// One row per admissible setting, best first, with a header row.
std::string exportAdmissibleCsv(const ExportContext& ctx, const std::vector<Candidate>& candidates);
/// One row per admissible setting (with `everyCandidate`, per candidate of `candidates`, the
/// excluded ones to the batch that excluded them) and scenario it was evaluated on.
std::string exportIndicatorsCsv(const ExportContext& ctx, const std::vector<Candidate>& candidates,
                                const EvaluationCache& evaluations, bool everyCandidate = false);

class ProjectStore;
struct StudyRecord;

/// What the exports of `record` need to know (it refers to `record`, which must outlive it).
ExportContext exportContext(const StudyRecord& record, long studyId, const std::string& project = "PROJECT");

/// What an export writes: a text file, or with Controller a directory of C code (ControllerExport.h).
enum class ExportFormat { SettingJson, SettingHeader, AdmissibleCsv, IndicatorsCsv, Controller };

/// The export of study `studyId` of `store`: `candidate` < 0 chooses the admissible setting of
/// lowest cost. The command line and the workbench both export through this. Throws
/// StoreError naming what is missing (no such study, unfinished, no admissible setting, ...).
/// (Controller is a directory: exportToPath.)
std::string exportFromProject(const ProjectStore& store, long studyId, ExportFormat format, int candidate = -1);
/// Writes the export to `path`, a file written whole or not at all, or for Controller a directory
/// (ControllerExport.cpp). The command line and the workbench's dialog both write through this.
void exportToPath(const ProjectStore& store, long studyId, ExportFormat format, int candidate, const std::string& path);

} // namespace mpct
