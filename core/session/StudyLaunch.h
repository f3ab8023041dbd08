#pragma once
/// \file StudyLaunch.h
/// Starting a study, the command line's and the workbench's one call: the device policy (the
/// profiles the user gave, or this machine's: cached beside the native libraries, calibrated
/// first where there is none), then the session. The callers parse what the user gave, call
/// startStudy, and render what it tells them.

#include "device/ProfileCache.h"
#include "session/StudySession.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace mpct {

struct StudyLaunch {
    std::string text; ///< the problem document as read: the text validated is the text stored
    std::string file; ///< where it was read from, for messages
    StudyOptions options;
    /// Neither a device profile nor a clock chosen: the study runs with this machine's profile of
    /// each of its solvers, on the model clock, so that its verdicts do not move with the load.
    bool thisMachine = false;
    /// Profiles of this machine the caller already holds (calibrated earlier in its session but
    /// not cached), used before the cache.
    std::vector<DeviceProfile> known;
    OcpBackend backend = OcpBackend::Native;
};

/// What the device policy does, told as it happens, on the thread that starts the study.
class LaunchObserver {
public:
    virtual ~LaunchObserver() = default;
    /// This machine's profile, read from the cache at `path` (empty: one the caller held).
    virtual void profileFound(const DeviceProfile&, const std::string& /*path*/) {}
    /// Calibrating this machine for `solver` now, as `mpctuner calibrate` would.
    virtual void calibrating(SolverKind) {}
    virtual void calibrationProgress(int /*done*/, int /*total*/) {}
    /// Calibrated in `seconds`; `made.path` is empty when the profile could not be cached.
    virtual void calibrated(const CachedProfile& /*made*/, double /*seconds*/) {}
    /// Polled between calibration runs: true stops it (CalibrationCancelled).
    virtual bool cancelled() { return false; }
};

/// This machine's profile of each solver `launch.options` uses, for its problem: one the caller
/// holds, else the cached one, else calibrated now and cached. The model is compiled only when
/// one must be calibrated.
std::vector<DeviceProfile> thisMachineProfiles(const Problem& problem, const StudyLaunch& launch,
                                               LaunchObserver& observer);

/// Opens the project a study is recorded into once nothing can refuse the study any more (null:
/// not recorded), so that a refused or cancelled start creates no file.
using StoreOpener = std::function<ProjectStore*()>;

/// The study `launch` asks for: with launch.thisMachine the options' devices become this
/// machine's profiles (thisMachineProfiles) and the clock the model clock; then
/// StudySession::create in the store `openStore` gives. Throws CompileError for a problem that
/// does not compile, CalibrationCancelled, and std::invalid_argument for options the problem or
/// the profiles refuse.
std::unique_ptr<StudySession> startStudy(const StudyLaunch& launch, LaunchObserver& observer,
                                         const StoreOpener& openStore = {});

/// Re-certifying one setting of a finished study with another solver (StudySession::recertify),
/// the command line's and the workbench's one call.
struct RecertifyLaunch {
    long studyId = 0;   ///< <= 0: the project's latest
    int candidate = -1; ///< < 0: the best admissible
    SolverKind solver = SolverKind::Fast;
    /// Profiles the user gave; they replace the study's for their solvers.
    std::vector<DeviceProfile> devices;
    /// Profiles of this machine the caller already holds (as StudyLaunch::known).
    std::vector<DeviceProfile> known;
    OcpBackend backend = OcpBackend::Native;
};

/// The re-certification `launch` asks for, in `store`, with one device policy: the profiles given;
/// else, when the study modelled its device and has no profile for the solver, this machine's
/// (held, cached, or calibrated now: `observer` is told, as for a study); else the study's clock.
/// Throws StoreError naming what is missing (the study, a finished study, the candidate),
/// CalibrationCancelled.
std::unique_ptr<StudySession> startRecertification(ProjectStore& store, const RecertifyLaunch& launch,
                                                   LaunchObserver& observer);

} // namespace mpct
