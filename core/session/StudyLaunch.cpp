#include "session/StudyLaunch.h"

#include "problem/ProblemReader.h"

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

} // namespace mpct
