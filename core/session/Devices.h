#pragma once
/// \file Devices.h
/// Device profiles as the clients use them: read from files; this machine's, calibrated in this
/// session, cached, or calibrated now for a study; and `mpctuner calibrate`'s fit, on this
/// machine or on solve times measured on a target. Calibrating compiles the model and runs
/// closed loops: a client calls it from its job thread.

#include "device/Calibration.h"
#include "device/ProfileCache.h"
#include "ocp/OcpBackend.h"
#include "problem/Problem.h"
#include "solver/DeviceProfile.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace mpct {

/// The profile at `path`; ProfileError naming the file, line, column and field.
DeviceProfile readDeviceProfile(const std::string& path);
std::vector<DeviceProfile> readDeviceProfiles(const std::vector<std::string>& paths);
/// Written whole or not at all. Throws std::runtime_error.
void writeDeviceProfile(const std::string& path, const DeviceProfile& profile);

/// This machine's profile for `problem` and `solver`: one of `known` (made earlier in this
/// session), else the cached one, else none (nothing is compiled or run).
std::optional<DeviceProfile> machineProfile(const Problem& problem, SolverKind solver,
                                            const std::vector<DeviceProfile>& known = {});

/// This machine's profile for `solver`, as a study with `options` calibrates it when it has none
/// (calibrationForStudy), cached. Throws CompileError, CalibrationCancelled.
CachedProfile calibrateForStudy(const Problem& problem, const std::string& file, const StudyOptions& options,
                                SolverKind solver, OcpBackend backend,
                                const std::function<void(int, int)>& progress = {},
                                const std::function<bool()>& cancelled = {});

/// A fitted profile with the solves it was fitted to and how the reference costs (the model
/// clock without a profile) predict those solves.
struct Calibration {
    DeviceProfile profile;
    std::vector<TimedSolve> solves;
    ProfileValidation reference;
};

/// This machine measured with `options` and fitted; `name` names the device. Throws CompileError.
Calibration calibrateMachine(const Problem& problem, const std::string& file, const CalibrationOptions& options,
                             const std::string& name, OcpBackend backend,
                             const std::function<void(int, int)>& progress = {});
/// Fitted to the solve times of `timesCsv` (measured on a target: TimesCsv.h). Throws.
Calibration calibrateFromTimes(const Problem& problem, const std::string& timesCsv, SolverKind solver, double coverage);
/// The solves in the format calibrateFromTimes reads.
std::string solveTimesCsv(const std::vector<TimedSolve>& solves);

} // namespace mpct
