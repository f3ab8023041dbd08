// `mpctuner simulate FILE --setting ...`: one NMPC setting in closed loop on one scenario.
#include "Commands.h"

#include "base/Escape.h"
#include "base/Files.h"

#include "design/Evaluation.h"
#include "design/StudyOptions.h"
#include "session/Devices.h"
#include "session/Documents.h"
#include "session/Exports.h"
#include "session/Simulation.h"
#include "sim/ClosedLoop.h"
#include "solver/SolverRegistry.h"
#include "store/ProjectStore.h"
#include "store/StudyRecord.h"

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include <optional>
#include <set>
#include <sstream>

namespace mpct::cli {

namespace {

struct SimulateArgs {
    std::string file;
    OcpBackend backend = OcpBackend::Native;
    std::string setting = "kappa=2,mu_d=0.5,N_pred=10,n_ctr=4,rho_f=10,rho_cstr=1e6,max_iter=10";
    std::uint64_t scenarioSeed = 1;
    std::vector<double> x0, p, q;
    double T = 0.0, devAcc = 1.0, gamma = 0.98, cMax = 0.1; ///< T: given with --T only
    std::string horizon = toString(recommendedStudyOptions().eval.sim.horizon);
    std::string delay = toString(recommendedStudyOptions().eval.sim.delay);
    std::string signals = recommendedStudyOptions().eval.sim.scenarioSignals ? "on" : "off";
    double duration = 0.0; ///< s, 0: what the verdicts cover
    bool perUpdate = false;
    std::string clock; ///< empty: cpu, or model with --device
    std::string device;
    std::string hessian = "gauss-newton";
    std::string solver = toString(recommendedStudyOptions().eval.solverKind);
    bool nominal = false;
    std::string out;
    std::string signalsOut; ///< the signals the loop met, for the exported replay's --signals
    std::string from;       ///< a project file or an exported setting (JSON)
    long study = 0;
    int candidate = -1;
    int batch = -1, scenario = -1; ///< with --from PROJECT: a scenario the study ran
    std::set<std::string> given;   ///< the options given on the command line
};

/// What `--from` supplies: the setting and everything the study ran it with.
struct FromSetting {
    std::optional<Problem> problem; ///< a project's stored problem (the document is then optional)
    std::string file;
    DesignVector pi;
    SolverKind solver = SolverKind::Ipopt;
    SolverOptions solverOptions;
    SimOptions sim;
    EvalOptions eval; ///< clock and device profiles
    std::string problemHash;
    std::string note;                           ///< said before the run
    std::vector<std::vector<Scenario>> batches; ///< a project study's scenarios
};

std::string slurp(const std::string& path)
{
    return readRegularFile(path, kMaxDocumentBytes, "a problem document or an exported setting is at most 16 MiB");
}

/// The setting of candidate `candidate` (< 0: the best admissible) of a project's study, or of an
/// exported setting. Throws with a message naming the file.
FromSetting readFrom(const SimulateArgs& a)
{
    FromSetting f;
    // A project is told by its first bytes (SQLite's header): it is not read whole to find out,
    // and nothing but a regular file is opened (a FIFO would block).
    if (const std::string why = notRegularFile(a.from); !why.empty())
        throw std::runtime_error(a.from + ": " + why);
    char head[16] = {};
    std::ifstream(a.from, std::ios::binary).read(head, sizeof head);
    if (std::string(head, sizeof head).rfind("SQLite format 3", 0) == 0) {
        const auto store = ProjectStore::open(a.from, ProjectStore::Mode::ReadOnly);
        const auto studies = store->studies();
        if (studies.empty())
            throw StoreError(a.from + ": holds no study");
        const long sid = a.study > 0 ? a.study : studies.back().id;
        const StudyRecord record = loadStudy(*store, sid);
        const Candidate& c = chooseCandidate(record, sid, a.candidate);
        f.problem = record.problem;
        f.file = a.from;
        f.pi = c.pi;
        f.solver = c.solver;
        f.solverOptions = record.study.options.eval.solver;
        f.sim = record.study.options.eval.sim;
        f.eval = record.study.options.eval;
        f.problemHash = record.stored.hash;
        f.batches = record.batches;
        f.note = "from " + a.from + ", study " + std::to_string(sid) + ", candidate " + std::to_string(c.index) + " (" +
                 toString(c.status) + ")";
        return f;
    }
    const ExportedSetting e = readExportedSetting(slurp(a.from), a.from);
    f.pi = e.setting;
    f.solver = e.controller.solver;
    f.solverOptions.hessian = e.controller.hessian;
    f.solverOptions.tol = e.controller.tol;
    f.sim.T = e.conditions.T;
    f.sim.devAcc = e.conditions.devAcc;
    f.sim.gamma = e.conditions.gamma;
    f.sim.cMax = e.conditions.cMax;
    f.sim.nominalModel = e.controller.nominalModel;
    f.sim.horizon = e.conditions.horizon;
    f.sim.delay = e.conditions.delay;
    f.sim.scenarioSignals = e.conditions.scenarioSignals;
    f.eval.clock = e.conditions.clock;
    f.problemHash = e.problemHash;
    f.note =
        "from " + a.from + " (study " + std::to_string(e.study) + ", candidate " + std::to_string(e.candidate) + ")";
    if (!e.controller.device.empty() && a.device.empty())
        f.note += "; it was certified on the device " + e.controller.device +
                  ": give that profile with --device to model the same solve times";
    return f;
}

std::string shortNum(double v)
{
    std::ostringstream os;
    os << std::setprecision(4) << v;
    return os.str();
}

std::string g17(double v)
{
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v); // as replay prints: the two files compare with diff
    return b;
}

/// (a, b, ...) to 17 significant digits: a value printed is the value run.
std::string vec(const std::vector<double>& v)
{
    std::string s = "(";
    for (size_t i = 0; i < v.size(); ++i)
        s.append(i ? ", " : "").append(g17(v[i]));
    return s + ")";
}

/// Per plant step (t, x, u, violation, and at each update t_solver, J_ol, iterations; then the
/// disturbances, the plant's parameters p and the task parameters q at full precision, so that a
/// row says which scenario it belongs to, the state the controller was given at each update when
/// it was measured with noise, and each constraint's violation), or per update in the
/// format of the exported replay's --format trajectory (t, x, u, J_ol, iterations).
void writeCsv(const std::string& path, const Problem& p, const DesignVector& pi, const Scenario& sc,
              const Simulation& s, bool perUpdate)
{
    const ClosedLoopResult& r = s.loop;
    const int kappa = pi.kappa;
    std::ofstream f(path);
    if (!f)
        throw std::runtime_error("cannot write " + path);
    f << "t";
    for (const auto& n : p.x)
        f << "," << csvCell(n);
    for (const auto& n : p.u)
        f << "," << csvCell(n);
    f << (perUpdate ? ",J_ol,iterations" : ",violation,t_solver,J_ol,iterations");
    const bool d = !perUpdate && !r.d.empty(), xm = !perUpdate && !r.xMeasured.empty();
    for (const auto& n : d ? p.d : std::vector<std::string>{})
        f << "," << csvCell(n);
    for (const auto& n : perUpdate ? std::vector<std::string>{} : p.p)
        f << "," << csvCell(n);
    for (const auto& n : perUpdate ? std::vector<std::string>{} : p.q)
        f << "," << csvCell(n);
    for (const auto& n : xm ? p.x : std::vector<std::string>{})
        f << "," << csvCell(n + " measured");
    const std::vector<std::vector<double>>& each = s.violations;
    if (!perUpdate) {
        for (const NamedExpr& c : p.constraints)
            f << "," << csvCell("violation " + c.name);
        for (size_t j = 0; j < p.moves.rateMax.size(); ++j)
            if (std::isfinite(p.moves.rateMax[j]))
                f << "," << csvCell("violation " + p.u[j] + ".rate");
    }
    f << "\n";
    const size_t step = static_cast<size_t>(kappa);
    for (size_t i = 0; i < r.t.size(); ++i) {
        const size_t k = i / step; // the update this plant sample belongs to
        const bool update = i % step == 0 && k < r.tSolver.size();
        if (perUpdate && !update)
            continue;
        f << g17(r.t[i]);
        for (double v : r.x[i])
            f << "," << g17(v);
        for (double v : r.u[i])
            f << "," << g17(v);
        if (perUpdate) {
            f << "," << g17(r.Jol[k]) << "," << r.iterations[k] << "\n";
            continue;
        }
        f << "," << g17(r.violation[i]);
        // Solver quantities belong to the plant sample at which the update happened.
        if (update)
            f << "," << g17(r.tSolver[k]) << "," << g17(r.Jol[k]) << "," << r.iterations[k];
        else
            f << ",,,";
        for (double v : d ? r.d[i] : std::vector<double>{})
            f << "," << g17(v);
        for (double v : sc.p)
            f << "," << g17(v);
        for (double v : r.q.empty() ? sc.q : r.q[i]) // q as it steps, else the scenario's
            f << "," << g17(v);
        for (size_t j = 0; xm && j < p.x.size(); ++j)
            f << "," << (update && k < r.xMeasured.size() ? g17(r.xMeasured[k][j]) : std::string());
        for (double v : each[i])
            f << "," << g17(v);
        f << "\n";
    }
}

/// The problem to simulate: the document given, else the project's stored one; nullopt after
/// printing why (`code`: the exit status).
std::optional<Problem> readDocument(const SimulateArgs& a, const std::optional<FromSetting>& from, int& code)
{
    if (a.file.empty()) {
        if (from && from->problem)
            return from->problem;
        std::cerr << "mpctuner simulate: give the problem document (FILE), or a project with --from\n";
        code = 2;
        return std::nullopt;
    }
    Document rr = readDocumentFile(a.file);
    if (!rr.problem) {
        std::cerr << rr.errorReport() << "\n";
        code = 1;
        return std::nullopt;
    }
    if (from && from->problemHash != ProjectStore::hashText(rr.text))
        std::cerr << "note: " << a.file << " is not the problem text " << a.from
                  << " was certified for (its hash differs); simulating it all the same\n";
    return std::move(*rr.problem);
}

/// The scenario: one the study ran (--batch, --scenario), or drawn with --scenario-seed, with the
/// --x0, --p and --q given. Throws std::invalid_argument.
Scenario chooseScenario(const SimulateArgs& a, const Problem& prob, const std::optional<FromSetting>& from)
{
    Scenario sc;
    if (a.batch >= 0 || a.scenario >= 0) {
        if (!from || from->batches.empty())
            throw std::invalid_argument("--batch and --scenario name a scenario of a project's study: give --from "
                                        "PROJECT");
        const int b = std::max(a.batch, 0), i = std::max(a.scenario, 0);
        if (b >= static_cast<int>(from->batches.size()) || i >= static_cast<int>(from->batches[b].size()))
            throw std::invalid_argument("the study has " + std::to_string(from->batches.size()) + " batches of " +
                                        std::to_string(from->batches.front().size()) + " scenarios (--batch 0.." +
                                        std::to_string(from->batches.size() - 1) + ", --scenario 0.." +
                                        std::to_string(from->batches.front().size() - 1) + ")");
        sc = from->batches[b][i];
    } else {
        sc = drawScenarios(prob, a.scenarioSeed, 1).front();
    }
    auto override = [](std::vector<double>& dst, const std::vector<double>& src, const char* what) {
        if (src.empty())
            return;
        if (src.size() != dst.size())
            throw std::invalid_argument(std::string("--") + what + " needs " + std::to_string(dst.size()) +
                                        " values, got " + std::to_string(src.size()));
        dst = src;
    };
    override(sc.x0, a.x0, "x0");
    override(sc.p, a.p, "p");
    override(sc.q, a.q, "q");
    return sc;
}

/// The clock, the device and the solver options as `closedLoops` reads them: the study's (with
/// --from), the profile given, or a clock. Throws std::invalid_argument.
EvalOptions evaluationOptions(const SimulateArgs& a, const std::optional<FromSetting>& from, SolverKind kind,
                              const Problem& prob, const std::string& modelHash)
{
    auto given = [&](const char* option) { return a.given.count(option) > 0; };
    EvalOptions eval;
    if (from && a.device.empty() && !given("--clock")) {
        eval.clock = from->eval.clock;
        eval.devices = from->eval.devices;
    } else if (!a.device.empty()) {
        eval.clock = a.clock.empty() ? ClockKind::Model : parseEnum<ClockKind>(a.clock);
        eval.devices = readDeviceProfiles({a.device});
        if (!eval.deviceFor(kind))
            throw std::invalid_argument("the device profile " + a.device + " is for the solver " +
                                        toString(eval.devices.front().solver) + ", not " + toString(kind));
    } else {
        eval.clock = a.clock.empty() ? ClockKind::Cpu : parseEnum<ClockKind>(a.clock);
    }
    eval.checkDevices(modelHash);
    if (from)
        eval.solver = from->solverOptions;
    if (!from || given("--hessian"))
        eval.solver.hessian = parseEnum<HessianMode>(a.hessian);

    // The options given win; with --from, the others are the study's.
    SimOptions& opt = eval.sim;
    if (from)
        opt = from->sim;
    opt.abortOnBudget = opt.stopOnRealTimeFailure = opt.stopOnConstraintFailure = opt.stopAtFirstFailure = false;
    if (given("--T"))
        opt.T = a.T;
    else if (!from)
        opt.T = defaultWindow(prob, DesignBounds{});
    if (!from || given("--dev-acc"))
        opt.devAcc = a.devAcc;
    if (!from || given("--gamma"))
        opt.gamma = a.gamma;
    if (!from || given("--c-max"))
        opt.cMax = a.cMax;
    if (!from || given("--nominal-model"))
        opt.nominalModel = a.nominal;
    if (!from || given("--horizon"))
        opt.horizon = parseEnum<Horizon>(a.horizon);
    if (!from || given("--delay"))
        opt.delay = parseEnum<Delay>(a.delay);
    if (!from || given("--signals"))
        opt.scenarioSignals = parseOnOff(a.signals, "--signals");
    opt.duration = a.duration;
    return eval;
}

void printReport(const Problem& prob, const DesignVector& pi, SolverKind kind, const EvalOptions& eval,
                 const Scenario& sc, const ClosedLoopResult& r)
{
    const SimOptions& opt = eval.sim;
    const DeviceProfile* device = eval.deviceFor(kind);
    const double tau = prob.tau;
    const std::string unit = prob.unitSuffix();
    std::cout << std::setprecision(4);
    std::cout << prob.name << " closed loop, "
              << (opt.horizon == Horizon::LongRun ? "long run (window T = " + shortNum(opt.T) + unit +
                                                        ", T_max = " + shortNum(prob.settleTMax()) + unit + ")"
                                                  : "T = " + shortNum(opt.T) + unit)
              << ", delay " << toString(opt.delay) << ", clock " << toString(r.clock) << ", solver " << toString(kind)
              << " (" << toString(eval.solver.hessian) << ")\n";
    if (device)
        std::cout << "device: " << device->summary() << "; solve times modelled\n";
    std::cout << "setting: " << pi.str() << "\n";
    std::cout << "  tau_u = " << pi.tauU(tau) << unit << ", n_steps = " << pi.nSteps() << ", T_pred = " << pi.tPred(tau)
              << unit << ", m = " << r.m << " updates" << (opt.horizon == Horizon::LongRun ? " run" : "")
              << ", budget dev_acc*tau_u = " << r.budget * 1e3 << " ms\n";
    // to 17 digits: --x0, --p and --q of the exported replay take them back exactly
    std::cout << "scenario: x0 = " << vec(sc.x0) << "\n          p = " << vec(sc.p) << "\n          q = " << vec(sc.q)
              << (opt.nominalModel ? "  (controller uses nominal p)" : "") << "\n";
    if (opt.scenarioSignals && prob.hasSignals())
        std::cout << "          signals: " << describeDeployment(prob, opt) << " (seed " << sc.seed << ")\n";
    double tmax = 0, tsum = 0;
    int itSum = 0;
    for (size_t k = 0; k < r.tSolver.size(); ++k) {
        tmax = std::max(tmax, r.tSolver[k]);
        tsum += r.tSolver[k];
        itSum += r.iterations[k];
    }
    if (!r.tSolver.empty())
        std::cout << "solver: mean " << tsum / r.tSolver.size() * 1e3 << " ms, max " << tmax * 1e3 << " ms, "
                  << static_cast<double>(itSum) / r.tSolver.size() << " iterations per update\n";
    std::cout << "indicators: C_RT = " << r.cRT << ", C_gamma = " << r.cGamma << ", C_cstr = " << r.cCstr
              << ", closed-loop cost = " << r.cost << "\n";
    // A verdict the loop did not get far enough to establish is not said to hold.
    const bool ran = !r.failed && !r.truncated;
    auto verdict = [&](bool ok) { return !ok ? "FAILED" : ran ? "ok" : "not established"; };
    std::cout << "verdicts: real time " << verdict(r.realTime) << ", constraints " << verdict(r.constraints)
              << " (c_max = " << opt.cMax << "), contraction " << verdict(r.contraction) << " (gamma = " << opt.gamma
              << (opt.horizon == Horizon::LongRun ? ", the first window" : "") << ")";
    if (opt.horizon == Horizon::LongRun)
        std::cout << ", settles "
                  << (r.settles ? "ok (at t = " + shortNum(r.tSettle) + unit + ": " + describeSettle(prob, opt.T) + ")"
                      : r.failedCondition() == Condition::Settle ? std::string("FAILED")
                                                                 : std::string("not established"));
    std::cout << "\n";
    if (r.failed)
        std::cout << "failure: " << r.failure << "\n";
    else if (!r.detail.empty())
        std::cout << conditionWords(r.failedCondition()) << ": " << r.detail << "\n";
    if (!r.x.empty())
        std::cout << "final state: " << vec(r.x.back()) << " at t = " << r.t.back() << unit << "\n";
    std::cout << (r.success() ? "=> the setting succeeds on this scenario\n"
                              : "=> the setting fails on this scenario\n");
}

int runSimulate(const SimulateArgs& a)
{
    std::optional<FromSetting> from;
    if (!a.from.empty()) {
        try {
            from = readFrom(a);
        } catch (const std::exception& e) {
            std::cerr << "mpctuner simulate: " << e.what() << "\n";
            return 1;
        }
    }
    int code = 0;
    const std::optional<Problem> document = readDocument(a, from, code);
    if (!document)
        return code;
    const Problem& prob = *document;
    const std::string fileName = a.file.empty() ? from->file : a.file;
    DesignVector pi;
    try {
        pi = from ? from->pi : DesignVector::parse(a.setting);
    } catch (const std::exception& e) {
        std::cerr << "mpctuner simulate: " << e.what() << "\n";
        return 2;
    }
    if (from)
        std::cerr << "setting " << from->note << "\n";
    Scenario sc;
    EvalOptions eval;
    SolverKind kind = SolverKind::Fast;
    try {
        kind = from && !a.given.count("--solver") ? from->solver : parseEnum<SolverKind>(a.solver);
        sc = chooseScenario(a, prob, from);
        eval = evaluationOptions(a, from, kind, prob, modelHash(prob));
        checkHessian(kind, eval.solver.hessian);
        checkHorizon(prob, eval.sim);
    } catch (const std::exception& e) {
        std::cerr << "mpctuner simulate: " << e.what() << "\n";
        return 2;
    }

    Simulation run;
    try {
        run = simulate(SimulationRequest{prob, fileName, pi, kind, eval, sc, a.backend});
    } catch (const CompileError& e) {
        std::cerr << e.what() << "\n";
        return 1;
    }
    const ClosedLoopResult& r = run.loop;
    printReport(prob, pi, kind, eval, sc, r);
    try {
        if (!a.out.empty()) {
            writeCsv(a.out, prob, pi, sc, run, a.perUpdate);
            std::cout << "trajectories written to " << a.out << "\n";
        }
        if (!a.signalsOut.empty()) {
            std::ofstream f(a.signalsOut);
            if (!(f << signalsCsv(prob, sc, eval.sim, r)) || !f.flush())
                throw std::runtime_error("cannot write " + a.signalsOut);
            std::cout << "signals written to " << a.signalsOut << " (the exported replay's --signals)\n";
        }
    } catch (const std::exception& e) {
        std::cerr << "mpctuner simulate: " << e.what() << "\n";
        return 1;
    }
    return 0;
}

} // namespace

void addSimulateCommand(CLI::App& app, int& exitCode, const Launch& launch)
{
    auto a = std::make_shared<SimulateArgs>();
    a->backend = launch.backend;
    auto* cmd = app.add_subcommand("simulate", "Run one NMPC setting in closed loop on one scenario");
    cmd->add_option("FILE", a->file, "problem document (.toml); optional with --from PROJECT");
    auto* setting =
        cmd->add_option("--setting", a->setting, "kappa=..,mu_d=..,N_pred=..,n_ctr=..,rho_f=..,rho_cstr=..,max_iter=..")
            ->capture_default_str();
    cmd->add_option("--from", a->from,
                    "the setting of a project's study (.mpcproj; --study, --candidate, default: the best admissible) "
                    "or an exported setting (.json), with the solver, Hessian, T, dev_acc, gamma, c_max, nominal "
                    "model and clock it was certified with (options given here win)")
        ->excludes(setting);
    cmd->add_option("--study", a->study, "with --from PROJECT: the study (default: the latest)");
    cmd->add_option("--candidate", a->candidate, "with --from PROJECT: the candidate (default: the best admissible)");
    cmd->add_option("--scenario-seed", a->scenarioSeed, "draw the scenario from the problem's generator with this seed")
        ->capture_default_str();
    cmd->add_option("--x0", a->x0, "initial state (overrides the drawn one)")->delimiter(',');
    cmd->add_option("--p", a->p, "plant parameters (override)")->delimiter(',');
    cmd->add_option("--q", a->q, "task parameters (override)")->delimiter(',');
    cmd->add_option(
        "--T", a->T,
        "the contraction window (long run), the scenario duration (--horizon window), in the document's time_unit "
        "(default: the study's with --from, else the problem's: 25 tau, 0.5 s on PVTOL)");
    cmd->add_option("--horizon", a->horizon,
                    "long-run (until the loop settles, by the problem's T_max) | window (the paper's: T)")
        ->capture_default_str();
    cmd->add_option("--delay", a->delay,
                    "update (a solve's control applies at the next updating instant, the controller predicting the "
                    "state there) | update-uncompensated | none (at once, the paper's)")
        ->capture_default_str();
    cmd->add_option("--signals", a->signals,
                    "on (the document's measurement noise, disturbance signals and set-point steps, drawn from the "
                    "scenario's seed) | off (the exact state, nominal disturbances, constant set-points: the paper's)")
        ->capture_default_str();
    cmd->add_option(
        "--duration", a->duration,
        "simulate on to this time past what the verdicts cover (the trajectories only), in the document's time_unit");
    cmd->add_option("--dev-acc", a->devAcc, "target device speed-up over this machine")->capture_default_str();
    cmd->add_option("--gamma", a->gamma, "contraction rate")->capture_default_str();
    cmd->add_option("--c-max", a->cMax, "allowed constraint violation")->capture_default_str();
    cmd->add_option("--clock", a->clock,
                    "wall | cpu | model (default: the study's with --from; with --device: model; else cpu, this "
                    "machine's thread CPU time, where study uses this machine's profile: --device FILE models it)");
    cmd->add_option("--device", a->device, "device profile (mpctuner calibrate): solve times modelled for that device");
    cmd->add_option("--hessian", a->hessian,
                    "gauss-newton | exact (both solvers: the exact Hessian of the OCP, several times the work) | "
                    "limited-memory (Ipopt only)")
        ->capture_default_str();
    cmd->add_option("--solver", a->solver, solverChoices())->capture_default_str();
    cmd->add_flag("--nominal-model", a->nominal, "controller uses nominal p, plant the scenario's p");
    cmd->add_option(
        "--out", a->out,
        "write trajectories as CSV (17 significant digits), one row per plant step: t, x, u, violations, solver "
        "figures, d, p, q and the measured state");
    cmd->add_option("--signals-out", a->signalsOut,
                    "write what the plant and the sensor met (t, d, q, the noise of each state, per plant sample): "
                    "the exported replay's --signals, to replay this loop bit for bit");
    cmd->add_option("--batch", a->batch, "with --from PROJECT: the batch of the study's scenario to run (0-based)");
    cmd->add_option("--scenario", a->scenario,
                    "with --from PROJECT: the scenario of that batch (0-based): exactly the loop the study ran");
    cmd->add_flag("--per-update", a->perUpdate,
                  "with --out: one row per update, t, the state, the control, J_ol and the iterations: the format of "
                  "the exported controller's replay --format trajectory (the two files compare with diff)");
    cmd->callback([a, cmd, &exitCode] {
        for (const char* o : {"--T", "--dev-acc", "--gamma", "--c-max", "--clock", "--hessian", "--solver",
                              "--nominal-model", "--horizon", "--delay", "--signals"})
            if (cmd->count(o) > 0)
                a->given.insert(o);
        exitCode = runSimulate(*a);
    });
}

} // namespace mpct::cli
