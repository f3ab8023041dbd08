#pragma once
/// \file ProfileCache.h
/// The default device: this machine, calibrated once per model and solver and kept beside the
/// native libraries (base/Machine.h, cacheDirectory), so that a study without --device still
/// gives verdicts that do not change with the machine's load or from one run to the next.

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

/// The cache file of this machine's profile for a model and solver: the processor's signature
/// is part of the name, so a cache copied to another machine is not used there.
std::string cachedProfilePath(const std::string& modelHash, SolverKind solver);

/// The cached profile of this machine for a model and solver, if there is one that reads and
/// fits (no model needs compiling to ask).
std::optional<DeviceProfile> readCachedProfile(const std::string& modelHash, SolverKind solver);

/// This machine's profile for `model` and `options.solver`: the cached one when it reads and fits,
/// otherwise calibrated now with `options` and cached (a cache that cannot be written is not an
/// error: the profile is still returned).
CachedProfile thisMachineProfile(std::shared_ptr<const OcpModel> model, const CalibrationOptions& options,
                                 const std::function<void(int, int)>& progress = {});

} // namespace mpct
