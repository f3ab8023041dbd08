#include "export/ControllerExport.h"

#include "export/Templates.h"
#include "solver/SolverRegistry.h"

#include "base/Escape.h"
#include "base/Machine.h"
#include "expr/CSource.h"
#include "ocp/Ocp.h"
#include "ocp/OcpModel.h"
#include "ocp/OcpNative.h"
#include "solver/FastSolverSource.h"
#include "solver/mpct_fast_solver.h"
#include "store/ProjectStore.h"
#include "store/StoreError.h"
#include "store/StudyRecord.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace mpct {

namespace {

/// A C initialiser {a, b, ...} of exact literals; {0} for an empty list (C99 has no empty arrays).
std::string initialiser(const std::vector<double>& v)
{
    if (v.empty())
        return "{0.0}";
    std::string s = "{";
    for (size_t i = 0; i < v.size(); ++i)
        s.append(i ? ", " : "").append(cLiteral(v[i]));
    return s + "}";
}

/// The solver's C text without its include of itself (the controller holds both parts).
std::string solverText()
{
    std::string header = fastSolverHeaderText(), source = fastSolverSourceText();
    const std::string self = "#include \"solver/mpct_fast_solver.h\"\n";
    if (const size_t at = source.find(self); at != std::string::npos)
        source.erase(at, self.size());
    return header + "\n" + source;
}

/// The moves' C text without its include of itself.
std::string movesText()
{
    std::string source = movesSourceText();
    const std::string self = "#include \"ocp/mpct_moves.h\"\n";
    if (const size_t at = source.find(self); at != std::string::npos)
        source.erase(at, self.size());
    return std::string(movesHeaderText()) + "\n" + source;
}

/// A C initialiser of the moves' limits, HUGE_VAL for "no limit".
std::string limitInitialiser(const std::vector<double>& v)
{
    std::string s = "{";
    for (size_t i = 0; i < v.size(); ++i)
        s.append(i ? ", " : "").append(std::isfinite(v[i]) ? cLiteral(v[i]) : std::string("HUGE_VAL"));
    return s + "}";
}

} // namespace

namespace {
/// MPCT_DELAY's value in the exported header.
const char* delayMacro(Delay d)
{
    switch (d) {
    case Delay::None: return "MPCT_DELAY_NONE";
    case Delay::Update: return "MPCT_DELAY_UPDATE";
    case Delay::UpdateUncompensated: return "MPCT_DELAY_UPDATE_UNCOMPENSATED";
    }
    return "MPCT_DELAY_NONE";
}

/// "y", "z", ... as C string literals (names are identifiers; escaped all the same).
std::string nameList(const std::vector<std::string>& names)
{
    std::string s;
    for (size_t i = 0; i < names.size(); ++i)
        s.append(i ? ", " : "").append(cStringLiteral(names[i]));
    return s;
}
} // namespace

namespace {

/// The text of each file of one exported controller: what the setting's Ocp computed (its
/// bounds, first guess and scalars), written into the C and the README.
class ControllerText {
public:
    ControllerText(const ExportContext& ctx, const Candidate& candidate, std::shared_ptr<const Model> shared)
        : x(ctx), c(candidate), model(*shared), prob(ctx.problem),
          ocp(OcpModel::make(shared, OcpBackend::Interpreted), candidate.pi), pi(candidate.pi),
          sim(ctx.options.eval.sim)
    {
        for (const Distribution& d : prob.qDist)
            qNominal.push_back(d.nominal());
    }
    std::string header() const;
    std::string source() const;
    std::string readme() const;

private:
    void readmeSetting(std::ostream& r, const ExportedController& d) const;
    /// What the certificate says, under which conditions, over which scenarios.
    void readmeCertificate(std::ostream& r, const ExportedController& d) const;
    /// Building the directory and calling the controller, with its size in bytes.
    void readmeUse(std::ostream& r) const;
    const ExportContext& x;
    const Candidate& c;
    const Model& model;
    const Problem& prob;
    const Ocp ocp; ///< the Ocp the study built for this setting
    const DesignVector& pi;
    const SimOptions& sim;
    // np: the API's model parameters; the model's parameter block holds them and then the nd
    // disturbances, at their nominal values in the controller (Model.h)
    const int nx = model.nx(), nu = model.nu(), np = prob.np(), nd = prob.nd(), nq = model.nq(), nz = ocp.nz();
    const int W = stageStride(nx, nu), N = pi.N_pred, nzp = (nz + 7) / 8 * 8;
    const long scratchDoubles = static_cast<long>(MPCT_FAST_MEMORY_DOUBLES(nz));
    const double certified = sim.horizon == Horizon::LongRun ? prob.settleTMax() : sim.T;
    std::vector<double> qNominal;
};

std::string ControllerText::header() const
{
    const char* u = timeUnitSymbol(prob.timeUnit);
    std::ostringstream h;
    h << "/* mpct_controller.h: the NMPC controller MPC Tuner Workbench certified for '" << cCommentText(prob.name)
      << "'\n"
      << "   (study " << x.studyId << ", candidate " << c.index << "; README.md states the certificate).\n"
      << "   Generated; do not edit: export again from the project file. */\n"
      << "#ifndef MPCT_CONTROLLER_H\n#define MPCT_CONTROLLER_H\n\n"
      << "/* the problem */\n"
      << "#define MPCT_NX " << nx << " /* states */\n#define MPCT_NU " << nu << " /* controls */\n"
      << "#define MPCT_NP " << np << " /* model parameters */\n#define MPCT_NQ " << nq << " /* task parameters */\n"
      << "#define MPCT_ND " << nd
      << " /* disturbances: inputs of the plant the controller predicts at their nominal values */\n"
      << "#define MPCT_TAU " << cLiteral(prob.tau) << " /* plant sampling period [" << u
      << "]: " << shortNumber(prob.tau, 6) << " */\n\n/* the certified setting */\n"
      << "#define MPCT_KAPPA " << pi.kappa << " /* plant periods per update */\n"
      << "#define MPCT_TAU_U " << cLiteral(ocp.tauU()) << " /* updating period kappa tau [" << u
      << "]: " << shortNumber(ocp.tauU(), 6) << " */\n"
      << "#define MPCT_N_PRED " << N << " /* prediction steps of tau_u */\n"
      << "#define MPCT_N_CTR " << pi.n_ctr << " /* control blocks: block k acts on update k, the last one after */\n"
      << "#define MPCT_N_STEPS " << ocp.nSteps() << " /* RK4 sub-steps per prediction step (mu_d "
      << shortNumber(pi.mu_d, 6) << ") */\n"
      << "#define MPCT_MAX_ITER " << pi.max_iter << " /* solver iteration limit */\n"
      << "#define MPCT_NZ " << nz << " /* decision variables n_ctr nu */\n"
      << "#define MPCT_T " << cLiteral(certified) << " /* certified duration [" << u
      << "]: " << shortNumber(certified, 6)
      << (sim.horizon == Horizon::LongRun ? ", T_max: every loop of the study had settled by then" : ", the window T")
      << " */\n"
      << "#define MPCT_STATE_NAMES " << nameList(prob.x) << " /* for replay's columns */\n"
      << "#define MPCT_CONTROL_NAMES " << nameList(prob.u) << "\n"
      << "#define MPCT_TIME_UNIT \"" << u << "\" /* of every time of the model: tau, t, T */\n"
      << "#define MPCT_NOMINAL_MODEL " << (sim.nominalModel ? 1 : 0)
      << " /* 1: the certified controller assumed the nominal p */\n"
      << "#define MPCT_DELAY_NONE 0\n#define MPCT_DELAY_UPDATE 1\n#define MPCT_DELAY_UPDATE_UNCOMPENSATED 2\n"
      << "#define MPCT_DELAY " << delayMacro(sim.delay)
      << " /* when a step's control applies (mpct_controller_step) */\n\n"
      << "/* scratch sizes (the sweeps' and the solver's) */\n"
      << "#define MPCT_W " << W << "\n#define MPCT_NZP " << nzp << "\n#define MPCT_SCRATCH " << scratchDoubles
      << " /* the solver's: MPCT_FAST_MEMORY_DOUBLES(MPCT_NZ) */\n\n"
      << controllerApiTemplate() << "#endif\n";
    return h.str();
}

std::string ControllerText::source() const
{
    const std::array<int, 4> dims = ocp.sweepDims(); // as this program evaluates J
    const std::array<int, 4> predict = ocp.predictDims();
    const std::array<double, 4> scalars = ocp.sweepScalars();
    const std::array<double, 2> moves = ocp.moveScalars();
    std::ostringstream cs;
    cs << "/* mpct_controller.c: see mpct_controller.h. Generated; do not edit.\n"
       << "   Three parts: the model's sweeps (the study's native code: ocp/OcpNative.cpp, ocp/mpct_sweeps.c),\n"
       << "   the fast solver's iteration (solver/mpct_fast_solver.c), and the controller. Compile without\n"
       << "   contraction (-ffp-contract=off) to compute what the study simulated. */\n"
       << "#define MPCT_API static\n#define MPCT_FAST_API static\n"
       << NativeKernels::source(model) << "\n"
       << "/* ---- the fast solver (solver/mpct_fast_solver.h and .c, verbatim) ---- */\n"
       << solverText() << "\n";
    if (ocp.hasMoves())
        cs << "/* ---- the control moves' term (ocp/mpct_moves.h and .c, verbatim) ---- */\n"
           << "#define MPCT_MOVES_API static\n#define MPCT_MOVES_COST_ONLY\n"
           << movesText() << "\n";
    cs << "/* ---- the setting ---- */\n#include \"mpct_controller.h\"\n\n"
       << "#define MPCT_MOVES " << (ocp.hasMoves() ? 1 : 0) << " /* J has the control moves' term */\n"
       << "#define MPCT_TOL " << cLiteral(x.options.eval.solver.tol) << "\n"
       << "static const int mpct_dims[4] = {" << dims[0] << ", " << dims[1] << ", " << dims[2] << ", " << dims[3]
       << "};\n"
       << (sim.delay != Delay::Update
               ? std::string()
               : "/* one prediction step under one block: where a delayed control applies (Ocp::predictDims) */\n"
                 "static const int mpct_predict_dims[4] = {" +
                     std::to_string(predict[0]) + ", " + std::to_string(predict[1]) + ", " +
                     std::to_string(predict[2]) + ", " + std::to_string(predict[3]) + "};\n")
       << "/* h, h / N_pred, rho_cstr / N_pred, rho_f (rho_f " << shortNumber(pi.rho_f, 6) << ", rho_cstr "
       << shortNumber(pi.rho_cstr, 6) << ") */\n"
       << "static const double mpct_scalars[4] = " << initialiser({scalars.begin(), scalars.end()}) << ";\n"
       << "static const double mpct_z_min[MPCT_NZ] = " << initialiser(ocp.zMin()) << ";\n"
       << "static const double mpct_z_max[MPCT_NZ] = " << initialiser(ocp.zMax()) << ";\n"
       << "static const double mpct_z_first[MPCT_NZ] = " << initialiser(ocp.initialGuess()) << ";\n"
       << "static const double mpct_p_nominal[MPCT_NP > 0 ? MPCT_NP : 1] = " << initialiser(prob.nominalP()) << ";\n"
       << "static const double mpct_q_nominal[MPCT_NQ > 0 ? MPCT_NQ : 1] = " << initialiser(qNominal) << ";\n"
       << "static const double mpct_d_nominal[MPCT_ND > 0 ? MPCT_ND : 1] = " << initialiser(prob.nominalD()) << ";\n"
       << "/* u_prev at the first update, the first move's reference (moves.initial, else the nominal u) */\n"
       << "static const double mpct_u_prev_first[MPCT_NU] = " << initialiser(prob.firstUPrev()) << ";\n";
    if (ocp.hasMoves())
        cs << "/* the moves' weights, limits rate_max tau_u, and tau_u / N_pred, rho_cstr / N_pred */\n"
           << "static const double mpct_move_weight[MPCT_NU] = " << initialiser(ocp.moveWeight()) << ";\n"
           << "static const double mpct_move_limit[MPCT_NU] = " << limitInitialiser(ocp.moveLimit()) << ";\n"
           << "static const double mpct_move_scalars[2] = " << initialiser({moves.begin(), moves.end()}) << ";\n";
    cs << controllerGlueTemplate();

    return cs.str();
}

std::string ControllerText::readme() const
{
    std::ostringstream r;
    const ExportedController d = describeController(x, c);
    r << "# The certified NMPC controller of " << markdownCode(prob.name) << "\n\n"
      << "Generated by MPC Tuner Workbench from study " << x.studyId << ", candidate " << c.index
      << " (problem text hash " << x.problemHash << "). This directory is the controller the study certified: "
      << "the model, the transcription, the solver and the setting below, in C99 (GCC or Clang: the sweeps use their "
         "vector extensions) with libm and nothing else. "
      << "Do not edit it; export it again from the project file.\n\n";
    if (!x.options.recertified.empty())
        r << "The study re-certified, with the fast solver and on the same scenarios, candidate "
          << x.options.recertified.front().index << " of an earlier study certified with "
          << toString(x.options.recertified.front().solver) << " (mpctuner recertify).\n\n";
    readmeSetting(r, d);
    readmeCertificate(r, d);
    readmeUse(r);
    return r.str();
}

void ControllerText::readmeSetting(std::ostream& r, const ExportedController& d) const
{
    r << "## The setting\n\n"
      << "| component | value |\n|---|---|\n"
      << "| updating period tau_u = kappa tau | " << shortNumber(ocp.tauU(), 6) << prob.unitSuffix() << " (kappa "
      << pi.kappa << ", tau " << shortNumber(prob.tau, 6) << prob.unitSuffix() << ") |\n"
      << "| transcription | " << d.integration << " (T_pred " << shortNumber(pi.tPred(prob.tau), 6) << prob.unitSuffix()
      << ", mu_d " << shortNumber(pi.mu_d, 6) << ") |\n"
      << "| control parameterisation | " << d.parameterisation << " |\n"
      << "| cost | " << d.penalty << " |\n"
      << "| penalties | rho_f = " << shortNumber(pi.rho_f, 6)
      << " (terminal), rho_cstr = " << shortNumber(pi.rho_cstr, 6) << " (soft constraints) |\n"
      << "| solver | the fast solver (projected Gauss-Newton / Levenberg-Marquardt on the control box), max_iter = "
      << pi.max_iter << ", tolerance " << shortNumber(d.tol, 6) << ", " << toString(d.hessian) << " Hessian |\n\n"
      << "Control bounds:";
    for (int j = 0; j < nu; ++j)
        r << (j ? "," : "") << " " << markdownCode(prob.u[static_cast<size_t>(j)]) << " in ["
          << shortNumber(prob.uMin[static_cast<size_t>(j)], 6) << ", "
          << shortNumber(prob.uMax[static_cast<size_t>(j)], 6) << "]";
    r << ".\n\n";
    if (ocp.hasMoves()) {
        r << "Control moves du = u - u_prev (the control applied at the last update, which the controller keeps "
             "in its state; `mpct_controller_reset` sets it back to the problem's first u_prev):";
        for (int j = 0; j < nu; ++j) {
            const size_t J = static_cast<size_t>(j);
            r << (j ? ";" : "") << " " << markdownCode(prob.u[J]) << " weight " << shortNumber(ocp.moveWeight()[J], 6);
            if (std::isfinite(ocp.moveLimit()[J]))
                r << ", |du| <= " << shortNumber(ocp.moveLimit()[J], 6) << " per update";
        }
        r << ".\n\n";
    }
}

void ControllerText::readmeCertificate(std::ostream& r, const ExportedController& d) const
{
    r << "## The certificate\n\n"
      << "With confidence " << shortNumber(1 - x.options.delta, 6)
      << ", the probability that a scenario drawn as below "
      << "fails one of the conditions is at most eta = " << shortNumber(x.certifiedEta, 6) << " ("
      << toString(x.options.certification) << " bound, " << x.scenariosPerSurvivor
      << " scenarios, N_trials = " << x.certificateTrials << ", r = " << x.options.admittedFailures
      << "). Over the scenarios of the study this setting had a mean closed-loop cost of "
      << shortNumber(c.meanCost(), 6) << " and worst indicators C_RT = " << shortNumber(c.worstCRT, 6)
      << ", C_gamma = " << shortNumber(c.worstCGamma, 6) << ", C_cstr = " << shortNumber(c.worstCCstr, 6)
      << ". The conditions: " << describeConditions(prob, sim) << ". In detail:\n\n"
      << "- real time: every solve within dev_acc tau_u = "
      << shortNumber(sim.devAcc * ocp.tauU() * prob.secondsPerTimeUnit(), 6) << " s of computation on ";
    if (!d.device.empty())
        r << "the device of the profile " << markdownCode(d.device) << " (the modelled worst solve times its margin)";
    else
        r << (x.options.eval.clock == ClockKind::Model
                  ? std::string("the reference machine of the model clock's built-in costs")
                  : std::string("the design machine, as its ") + toString(x.options.eval.clock) + " clock measured it")
          << ", with dev_acc = " << shortNumber(sim.devAcc, 6) << " (the target that much faster)";
    r << ";\n- constraints: the largest violation max(0, c_i) at the plant samples <= c_max = "
      << shortNumber(sim.cMax, 6);
    if (sim.horizon == Horizon::LongRun)
        r << ";\n- settling: the closed loop settled by T_max = " << shortNumber(prob.settleTMax(), 6)
          << prob.unitSuffix() << " (" << describeSettle(prob, sim.T)
          << "), and stopped there: what it does later was not simulated;\n"
          << "- contraction: until it had settled, J_ol(k) - J_s <= gamma (J_ol(k - m) - J_s) over every window of m "
             "updates (T = "
          << shortNumber(sim.T, 6) << prob.unitSuffix()
          << "), J_s the lowest J_ol of the loop, gamma = " << shortNumber(sim.gamma, 6)
          << " (docs/method.md of MPC Tuner Workbench, section 5).\n\n";
    else
        r << ";\n- contraction: J_ol(m) <= gamma J_ol(1) over T = " << shortNumber(sim.T, 6) << prob.unitSuffix()
          << ", gamma = " << shortNumber(sim.gamma, 6)
          << " (the paper's one window: what the loop does later was not "
             "simulated).\n\n";
    r << "It holds under the conditions of the study: the plant is the model with its parameters drawn from the "
         "problem's distributions, "
      << describeDeployment(prob, sim) << ", ";
    r << (sim.nominalModel ? "the controller assumes the nominal parameters p"
                           : "the controller is given the plant's parameters p");
    r << ", and the code is compiled without contraction of floating-point operations (`-ffp-contract=off`; "
         "`-ffast-math` breaks it). The scenarios:\n\n";
    auto dists = [&](const char* what, const std::vector<std::string>& names, const std::vector<Distribution>& d) {
        for (size_t i = 0; i < d.size() && i < names.size(); ++i)
            r << "- " << what << " " << markdownCode(names[i]) << ": " << markdownCode(d[i].text) << "\n";
    };
    dists("state", prob.x, prob.x0);
    dists("parameter", prob.p, prob.pDist);
    dists("task", prob.q, prob.qDist);
}

void ControllerText::readmeUse(std::ostream& r) const
{
    // sizeof(mpct_controller) with 8-byte doubles and pointers, 4-byte ints
    const long doubles = std::max(np, 1) + std::max(nq, 1) + std::max(np + nd, 1) + 2L * nz + nu + scratchDoubles +
                         2L * nx + static_cast<long>(N) * nx * W + static_cast<long>(N) * W +
                         static_cast<long>(N) * W * W + 2L * nx * nzp;
    const long bytes = 8 * doubles + (4L * nz + 7) / 8 * 8 + 5 * 8;

    r << "\n## Build and use\n\n"
      << "    make [ARCH=-march=native]   # replay, with cc -std=c99 -O3 -ffp-contract=off ... (see the Makefile)\n"
      << "    ./replay --x0 V,... [--p V,...] [--q V,...] [--T SECONDS] [--signals FILE] > loop.csv\n"
      << "    # FILE: what the plant and the sensor met (disturbances, set-points, noise), from mpctuner simulate "
         "--signals-out\n"
      << "    ./replay --states measured.csv > steps.csv\n"
      << "    mpctuner calibrate PROBLEM --from-times loop.csv ...   # a device profile from the target's times\n\n"
      << "In your code (`mpct_controller.h` documents each call):\n\n"
      << "    static mpct_controller c;          /* " << bytes << " bytes (8-byte doubles and pointers) */\n"
      << "    mpct_controller_init(&c, NULL, NULL);   /* nominal p and q */\n";
    if (sim.delay == Delay::None)
        r << "    /* every tau_u = " << shortNumber(ocp.tauU(), 6) << prob.unitSuffix() << ": */\n"
          << "    mpct_status s = mpct_controller_step(&c, x_measured, NULL, NULL, u, &stats);\n"
          << "    apply(u);                          /* at once: the study assumed a solve that takes no time */\n\n";
    else
        r << "    mpct_controller_committed(&c, u);  /* the control before the first step's is ready */\n"
          << "    apply(u);\n"
          << "    /* at every updating instant t_k, every tau_u = " << shortNumber(ocp.tauU(), 6) << prob.unitSuffix()
          << ": */\n"
          << "    mpct_status s = mpct_controller_step(&c, x_measured, NULL, NULL, u, &stats);\n"
          << "    wait_until_next_instant();\n"
          << "    apply(u);                          /* at t_k+1, as the study certified it (MPCT_DELAY) */\n\n"
          << "The study certified the loop as a real-time target runs it: the step at t_k computes, during the "
             "period, the control that applies from t_k+1"
          << (sim.delay == Delay::Update ? ", optimising from the state it predicts there from x_measured and the "
                                           "control it committed"
                                         : "")
          << ". Applying it at once, or later than t_k+1, is another loop than the certified one.\n\n";
    r << "The step performs no allocation and no I/O, and touches nothing outside `c`: controllers run side by "
         "side. `mpct_controller_set_budget` installs an optional time-budget hook that may stop a solve after any "
         "iteration (the certified setting never needed it on the study's device).\n";
}

} // namespace

std::vector<ExportedFile> exportController(const ExportContext& x, const Candidate& c,
                                           std::shared_ptr<const Model> model)
{
    if (!solverInfo(c.solver).exportable)
        throw StoreError("candidate " + std::to_string(c.index) + " was certified with " + solverInfo(c.solver).name +
                         ", which cannot be exported as dependency-free code: certify the "
                         "setting with the fast solver (mpctuner recertify " +
                         x.project + " --study " + std::to_string(x.studyId) + " --candidate " +
                         std::to_string(c.index) + " --solver fast) and export that");
    if (x.options.eval.solver.hessian == HessianMode::Exact)
        throw StoreError("candidate " + std::to_string(c.index) +
                         " was certified with exact Hessians; the exported controller uses Gauss-Newton: certify the "
                         "setting with the Gauss-Newton Hessian and export that");
    const ControllerText text(x, c, std::move(model));
    return {{"README.md", text.readme()},
            {"mpct_controller.h", text.header()},
            {"mpct_controller.c", text.source()},
            {"replay.c", replayTemplate()},
            {"Makefile", makefileTemplate()}};
}

std::vector<ExportedFile> exportControllerFromProject(const ProjectStore& store, long sid, int candidate)
{
    const StudyRecord record = loadStudy(store, sid);
    requireFinished(store, record, sid);
    const Candidate& c = chooseCandidate(record, sid, candidate);
    const std::shared_ptr<const Model> model = Model::compile(record.problem, store.path());
    return exportController(exportContext(record, sid, store.path()), c, model);
}

void exportToPath(const ProjectStore& store, long sid, ExportFormat format, int candidate, const std::string& path)
{
    if (format == ExportFormat::Controller) {
        writeExportedFiles(path, exportControllerFromProject(store, sid, candidate));
        return;
    }
    const std::string text = exportFromProject(store, sid, format, candidate);
    if (!writeFileAtomically(path, text))
        throw StoreError("cannot write " + path);
}

void writeExportedFiles(const std::string& dir, const std::vector<ExportedFile>& files)
{
    if (!makeDirectories(dir))
        throw StoreError("cannot create the directory " + dir);
    for (const ExportedFile& f : files)
        if (!writeFileAtomically(dir + "/" + f.name, f.text))
            throw StoreError("cannot write " + dir + "/" + f.name);
}

} // namespace mpct
