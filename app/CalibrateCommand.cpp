// `mpctuner calibrate FILE ...`: a device profile for this machine (or, with --from-times, for a
// target whose solve times were measured there), and how well it predicts held-out closed loops.
#include "Commands.h"

#include "base/Machine.h"
#include "design/StudyOptions.h"
#include "session/Devices.h"
#include "session/Documents.h"
#include "solver/SolverRegistry.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <unistd.h>

namespace mpct::cli {

namespace {

struct CalibrateArgs {
    std::string file;
    bool windowGiven = false; ///< --T given; else the problem's default
    OcpBackend backend = OcpBackend::Native;
    std::string solver = "fast";
    std::string out;
    std::string name;
    std::string processor;
    std::string fromTimes;
    std::string timesOut;
    int settings = 0; ///< 0: 200 for the fast solver, 120 for Ipopt
    CalibrationOptions o;
};

std::string percent(double v)
{
    char b[32];
    std::snprintf(b, sizeof b, "%.1f %%", 100.0 * v);
    return b;
}

void printValidation(std::ostream& os, const ProfileValidation& v, double margin)
{
    char b[512];
    std::snprintf(b, sizeof b,
                  "  per solve:                 median error %s, p95 %s (%d solves)\n"
                  "  worst solve of a loop:     median error %s, p95 %s (%d closed loops)\n"
                  "  measured/predicted worst:  median %.3f, p95 %.3f, p99 %.3f, max %.3f\n"
                  "  with margin %.3f:           the modelled worst solve is an upper bound in %s of the closed "
                  "loops\n",
                  percent(v.solveMedianError).c_str(), percent(v.solveP95Error).c_str(), v.solves,
                  percent(v.worstMedianError).c_str(), percent(v.worstP95Error).c_str(), v.closedLoops,
                  v.worstRatioMedian, v.worstRatioP95, v.worstRatioP99, v.worstRatioMax, margin,
                  percent(v.coverage).c_str());
    os << b;
}

int runCalibrate(CalibrateArgs& a)
{
    Document rr = readDocumentFile(a.file);
    if (!rr.problem) {
        std::cerr << rr.errorReport() << "\n";
        return 1;
    }
    try {
        a.o.solver = parseEnum<SolverKind>(a.solver);
        a.o.settings = a.settings ? a.settings : defaultCalibrationSettings(a.o.solver);
        a.o.bounds.validate();
        if (a.o.settings < 2 || a.o.settings > 10000 || a.o.scenariosPerSetting < 1 || a.o.scenariosPerSetting > 1000 ||
            a.o.maxUpdates < 1 || a.o.maxUpdates > 100000)
            throw std::invalid_argument("--settings in [2, 10000], --scenarios in [1, 1000], --max-updates in [1, "
                                        "100000]");
        if (!a.windowGiven)
            a.o.T = defaultWindow(*rr.problem, a.o.bounds);
        if (!(a.o.T > 0 && a.o.T <= 1e4))
            throw std::invalid_argument("--T must be in (0, 1e4]" + rr.problem->unitSuffix());
    } catch (const std::exception& e) {
        std::cerr << "mpctuner calibrate: " << e.what() << "\n";
        return 2;
    }
    const std::string kind = toString(a.o.solver);
    if (a.out.empty()) {
        std::string stem = a.file.substr(a.file.find_last_of('/') + 1);
        stem = stem.substr(0, stem.rfind('.'));
        a.out = stem + "." + kind + ".device.toml";
    }

    Calibration cal;
    DeviceProfile& d = cal.profile;
    try {
        if (!a.fromTimes.empty()) {
            cal = calibrateFromTimes(*rr.problem, a.fromTimes, a.o.solver, a.o.coverage);
            d.name = a.name.empty() ? "target" : a.name;
            d.processor = a.processor.empty() ? "(not stated)" : a.processor;
        } else {
            std::cerr << "calibrating the " << kind << " solver on " << rr.problem->name << ": " << a.o.settings
                      << " settings drawn across the search space x " << a.o.scenariosPerSetting << " scenarios, up to "
                      << a.o.maxUpdates << " solves each, thread CPU time\n";
            const bool tty = ::isatty(2);
            const auto t0 = std::chrono::steady_clock::now();
            auto progress = [&](int done, int all) {
                if (!tty && done != all)
                    return;
                const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                const int width = 30, fill = width * done / all;
                std::fprintf(stderr, "\r[%-*s] %d/%d closed loops  %.1f s   %s", width,
                             std::string(static_cast<size_t>(fill), '#').c_str(), done, all, s,
                             done == all ? "\n" : "");
                std::fflush(stderr);
            };
            char host[256] = "this machine";
            ::gethostname(host, sizeof host - 1);
            cal = calibrateMachine(*rr.problem, a.file, a.o, a.name.empty() ? std::string(host) : a.name, a.backend,
                                   progress);
            if (!a.processor.empty())
                d.processor = a.processor;
        }
        d.date = utcTimestamp();
        d.validate();
    } catch (const CompileError& e) {
        std::cerr << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "mpctuner calibrate: " << e.what() << "\n";
        return 1;
    }

    std::cout << "device profile '" << d.name << "' for the " << kind << " solver on " << rr.problem->name << " (model "
              << d.modelHash << ")\n";
    std::cout << "checked on closed loops kept out of the fit and of the choice of the margin:\n";
    printValidation(std::cout, d.validation, d.margin);
    std::cout << "the reference costs (the model clock without a profile), on all " << cal.solves.size()
              << " solves:\n";
    printValidation(std::cout, cal.reference, 1.0);
    std::cout << "costs [s]:";
    const auto c = d.costs.asArray();
    for (int i = 0; i < ModelClock::kTerms; ++i)
        std::cout << (i % 4 == 0 ? "\n  " : "  ") << ModelClock::kTermNames[i] << " " << c[static_cast<size_t>(i)];
    std::cout << "\n";
    try {
        writeDeviceProfile(a.out, d);
        if (!a.timesOut.empty()) {
            std::ofstream f(a.timesOut, std::ios::binary | std::ios::trunc);
            f << solveTimesCsv(cal.solves);
            if (!f.flush())
                throw std::runtime_error("cannot write " + a.timesOut);
            std::cout << "solve times written to " << a.timesOut << "\n";
        }
    } catch (const std::exception& e) {
        std::cerr << "mpctuner calibrate: " << e.what() << "\n";
        return 1;
    }
    std::cout << "profile written to " << a.out << " (use it with: mpctuner study " << a.file << " --solver " << kind
              << " --device " << a.out << ")\n";
    return 0;
}

} // namespace

void addCalibrateCommand(CLI::App& app, int& exitCode, const Launch& launch)
{
    auto a = std::make_shared<CalibrateArgs>();
    a->backend = launch.backend;
    auto* cmd = app.add_subcommand(
        "calibrate", "Measure this machine (or read a target's solve times) and fit a device profile for --device");
    cmd->add_option("FILE", a->file, "problem document (.toml)")->required();
    cmd->add_option("--solver", a->solver, solverChoices())->capture_default_str();
    cmd->add_option("--out", a->out, "the profile to write (default: <problem>.<solver>.device.toml)");
    cmd->add_option("--name", a->name, "the device's name (default: this host's)");
    cmd->add_option("--processor", a->processor, "the device's processor (default: this machine's)");
    cmd->add_option("--from-times", a->fromTimes,
                    "fit to solve times measured elsewhere: CSV with loop, the work counters and seconds");
    cmd->add_option("--times-out", a->timesOut, "also write the measured solves in the --from-times format");
    cmd->add_option("--settings", a->settings, "settings drawn across the search space (default: fast 200, ipopt 120)");
    cmd->add_option("--scenarios", a->o.scenariosPerSetting, "closed loops per setting")->capture_default_str();
    cmd->add_option("--max-updates", a->o.maxUpdates, "solves per closed loop at most")->capture_default_str();
    cmd->add_option("--T", a->o.T,
                    "scenario duration, in the document's time_unit, as the study's (default: the problem's window, 25 "
                    "tau)");
    cmd->add_option("--seed", a->o.seed, "seed of the settings and scenarios")->capture_default_str();
    addDesignBoundOptions(cmd, a->o.bounds);
    cmd->callback([a, cmd, &exitCode] {
        a->windowGiven = cmd->count("--T") > 0;
        exitCode = runCalibrate(*a);
    });
}

} // namespace mpct::cli
