#pragma once
/// \file Calibration.h
/// Device profiles from measurements (method.md §8). A calibration runs closed loops of settings
/// drawn across the study's search space exactly as a study does, times every solve with the
/// thread's CPU clock, fits the model clock's costs to the (work, time) pairs, and keeps closed
/// loops out of the fit to choose and check the margin. The same fit takes times measured on a
/// target (TimesCsv.h).

#include "design/DesignSpace.h"
#include "sim/ClosedLoop.h"
#include "solver/DeviceProfile.h"

#include <functional>
#include <memory>
#include <vector>

namespace mpct {

class OcpModel;

/// One measured solve: what it did, how long it took, and which closed loop it belongs to (the
/// margin is about each closed loop's worst solve, so samples are split by closed loop).
struct TimedSolve {
    int loop = 0;
    SolveWork work;
    double seconds = 0.0;
    bool operator==(const TimedSolve&) const = default;
};

struct CalibrationOptions {
    SolverKind solver = SolverKind::Fast;
    DesignBounds bounds; ///< where the settings are drawn: the study's search space
    int settings = 200;  ///< settings drawn (sigma, alpha) -> pi(alpha) as in phase 1
    int scenariosPerSetting = 2;
    double T = 0.5;      ///< in the document's time unit, as the study's scenarios
    int maxUpdates = 40; ///< a closed loop is cut after this many solves (Ipopt's cost)
    SimOptions sim;      ///< dev_acc and the rest: only the plant and controller matter here
    SolverOptions solverOptions;
    std::uint64_t seed = 1;
    /// Margin: this share of the margin set's closed loops has its worst solve covered.
    double coverage = 0.99;
};

/// Settings a calibration draws by default: 200 for the fast solver, 120 for Ipopt (whose
/// solves cost a hundred times more), so that either takes well under a minute on PVTOL.
int defaultCalibrationSettings(SolverKind solver);

/// Thrown by a calibration that `cancelled` stopped (nothing is fitted or cached).
struct CalibrationCancelled {};

/// Measures this machine: the solves of options.settings x options.scenariosPerSetting closed
/// loops, in closed-loop order. `progress(done, total)` after each closed loop; `cancelled`, if
/// given, is polled there too (CalibrationCancelled when it says so).
std::vector<TimedSolve> measureSolves(std::shared_ptr<const OcpModel> model, const CalibrationOptions& options,
                                      const std::function<void(int, int)>& progress = {},
                                      const std::function<bool()>& cancelled = {});

/// The costs that minimise the Huber loss of the relative prediction error, all costs >= 0
/// (non-negative least squares, reweighted). Throws std::invalid_argument with fewer solves than
/// costs or no positive time.
ModelClock::Costs fitCosts(const std::vector<TimedSolve>& solves);

/// The profile from measured solves: closed loops split by index into a fit set (half), a margin
/// set and a validation set (a quarter each); costs fitted on the first, the margin chosen on the
/// second (the `coverage` quantile of measured / predicted worst solve, at least 1), the errors
/// and the coverage reported on the third. Name, processor, date and source are the caller's.
DeviceProfile profileFromSolves(const std::vector<TimedSolve>& solves, SolverKind solver, const std::string& modelHash,
                                double coverage = 0.99);

/// This machine's profile: measureSolves then profileFromSolves, with the processor
/// (machineDescription), the date and the source ("measured on this machine (thread CPU time),
/// N solves") filled in, and `name`. What `mpctuner calibrate` writes and the cache keeps. The
/// measured solves go to `solves` if given.
DeviceProfile calibrateThisMachine(std::shared_ptr<const OcpModel> model, const CalibrationOptions& options,
                                   const std::string& name, const std::function<void(int, int)>& progress = {},
                                   const std::function<bool()>& cancelled = {},
                                   std::vector<TimedSolve>* solves = nullptr);

/// Prediction errors and worst-solve ratios of `costs` x `margin` on `solves`.
ProfileValidation validateCosts(const ModelClock::Costs& costs, double margin, const std::vector<TimedSolve>& solves);

} // namespace mpct
