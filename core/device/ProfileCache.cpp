#include "device/ProfileCache.h"

#include "base/Machine.h"
#include "device/ProfileFile.h"
#include "ocp/OcpModel.h"
#include "ocp/OcpNative.h"
#include "solver/FastSolverSource.h"
#include "solver/SolverRegistry.h"

#include <cstdio>

namespace mpct {

std::string cachedProfilePath(const std::string& modelHash, SolverKind solver)
{
    // What a counted unit costs changes with the code that does it: the fast solver's (its box
    // QP, say) and the evaluations' (the inline sin and cos made a PVTOL evaluation a fifth
    // cheaper), so a profile fitted to another build would mis-charge: their text is in the key.
    std::string key = machineSignature() + NativeKernels::modelIndependentSource();
    if (solverInfo(solver).ownSource)
        key += std::string(fastSolverHeaderText()) + fastSolverSourceText();
    char machine[17];
    std::snprintf(machine, sizeof machine, "%016llx", fnv1a64(key));
    return cacheDirectory() + "/devices/" + machine + "-" + modelHash + "." + toString(solver) + ".device.toml";
}

std::optional<DeviceProfile> readCachedProfile(const std::string& modelHash, SolverKind solver)
{
    try {
        DeviceProfile d = readProfileFile(cachedProfilePath(modelHash, solver));
        if (d.modelHash == modelHash && d.solver == solver)
            return d;
    } catch (const ProfileError&) {
        // absent or damaged: made again
    }
    return std::nullopt;
}

CalibrationOptions calibrationForStudy(const StudyOptions& o, SolverKind solver)
{
    CalibrationOptions co;
    co.solver = solver;
    co.settings = defaultCalibrationSettings(solver);
    co.bounds = o.bounds;
    co.T = o.eval.sim.T;
    co.sim = o.eval.sim;
    co.solverOptions = o.eval.solver;
    return co;
}

CachedProfile thisMachineProfile(std::shared_ptr<const OcpModel> model, const CalibrationOptions& options,
                                 const std::function<void(int, int)>& progress, const std::function<bool()>& cancelled)
{
    const std::string hash = model->model().hash();
    CachedProfile c;
    c.path = cachedProfilePath(hash, options.solver);
    if (std::optional<DeviceProfile> cached = readCachedProfile(hash, options.solver)) {
        c.profile = std::move(*cached);
        return c;
    }
    c.profile = calibrateThisMachine(model, options, "this machine", progress, cancelled);
    c.profile.source += ", cached on first use";
    c.calibrated = true;
    try {
        makeDirectories(c.path.substr(0, c.path.rfind('/')));
        writeProfileFile(c.path, c.profile);
    } catch (const std::exception&) {
        c.path.clear(); // not cached; the study still has its profile
    }
    return c;
}

} // namespace mpct
