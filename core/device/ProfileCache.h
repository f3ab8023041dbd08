#pragma once
/// \file ProfileCache.h
/// The default device: this machine, calibrated once per model and solver and kept beside the
/// native libraries (base/Machine.h, cacheDirectory), so that a study without --device still
/// gives verdicts that do not change with the machine's load or from one run to the next.

#include "design/Study.h"
#include "device/Calibration.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace mpct {

struct CachedProfile {
    DeviceProfile profile;
    std::string path;        ///< where it is kept
    bool calibrated = false; ///< made now (else read from the cache)
};

/// The calibration behind the default profile of a study with options `o`, for `solver`: the
/// default number of settings, drawn from the study's search space, with its T, conditions and
/// solver options (the command line and the workbench calibrate alike).
CalibrationOptions calibrationForStudy(const StudyOptions& o, SolverKind solver);

/// The cache file of this machine's profile for a model and solver: the processor's signature
/// (and, for the fast solver, its source text) is part of the name, so a cache copied to another
/// machine, or made by a build with another fast solver, is not used.
std::string cachedProfilePath(const std::string& modelHash, SolverKind solver);

/// The cached profile of this machine for a model and solver, if there is one that reads and
/// fits (no model needs compiling to ask).
std::optional<DeviceProfile> readCachedProfile(const std::string& modelHash, SolverKind solver);

/// This machine's profile for `model` and `options.solver`: the cached one when it reads and fits,
/// otherwise calibrated now with `options` and cached (a cache that cannot be written is not an
/// error: the profile is still returned). Throws CalibrationCancelled when `cancelled` says so.
CachedProfile thisMachineProfile(std::shared_ptr<const OcpModel> model, const CalibrationOptions& options,
                                 const std::function<void(int, int)>& progress = {},
                                 const std::function<bool()>& cancelled = {});

} // namespace mpct
