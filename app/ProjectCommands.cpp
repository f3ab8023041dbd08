// `mpctuner resume | list | export`: working with a project file.
#include "Commands.h"

#include "session/Devices.h"
#include "session/Exports.h"
#include "session/Project.h"
#include "session/StudySession.h"
#include "solver/SolverRegistry.h"
#include "store/ProjectStore.h"
#include "store/StudyRecord.h"

#include <cstdio>
#include <iostream>
#include <sstream>

namespace mpct::cli {

namespace {

int resume(const std::string& path, long studyId, int jobs, const std::string& json, const Launch& launch)
{
    std::unique_ptr<ProjectStore> store;
    std::unique_ptr<StudySession> session;
    try {
        store = ProjectStore::open(path, ProjectStore::Mode::ReadWrite);
        if (studyId <= 0)
            studyId = latestStudyId(*store);
        if (store->study(studyId).status == StudyStatus::Finished)
            std::cerr << "study " << studyId << " is already finished; reporting it from the stored evaluations\n";
        session = StudySession::resume(*store, studyId, launch.backend);
    } catch (const std::exception& e) {
        std::cerr << "mpctuner resume: " << e.what() << "\n";
        return 1;
    }
    return runSession(*session, jobs, json, store.get(), launch);
}

int list(const std::string& path)
{
    try {
        // The whole listing first: a damaged study is refused before anything is printed.
        auto store = ProjectStore::open(path, ProjectStore::Mode::ReadOnly);
        const bool busy = ProjectStore::inUse(path);
        std::ostringstream os;
        os << path << " (schema " << store->schemaVersion() << ")\n";
        os << "problems:\n";
        for (const auto& p : store->problems())
            os << "  " << p.id << "  " << p.name << "  (" << p.file << ", hash " << p.hash << ")\n";
        os << "studies:\n";
        for (const auto& s : store->studies()) {
            StudyStatus status = s.status;
            if (status == StudyStatus::Running && !busy)
                status = StudyStatus::Interrupted; // nobody holds the project: the process that ran it is gone
            const StudyRecord record = loadStudy(*store, s.id); // checked: a damaged study is reported
            int adm = 0;
            for (const auto& c : record.candidates)
                adm += c.status == Candidate::Status::Admissible;
            const auto& excl = record.excludedAfterBatch;
            char line[400];
            std::snprintf(line, sizeof line,
                          "  %ld  problem %ld  %-11s  %d candidates, %d x %d scenarios, dev_acc %g, clock %s  "
                          "%d evaluations stored, batches done %zu/%d",
                          s.id, s.problemId, toString(status),
                          std::max(s.options.nTrials, static_cast<int>(record.candidates.size())), s.options.nBatches,
                          s.options.batchSize, s.options.eval.sim.devAcc, toString(s.options.eval.clock), s.evaluations,
                          excl.size(), s.options.nBatches);
            os << line;
            if (s.status == StudyStatus::Finished) {
                std::snprintf(line, sizeof line, ", %d admissible, %.1f s", adm, s.wallSeconds);
                os << line;
            }
            os << "  (started " << s.started << ")\n";
        }
        std::cout << os.str();
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "mpctuner list: " << e.what() << "\n";
        return 1;
    }
}

struct ExportArgs {
    std::string path;
    long study = 0;
    int candidate = -1;
    bool best = false;
    std::string format = "json";
    std::string out;
    bool indicators = false;
};

int exportCmd(const ExportArgs& a)
{
    try {
        auto store = ProjectStore::open(a.path, ProjectStore::Mode::ReadOnly);
        const long sid = a.study > 0 ? a.study : latestStudyId(*store);
        ExportFormat f;
        if (a.format == "csv")
            f = a.indicators ? ExportFormat::IndicatorsCsv : ExportFormat::AdmissibleCsv;
        else if (a.format == "json")
            f = ExportFormat::SettingJson;
        else if (a.format == "header")
            f = ExportFormat::SettingHeader;
        else if (a.format == "controller")
            f = ExportFormat::Controller;
        else
            throw std::invalid_argument("--format must be json, header, csv or controller");
        if (f == ExportFormat::Controller && a.out.empty())
            throw std::invalid_argument("--format controller writes a directory: give it with --out DIR");
        if (a.out.empty()) {
            std::cout << exportStudyText(*store, sid, f, a.candidate);
        } else {
            exportStudy(*store, sid, f, a.candidate, a.out);
            std::cerr << (f == ExportFormat::Controller
                              ? "controller written to " + a.out + "/ (build it with make; see its README.md)"
                              : "written to " + a.out)
                      << "\n";
        }
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "mpctuner export: " << e.what() << "\n";
        return 1;
    }
}

struct RecertifyArgs {
    std::string path;
    long study = 0;
    int candidate = -1;
    std::string solver = "fast";
    std::vector<std::string> devices;
    int jobs = 1;
    std::string json;
};

/// Phase 2 of one setting again with another solver: a new study in the same project, on the
/// same scenarios, whose one candidate is that setting (StudyOptions::recertified).
int recertify(const RecertifyArgs& a, const Launch& launch)
{
    std::unique_ptr<ProjectStore> store;
    std::unique_ptr<StudySession> session;
    try {
        store = ProjectStore::open(a.path, ProjectStore::Mode::ReadWrite);
        RecertifyLaunch r;
        r.studyId = a.study;
        r.candidate = a.candidate;
        r.solver = parseEnum<SolverKind>(a.solver);
        r.devices = readDeviceProfiles(a.devices);
        r.backend = launch.backend;
        ConsoleLaunch console;
        session = startRecertification(*store, r, console);
        const Candidate& c = session->options().recertified.front();
        std::cerr << "re-certifying candidate " << c.index << " of the study (" << toString(c.solver) << ", "
                  << toString(c.status) << ") with the " << toString(r.solver) << " solver as study "
                  << session->studyId() << "\n";
    } catch (const std::exception& e) {
        std::cerr << "mpctuner recertify: " << e.what() << "\n";
        return 1;
    }
    const int rc = runSession(*session, a.jobs, a.json, store.get(), launch);
    if (rc == 0)
        std::cerr << "export it: mpctuner export " << a.path << " --study " << session->studyId()
                  << " --format controller --out DIR\n";
    return rc;
}

} // namespace

void addProjectCommands(CLI::App& app, int& exitCode, const Launch& launch)
{
    {
        struct Args {
            std::string path, json;
            long study = 0;
            int jobs = 1;
        };
        auto a = std::make_shared<Args>();
        auto* cmd = app.add_subcommand("resume", "Continue an interrupted study of a project file");
        cmd->add_option("PROJECT", a->path, "project file (.mpcproj)")->required();
        cmd->add_option("--study", a->study, "study id (default: the latest)");
        cmd->add_option("--jobs", a->jobs, "worker processes")->capture_default_str();
        cmd->add_option("--json", a->json, "write the full results as JSON");
        cmd->callback([a, &exitCode, &launch] { exitCode = resume(a->path, a->study, a->jobs, a->json, launch); });
    }
    {
        auto path = std::make_shared<std::string>();
        auto* cmd = app.add_subcommand("list", "Show the problems and studies of a project file");
        cmd->add_option("PROJECT", *path, "project file (.mpcproj)")->required();
        cmd->callback([path, &exitCode] { exitCode = list(*path); });
    }
    {
        auto a = std::make_shared<ExportArgs>();
        auto* cmd = app.add_subcommand(
            "export", "Export a chosen setting (JSON, C header, the certified controller as C) or the results (CSV)");
        cmd->add_option("PROJECT", a->path, "project file (.mpcproj)")->required();
        cmd->add_option("--study", a->study, "study id (default: the latest)");
        auto* cand = cmd->add_option("--candidate", a->candidate, "candidate index");
        cmd->add_flag("--best", a->best, "the admissible setting of lowest cost (the default)")->excludes(cand);
        cmd->add_option("--format", a->format, "json | header | csv | controller (a C99 directory, with --out DIR)")
            ->capture_default_str();
        cmd->add_flag("--indicators", a->indicators,
                      "with --format csv: per-scenario indicators of the admissible settings (of the one "
                      "given with --candidate)");
        cmd->add_option("--out", a->out, "write to this file (a directory for controller) instead of standard output");
        cmd->callback([a, &exitCode] { exitCode = exportCmd(*a); });
    }
    {
        auto a = std::make_shared<RecertifyArgs>();
        auto* cmd = app.add_subcommand(
            "recertify", "Certify one setting of a finished study again with another solver (a new study of the "
                         "project, on the same scenarios), e.g. an Ipopt setting with the fast solver to export it");
        cmd->add_option("PROJECT", a->path, "project file (.mpcproj)")->required();
        cmd->add_option("--study", a->study, "study id (default: the latest)");
        cmd->add_option("--candidate", a->candidate, "candidate index (default: the best admissible)");
        cmd->add_option("--solver", a->solver, solverChoices())->capture_default_str();
        cmd->add_option("--device", a->devices, "device profile for the solver (default: the study's clock)");
        cmd->add_option("--jobs", a->jobs, "parallel jobs")->capture_default_str();
        cmd->add_option("--json", a->json, "write the full results as JSON");
        cmd->callback([a, &exitCode, &launch] { exitCode = recertify(*a, launch); });
    }
}

} // namespace mpct::cli
