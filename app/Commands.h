#pragma once
/// \file Commands.h
/// The sub-commands of `mpctuner`. Each adds itself to the CLI11 app and returns the code the
/// process exits with through `exitCode`.

#include "ocp/OcpBackend.h"
#include "session/StudyLaunch.h"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace mpct {
struct DesignBounds;
struct DeviceProfile;
struct Problem;
struct StudyOptions;
class MpiCluster;
class ProjectStore;
class StudySession;
} // namespace mpct

namespace mpct::cli {

/// How this process was started: on its own, or as rank 0 of an MPI job (main.cpp).
struct Launch {
    /// Set when MPI is built in and the job has two ranks or more: studies evaluate on its other
    /// ranks, and --jobs is not used.
    MpiCluster* cluster = nullptr;
    /// How the OCP sweeps run (app/Environment.h reads it from MPCT_NATIVE).
    OcpBackend backend = OcpBackend::Native;
};

void addCheckCommand(CLI::App& app, int& exitCode, const Launch& launch);
void addSimulateCommand(CLI::App& app, int& exitCode, const Launch& launch);
void addStudyCommand(CLI::App& app, int& exitCode, const Launch& launch);
void addCertifyCommand(CLI::App& app, int& exitCode);
void addWorkerCommand(CLI::App& app, int& exitCode);
void addProjectCommands(CLI::App& app, int& exitCode, const Launch& launch); ///< resume, list, export, recertify
void addCalibrateCommand(CLI::App& app, int& exitCode, const Launch& launch);

/// "on" or "off" of an option such as --signals; throws std::invalid_argument naming `option`.
bool parseOnOff(const std::string& value, const char* option);

/// --kappa-min ... --sigma-max, --log-penalties: the search space (study, calibrate).
void addDesignBoundOptions(CLI::App* cmd, DesignBounds& bounds);

/// The device policy's account on standard error, one line per solver (study, recertify).
class ConsoleLaunch final : public LaunchObserver {
public:
    void profileFound(const DeviceProfile& p, const std::string& path) override;
    void calibrating(SolverKind k) override;
    void calibrated(const CachedProfile& c, double seconds) override;
};

/// Runs a created or resumed session with console progress and prints its report; with
/// `launch.cluster`, on the MPI job's evaluator ranks.
int runSession(StudySession& session, int jobs, const std::string& json, ProjectStore* store, const Launch& launch);

} // namespace mpct::cli
