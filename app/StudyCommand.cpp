// `mpctuner study FILE ...`: the paper's design procedure end to end, with progress, the
// admissible table, the exclusion statistics and the certificate.
// `mpctuner certify ...`: scenario counts for a certificate. `mpctuner worker`: internal.
#include "Commands.h"

#include "base/Files.h"
#include "solver/SolverRegistry.h"

#include "StudyReport.h"
#include "design/Study.h"
#include "exec/WorkerPool.h"
#ifdef MPCT_HAVE_MPI
#include "cluster/MpiCluster.h"
#endif
#include "session/Devices.h"
#include "session/Documents.h"
#include "session/StudyLaunch.h"
#include "session/StudySession.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <unistd.h>

namespace mpct::cli {

namespace {

std::atomic<bool> g_interrupted{false};
void onSigint(int) { g_interrupted = true; }

/// Progress on stderr: a bar on a terminal, plain lines otherwise.
class ConsoleObserver final : public StudyObserver {
public:
    ConsoleObserver() : m_tty(::isatty(2)), m_start(std::chrono::steady_clock::now()) {}

    void progress(const StudyProgress& p) override
    {
        const double el = elapsed();
        if (m_tty) {
            const int width = 30;
            const double frac = p.phase == 1 ? 0.0 : p.phase2Done;
            const int fill = static_cast<int>(frac * width);
            std::fprintf(stderr, "\r[%-*s] phase %d  batch %d/%d  %d evaluations  %d excluded  %.1f s   ", width,
                         std::string(static_cast<size_t>(fill), '#').c_str(), p.phase, p.batch + 1, m_batches,
                         p.evaluationsDone, p.excluded, el);
            std::fflush(stderr);
        } else if (el - m_lastLine >= 5.0) {
            m_lastLine = el;
            std::fprintf(stderr, "phase %d, batch %d/%d, %d evaluations, %d excluded, %.1f s\n", p.phase, p.batch + 1,
                         m_batches, p.evaluationsDone, p.excluded, el);
        }
    }

    void batchFinished(int batch, int excluded) override
    {
        if (!m_tty)
            std::fprintf(stderr, "batch %d/%d done: %d excluded so far (%.1f s)\n", batch + 1, m_batches, excluded,
                         elapsed());
    }

    void evaluated(const EvalRequest&, const BatchEvaluation& e) override { m_solverSeconds += e.solverSeconds; }

    bool cancelRequested() override { return g_interrupted.load(); }

    void finish()
    {
        if (m_tty)
            std::fprintf(stderr, "\n");
    }
    void setBatches(int n) { m_batches = n; }
    double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count(); }
    double solverSeconds() const { return m_solverSeconds; }

private:
    bool m_tty;
    std::chrono::steady_clock::time_point m_start;
    double m_lastLine = -1e9;
    int m_batches = 1;
    double m_solverSeconds = 0.0;
};

struct StudyArgs {
    std::string file;
    // Thread CPU time: unlike wall time it does not grow when workers share the machine
    // (README, "Parallel load and the clock").
    std::string clock; ///< empty: the model clock of --device, or of this machine's cached profile
    std::vector<std::string> devices;
    std::string hessian = "gauss-newton";
    StudyOptions o = recommendedStudyOptions();
    std::string solver = toString(o.eval.solverKind);
    std::string alphaSearch = toString(o.alphaSearch);
    std::string workOrder = toString(o.workOrder);
    std::string horizon = toString(o.eval.sim.horizon);
    std::string delay = toString(o.eval.sim.delay);
    std::string signals = o.eval.sim.scenarioSignals ? "on" : "off";
    bool paper = false;
    bool windowGiven = false; ///< --T given; else the problem's default (defaultWindow)
    int jobs = 1;
    std::string json;
    std::string project;
    bool nominal = false;
};

std::string selfExe()
{
    char buf[4096];
    const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
    return n > 0 ? std::string(buf, static_cast<size_t>(n)) : std::string("mpctuner");
}

} // namespace

#ifdef MPCT_HAVE_MPI
namespace {
/// The report's account of an MPI study: what the README's scaling model takes as inputs.
nlohmann::json mpiExecution(const MpiCluster& cluster)
{
    const MpiTraffic& t = cluster.traffic();
    const double n = std::max<double>(1.0, static_cast<double>(t.requests));
    nlohmann::json rounds = nlohmann::json::array();
    for (const auto& r : t.rounds)
        if (!r.empty())
            rounds.push_back(r);
    return {{"executor", "mpi"},
            {"ranks", cluster.size()},
            {"requests", t.requests},
            {"bytes_per_request", t.requestBytes / n},
            {"bytes_per_outcome", t.outcomeBytes / n},
            {"coordinator_seconds_per_request", t.coordinatorSeconds / n},
            {"rounds", rounds}};
}
} // namespace
#endif

int runSession(StudySession& session, int jobs, const std::string& json, ProjectStore* store, const Launch& launch)
{
    ConsoleObserver obs;
    obs.setBatches(session.options().nBatches);
    std::signal(SIGINT, onSigint);
    if (store)
        std::cerr << "recording study " << session.studyId() << " into " << store->path()
                  << (session.storedEvaluations() ? " (resuming: " + std::to_string(session.storedEvaluations()) +
                                                        " evaluations already stored)"
                                                  : std::string())
                  << "\n";
    StudyResult res;
    try {
        SessionOptions so;
        so.jobs = jobs;
        so.workerExe = selfExe();
#ifdef MPCT_HAVE_MPI
        if (launch.cluster) {
            MpiCluster* cluster = launch.cluster;
            so.remote = [cluster](const WorkerSetup& setup) { return cluster->executor(setup); };
            if (jobs > 1)
                std::cerr << "--jobs " << jobs << " is not used under MPI: each rank evaluates one request at a time\n";
            jobs = cluster->size() - 1;
            std::cerr << "evaluating on " << jobs << " MPI rank" << (jobs == 1 ? "" : "s")
                      << " (rank 0 coordinates and writes the project file)\n";
        }
#endif
        res = session.run(so, &obs);
    } catch (const std::exception& e) {
        obs.finish();
        std::cerr << "mpctuner: " << e.what() << "\n";
        if (store)
            std::cerr << "everything evaluated so far is in " << store->path() << "; continue with: mpctuner resume "
                      << store->path() << " --study " << session.studyId() << "\n";
        return 1;
    }
    obs.finish();
    StudyReport report{session.problem(), session.options(), res, obs.elapsed(), obs.solverSeconds(), jobs, "job", {}};
#ifdef MPCT_HAVE_MPI
    if (launch.cluster) {
        report.workers = "MPI evaluator rank";
        report.execution = mpiExecution(*launch.cluster);
    }
#endif
    report.print(std::cout);
    if (!json.empty()) {
        std::ofstream f(json);
        if (!f) {
            std::cerr << "mpctuner: cannot write " << json << "\n";
            return 1;
        }
        f << report.json() << "\n";
        std::cout << "results written to " << json << "\n";
    }
    if (res.cancelled) {
        std::cerr << "mpctuner: interrupted; the results above are partial";
        if (store)
            std::cerr << "; continue with: mpctuner resume " << store->path() << " --study " << session.studyId();
        std::cerr << "\n";
        return 130;
    }
    return 0;
}

void ConsoleLaunch::profileFound(const DeviceProfile& p, const std::string& path)
{
    std::cerr << "device: this machine's profile for the " << toString(p.solver) << " solver (calibrated " << p.date
              << (path.empty() ? std::string() : ", cached in " + path)
              << "); --device FILE for another device, --clock cpu to time the solves instead\n";
}

void ConsoleLaunch::calibrating(SolverKind k)
{
    std::cerr << "calibrating this machine for the " << toString(k)
              << " solver on this problem (once; mpctuner calibrate shows the details)...\n";
}

void ConsoleLaunch::calibrated(const CachedProfile& c, double seconds)
{
    std::cerr << "device: this machine's profile for the " << toString(c.profile.solver)
              << " solver (calibrated now in " << static_cast<int>(seconds + 0.5) << " s, "
              << (c.path.empty() ? std::string("not cached") : "cached in " + c.path)
              << "); --device FILE for another device, --clock cpu to time the solves instead\n";
}

namespace {

int runStudyCommand(StudyArgs& a, const Launch& launch)
{
    // Read once: the text validated is the text stored and hashed.
    const Document rr = readDocumentFile(a.file);
    if (!rr.problem) {
        std::cerr << rr.errorReport() << "\n";
        return 1;
    }
    const std::string& text = rr.text;
    std::unique_ptr<ProjectStore> store;
    std::unique_ptr<StudySession> session;
    SolverKind kind;
    try { // an option that is not one of its names is a usage error, as every other (status 2)
        kind = parseEnum<SolverKind>(a.solver);
    } catch (const std::exception& e) {
        std::cerr << "mpctuner study: " << e.what() << "\n";
        return 2;
    }
    try {
        a.o.eval.devices = readDeviceProfiles(a.devices);
        const std::string hash = modelHash(*rr.problem);
        for (size_t i = 0; i < a.devices.size(); ++i) {
            const DeviceProfile& d = a.o.eval.devices[i];
            if (d.solver != kind && !a.o.sampleSolver)
                throw std::invalid_argument(a.devices[i] + ": solver: the profile is the " + toString(d.solver) +
                                            " solver's, the study uses " + toString(kind) + " (--solver " +
                                            toString(d.solver) + ", or mpctuner calibrate --solver " + toString(kind) +
                                            ")");
            if (d.modelHash != hash)
                throw std::invalid_argument(
                    a.devices[i] + ": model_hash: the profile was calibrated for another model (" + d.modelHash + "; " +
                    a.file + " is " + hash + "): mpctuner calibrate " + a.file);
        }
    } catch (const std::exception& e) {
        std::cerr << "mpctuner study: " << e.what() << "\n";
        return 1;
    }
    try {
        a.o.eval.clock = a.clock.empty() ? ClockKind::Model : parseEnum<ClockKind>(a.clock);
        a.o.eval.solver.hessian = parseEnum<HessianMode>(a.hessian);
        a.o.alphaSearch = parseEnum<AlphaSearch>(a.alphaSearch);
        a.o.workOrder = parseEnum<WorkOrder>(a.workOrder);
        a.o.eval.sim.horizon = parseEnum<Horizon>(a.horizon);
        if (!a.windowGiven)
            a.o.eval.sim.T = defaultWindow(*rr.problem, a.o.bounds);
        a.o.eval.sim.delay = parseEnum<Delay>(a.delay);
        a.o.eval.sim.scenarioSignals = parseOnOff(a.signals, "--signals");
        checkStudyForProblem(*rr.problem, a.o);
        a.o.eval.solverKind = parseEnum<SolverKind>(a.solver);
        a.o.eval.sim.nominalModel = a.nominal;
        a.o.validate(); // before calibrating: a refused option costs nothing
        if (a.jobs < 1)
            throw std::invalid_argument("--jobs must be >= 1");
    } catch (const std::exception& e) {
        std::cerr << "mpctuner study: " << e.what() << "\n";
        return 2;
    }
    StudyLaunch request;
    request.text = text;
    request.file = a.file;
    request.options = a.o;
    // Neither a device nor a clock named: this machine's profile, so that the verdicts do not
    // move with the load or from run to run.
    request.thisMachine = a.devices.empty() && a.clock.empty();
    request.backend = launch.backend;
    try {
        ConsoleLaunch console;
        session = startStudy(request, console, [&]() -> ProjectStore* {
            if (!a.project.empty())
                store = ProjectStore::open(a.project, ProjectStore::Mode::Create);
            return store.get();
        });
    } catch (const CompileError& e) {
        std::cerr << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "mpctuner study: " << e.what() << "\n";
        return 1;
    }
    return runSession(*session, a.jobs, a.json, store.get(), launch);
}

} // namespace

bool parseOnOff(const std::string& value, const char* option)
{
    if (value == "on" || value == "off")
        return value == "on";
    throw std::invalid_argument(std::string(option) + " is on or off, not '" + value + "'");
}

void addDesignBoundOptions(CLI::App* cmd, DesignBounds& b)
{
    auto range = [&](const char* name, auto& lo, auto& hi, const char* what) {
        cmd->add_option(std::string("--") + name + "-min", lo, std::string("lower bound of ") + what)
            ->capture_default_str()
            ->group("Design bounds");
        cmd->add_option(std::string("--") + name + "-max", hi, std::string("upper bound of ") + what)
            ->capture_default_str()
            ->group("Design bounds");
    };
    range("kappa", b.kappaMin, b.kappaMax, "kappa");
    range("mu", b.muMin, b.muMax, "mu_d");
    range("n-pred", b.nPredMin, b.nPredMax, "N_pred");
    range("rho-f", b.rhoFMin, b.rhoFMax, "rho_f");
    range("rho-cstr", b.rhoCstrMin, b.rhoCstrMax, "rho_cstr");
    range("max-iter", b.maxIterMin, b.maxIterMax, "max_iter");
    cmd->add_option("--n-ctr-min", b.nCtrMin, "minimum number of control instants")
        ->capture_default_str()
        ->group("Design bounds");
    cmd->add_option("--sigma-max", b.sigmaMax, "largest shape exponent")->capture_default_str()->group("Design bounds");
    cmd->add_flag("--log-penalties", b.logPenalties, "interpolate rho_f and rho_cstr on a log scale");
}

void addStudyCommand(CLI::App& app, int& exitCode, const Launch& launch)
{
    auto a = std::make_shared<StudyArgs>();
    auto* cmd = app.add_subcommand("study", "Run the design study (paper Sec. III) on a problem");
    StudyOptions& o = a->o;
    cmd->add_option("FILE", a->file, "problem document (.toml)")->required();
    cmd->add_option("--trials", o.nTrials, "N_trials: sigma candidates")->capture_default_str();
    cmd->add_option("--batches", o.nBatches, "nb: scenario batches (A0 included)")->capture_default_str();
    cmd->add_option("--batch-size", o.batchSize, "nsb: scenarios per batch")->capture_default_str();
    cmd->add_option("--dev-acc", o.eval.sim.devAcc, "target device speed-up over this machine")->capture_default_str();
    cmd->add_option("--gamma", o.eval.sim.gamma, "contraction rate")->capture_default_str();
    cmd->add_option("--c-max", o.eval.sim.cMax, "allowed constraint violation")->capture_default_str();
    cmd->add_option("--T", o.eval.sim.T,
                    "the contraction window (long run), the scenario duration (--horizon window), in the document's "
                    "time_unit (default: 25 tau of the problem, at least 2.5 updating periods of the slowest setting: "
                    "0.5 s on PVTOL)");
    cmd->add_option("--horizon", a->horizon,
                    "long-run (every closed loop runs until it settles, by the problem's [settle] T_max, with "
                    "contraction on every window T until then) | window (the paper's: one window T)")
        ->capture_default_str();
    cmd->add_option("--delay", a->delay,
                    "when a solve's control applies: update (at the next updating instant, the controller predicting "
                    "the state there from the control it committed: the real-time scheme) | update-uncompensated (at "
                    "the next instant, optimised from the state measured now) | none (at once, as if the solve took "
                    "no time: the paper's)")
        ->capture_default_str();
    cmd->add_option("--signals", a->signals,
                    "on (every closed loop meets the document's measurement noise, disturbance signals and "
                    "set-point steps, drawn per scenario) | off (the exact state, nominal disturbances, constant "
                    "set-points: the paper's)")
        ->capture_default_str();
    cmd->add_option("--eps", o.eps, "alpha precision of the dichotomy")->capture_default_str();
    cmd->add_option("--seed", o.seed, "seed of the sigma sampling")->capture_default_str();
    cmd->add_option("--scenario-seed", o.scenarioSeed, "seed of the scenario batches")->capture_default_str();
    cmd->add_option("--clock", a->clock,
                    "wall | cpu | model (the reference costs); default: the --device profile, or this machine's, "
                    "calibrated on first use and cached");
    cmd->add_option("--device", a->devices,
                    "device profile (mpctuner calibrate): the model clock with its costs and margin; one per solver");
    cmd->add_option("--hessian", a->hessian,
                    "gauss-newton | exact (both solvers) | limited-memory (Ipopt only; refused with the fast solver)")
        ->capture_default_str();
    cmd->add_option("--solver", a->solver,
                    solverChoices() + " (ipopt as in the paper; fast: dense projected Newton, thread-safe)")
        ->capture_default_str();
    cmd->add_flag(
        "--paper", a->paper,
        "the paper's configuration (Sec. V): --solver ipopt --alpha-search realtime --horizon window --delay none "
        "--signals off (options given win)");
    cmd->add_option("--jobs", a->jobs, "worker processes (ipopt) or threads (fast)")->capture_default_str();
    cmd->add_flag("--sample-solver", o.sampleSolver,
                  "draw each candidate's solver (ipopt or fast) as a design component");
    cmd->add_option("--alpha-search", a->alphaSearch,
                    "phase 1 looks for the largest alpha that is: realtime (real-time feasible, as in the paper) | "
                    "admissible (passes every condition on A0) | front (every setting of the real-time interval's eps "
                    "grid that passes A0 and no other of its sigma beats in cost and load; the answer is the certified "
                    "cost / load front)")
        ->capture_default_str();
    cmd->add_option("--work-order", a->workOrder,
                    "phase 2 runs: batches (every survivor on batch 1, then on batch 2, ..., as in the paper) | "
                    "learned (waves of " +
                        std::to_string(kLearnedWave) +
                        " settings or one per worker, the likeliest to fail first, each wave running first the batches "
                        "that excluded "
                        "the most settings so far: the same certified set, less work on the settings that fail)")
        ->capture_default_str();
    cmd->add_flag("--nominal-model", a->nominal, "controllers use nominal p, plants the scenario's p");
    addDesignBoundOptions(cmd, o.bounds);
    cmd->add_option("--delta", o.delta, "confidence parameter of the stated certificate")->capture_default_str();
    cmd->add_option("--json", a->json, "write the full results as JSON");
    cmd->add_option("--project", a->project, "record the study into this project file (.mpcproj), created if missing");
    cmd->callback([a, cmd, &exitCode, &launch] {
        a->windowGiven = cmd->count("--T") > 0;
        if (a->paper) {
            const StudyOptions p = paperStudyOptions();
            if (cmd->count("--solver") == 0)
                a->solver = toString(p.eval.solverKind);
            if (cmd->count("--alpha-search") == 0)
                a->alphaSearch = toString(p.alphaSearch);
            if (cmd->count("--horizon") == 0)
                a->horizon = toString(p.eval.sim.horizon);
            if (cmd->count("--delay") == 0)
                a->delay = toString(p.eval.sim.delay);
            if (cmd->count("--signals") == 0)
                a->signals = p.eval.sim.scenarioSignals ? "on" : "off";
        }
        exitCode = runStudyCommand(*a, launch);
    });
}

void addCertifyCommand(CLI::App& app, int& exitCode)
{
    struct Args {
        int trials = 100;
        double eta = 0.05, delta = 1e-3;
        int failures = 1;
        bool exact = false, paper = false;
        long scenarios = 0;
    };
    auto a = std::make_shared<Args>();
    auto* cmd = app.add_subcommand("certify", "Scenarios needed to certify a design (paper Table I)");
    cmd->add_option("--trials", a->trials, "N_trials: candidates compared")->capture_default_str();
    cmd->add_option("--eta", a->eta, "failure probability to certify")->capture_default_str();
    cmd->add_option("--delta", a->delta, "1 - confidence")->capture_default_str();
    cmd->add_option("--failures", a->failures, "r: admitted failures among the scenarios")->capture_default_str();
    auto* ex = cmd->add_flag("--exact", a->exact, "exact binomial condition (smaller N)");
    cmd->add_flag("--paper", a->paper, "K rounded down to three decimals, as the paper's Table I")->excludes(ex);
    cmd->add_option("--scenarios", a->scenarios, "instead: the eta that this many scenarios certify");
    cmd->callback([a, &exitCode] {
        const CertificationBound b = a->exact   ? CertificationBound::Exact
                                     : a->paper ? CertificationBound::Paper
                                                : CertificationBound::Conservative;
        try {
            if (a->scenarios > 0) {
                const double eta = certifiedEta(a->scenarios, a->trials, a->delta, a->failures, b);
                std::cout << "with " << a->scenarios << " scenarios, " << a->trials
                          << " candidates and <= " << a->failures << " failure" << (a->failures == 1 ? "" : "s")
                          << ": with confidence " << 1 - a->delta << ", failure probability <= " << eta << " ("
                          << toString(b) << ")\n";
            } else {
                const long n = scenariosNeeded(a->trials, a->eta, a->delta, a->failures, b);
                std::cout << n << "\n";
                std::cerr << "scenarios needed for eta = " << a->eta << ", delta = " << a->delta
                          << ", N_trials = " << a->trials << ", r = " << a->failures << " (" << toString(b)
                          << " bound)\n";
            }
            exitCode = 0;
        } catch (const std::exception& e) {
            std::cerr << "mpctuner certify: " << e.what() << "\n";
            exitCode = 2;
        }
    });
}

void addWorkerCommand(CLI::App& app, int& exitCode)
{
    auto* cmd = app.add_subcommand("worker", "internal: evaluate requests from stdin (used by --jobs)");
    cmd->group(""); // hidden
    cmd->callback([&exitCode] { exitCode = runWorker(stdin, stdout); });
}

} // namespace mpct::cli
