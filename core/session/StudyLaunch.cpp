#include "session/StudyLaunch.h"

#include "problem/ProblemReader.h"
#include "session/Project.h"

#include <algorithm>
#include <chrono>

namespace mpct {

std::vector<DeviceProfile> thisMachineProfiles(const Problem& problem, const StudyLaunch& launch,
                                               LaunchObserver& observer)
{
    const StudyOptions& o = launch.options;
    o.bounds.validate();
    const std::string hash = modelHash(problem);
    std::shared_ptr<const OcpModel> model; // compiled only to calibrate
    std::vector<DeviceProfile> out;
    for (SolverKind k : o.solvers()) {
        const auto held = std::find_if(launch.known.begin(), launch.known.end(),
                                       [&](const DeviceProfile& p) { return p.modelHash == hash && p.solver == k; });
        if (held != launch.known.end()) {
            observer.profileFound(*held, {});
            out.push_back(*held);
            continue;
        }
        if (std::optional<DeviceProfile> cached = readCachedProfile(hash, k)) {
            observer.profileFound(*cached, cachedProfilePath(hash, k));
            out.push_back(std::move(*cached));
            continue;
        }
        if (!model)
            model = OcpModel::compile(problem, launch.file, launch.backend);
        observer.calibrating(k);
        const auto t0 = std::chrono::steady_clock::now();
        const CachedProfile made = thisMachineProfile(
            model, calibrationForStudy(o, k), [&](int done, int total) { observer.calibrationProgress(done, total); },
            [&] { return observer.cancelled(); });
        observer.calibrated(made, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        out.push_back(made.profile);
    }
    return out;
}

std::unique_ptr<StudySession> startStudy(const StudyLaunch& launch, LaunchObserver& observer,
                                         const StoreOpener& openStore)
{
    StudyOptions o = launch.options;
    o.validate(); // before calibrating: a refused option costs nothing
    if (launch.thisMachine) {
        ReadResult rr = readProblem(launch.text, launch.file);
        if (!rr.problem)
            throw CompileError(rr.errors);
        checkStudyForProblem(*rr.problem, o);
        o.eval.devices = thisMachineProfiles(*rr.problem, launch, observer);
        o.eval.clock = ClockKind::Model;
    }
    ProjectStore* store = openStore ? openStore() : nullptr;
    return StudySession::create(store, launch.text, launch.file, o, launch.backend);
}

std::unique_ptr<StudySession> startRecertification(ProjectStore& store, const RecertifyLaunch& launch,
                                                   LaunchObserver& observer)
{
    const long sid = launch.studyId > 0 ? launch.studyId : latestStudyId(store);
    const StudyRecord record = loadStudy(store, sid);
    requireFinished(store, record, sid);
    const Candidate& c = chooseCandidate(record, sid, launch.candidate);
    std::vector<DeviceProfile> devices = launch.devices;
    const EvalOptions& eval = record.study.options.eval;
    if (devices.empty() && !eval.devices.empty() && !eval.deviceFor(launch.solver)) {
        // The study modelled its device: so does the re-certification, with this machine's profile.
        StudyLaunch study;
        study.text = record.stored.text;
        study.file = record.stored.file;
        study.options = record.study.options;
        study.options.eval.solverKind = launch.solver;
        study.options.sampleSolver = false;
        study.known = launch.known;
        study.backend = launch.backend;
        devices = thisMachineProfiles(record.problem, study, observer);
    }
    return StudySession::recertify(store, sid, c.index, launch.solver, devices, launch.backend);
}

} // namespace mpct
