#include "session/Devices.h"

#include "device/ProfileFile.h"
#include "device/TimesCsv.h"
#include "ocp/OcpModel.h"
#include "solver/SolverRegistry.h"

namespace mpct {

DeviceProfile readDeviceProfile(const std::string& path) { return readProfileFile(path); }

std::vector<DeviceProfile> readDeviceProfiles(const std::vector<std::string>& paths)
{
    std::vector<DeviceProfile> out;
    for (const std::string& p : paths)
        out.push_back(readProfileFile(p));
    return out;
}

void writeDeviceProfile(const std::string& path, const DeviceProfile& profile) { writeProfileFile(path, profile); }

std::optional<DeviceProfile> machineProfile(const Problem& problem, SolverKind solver,
                                            const std::vector<DeviceProfile>& known)
{
    const std::string hash = modelHash(problem);
    for (const DeviceProfile& p : known)
        if (p.modelHash == hash && p.solver == solver)
            return p;
    return readCachedProfile(hash, solver);
}

CachedProfile calibrateForStudy(const Problem& problem, const std::string& file, const StudyOptions& options,
                                SolverKind solver, OcpBackend backend, const std::function<void(int, int)>& progress,
                                const std::function<bool()>& cancelled)
{
    const auto model = OcpModel::compile(problem, file, backend);
    return thisMachineProfile(model, calibrationForStudy(options, solver), progress, cancelled);
}

namespace {

ProfileValidation referenceValidation(SolverKind solver, const std::vector<TimedSolve>& solves)
{
    return validateCosts(solverInfo(solver).modelClock, 1.0, solves);
}

} // namespace

Calibration calibrateMachine(const Problem& problem, const std::string& file, const CalibrationOptions& options,
                             const std::string& name, OcpBackend backend, const std::function<void(int, int)>& progress)
{
    const auto model = OcpModel::compile(problem, file, backend);
    Calibration c;
    c.profile = calibrateThisMachine(model, options, name, progress, {}, &c.solves);
    c.reference = referenceValidation(options.solver, c.solves);
    return c;
}

Calibration calibrateFromTimes(const Problem& problem, const std::string& timesCsv, SolverKind solver, double coverage)
{
    Calibration c;
    c.solves = readTimesCsvFile(timesCsv);
    c.profile = profileFromSolves(c.solves, solver, modelHash(problem), coverage);
    c.profile.source = "times measured elsewhere, read from " + timesCsv;
    c.reference = referenceValidation(solver, c.solves);
    return c;
}

std::string solveTimesCsv(const std::vector<TimedSolve>& solves) { return timesToCsv(solves); }

} // namespace mpct
