#include "export/Export.h"

#include "base/Escape.h"
#include "solver/SolverRegistry.h"

#include "codec/Codec.h"
#include "design/Certification.h"
#include "store/ProjectStore.h"
#include "store/StudyRecord.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <sstream>

namespace mpct {

namespace {
std::string num(double v)
{
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}
/// An identifier from the problem's name: its letters and digits, upper case, the rest as _, at
/// most 40 characters.
std::string identifier(const std::string& s)
{
    std::string out;
    for (char c : s.substr(0, 40))
        out += std::isalnum(static_cast<unsigned char>(c))
                   ? static_cast<char>(std::toupper(static_cast<unsigned char>(c)))
                   : '_';
    if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0])))
        out = "P_" + out;
    return out;
}
} // namespace

ExportedController describeController(const ExportContext& x, const Candidate& c)
{
    const DesignVector& pi = c.pi;
    const EvalOptions& eval = x.options.eval;
    ExportedController d;
    d.solver = c.solver;
    // A solver runs the Hessian the study asked for if it takes it; the others fall back on Gauss-Newton.
    d.hessian = !solverInfo(c.solver).limitedMemory && eval.solver.hessian == HessianMode::LimitedMemory
                    ? HessianMode::GaussNewton
                    : eval.solver.hessian;
    d.tol = eval.solver.tol;
    d.integration = "single shooting; RK4 with n_steps = " + std::to_string(pi.nSteps()) +
                    " sub-steps of h = tau_u / n_steps per prediction step; N_pred = " + std::to_string(pi.N_pred) +
                    " prediction steps of tau_u";
    d.parameterisation = "n_ctr = " + std::to_string(pi.n_ctr) + " blocks of " + std::to_string(x.problem.nu()) +
                         " controls: block k acts over updating period k, the last block from period n_ctr - 1 to "
                         "the horizon; warm start: the previous solution shifted by one block, the last repeated";
    d.penalty = "J(z) = (1/N_pred) sum over sub-steps [ l(x,u,p,q) h + rho_cstr sum_i max(0, c_i)^2 ] + rho_f "
                "Psi(x_N, p, q), l and c at the state reached at the end of each sub-step";
    d.uMin = x.problem.uMin;
    d.uMax = x.problem.uMax;
    d.nominalModel = eval.sim.nominalModel;
    if (const DeviceProfile* device = eval.deviceFor(c.solver))
        d.device = device->summary();
    return d;
}

std::string exportSettingJson(const ExportContext& x, const Candidate& c)
{
    const double tau = x.problem.tau;
    ExportedSetting e;
    e.problem = x.problem.name;
    e.problemHash = x.problemHash;
    e.study = x.studyId;
    e.candidate = c.index;
    e.status = c.status;
    e.setting = c.pi;
    e.nSteps = c.pi.nSteps();
    e.tau = tau;
    e.tauU = c.pi.tauU(tau);
    e.tPred = c.pi.tPred(tau);
    e.alpha = c.alphaHat;
    e.sigma = c.sigma;
    e.cost = c.meanCost();
    e.worstCRT = c.worstCRT;
    e.worstCGamma = c.worstCGamma;
    e.worstCCstr = c.worstCCstr;
    e.certificate = ExportedCertificate{
        x.scenariosPerSurvivor, x.certifiedEta, x.options.delta, x.options.certification,
        "with confidence " + num(1 - x.options.delta) + ", failure probability <= " + num(x.certifiedEta)};
    const SimOptions& sim = x.options.eval.sim;
    e.conditions = ExportedConditions{sim.devAcc,
                                      sim.gamma,
                                      sim.cMax,
                                      sim.T,
                                      x.options.eval.clock,
                                      sim.horizon,
                                      sim.delay,
                                      sim.scenarioSignals,
                                      sim.horizon == Horizon::LongRun ? x.problem.settleTMax() : 0.0,
                                      describeConditions(x.problem, sim)};
    e.controller = describeController(x, c);
    return codec::encode(e).dump(2) + "\n";
}

std::string exportSettingHeader(const ExportContext& x, const Candidate& c)
{
    const double tau = x.problem.tau;
    const std::string P = identifier(x.problem.name) + "_NMPC";
    const std::string guard = P + "_SETTING_H";
    const ExportedController d = describeController(x, c);
    std::ostringstream os;
    os << "/* NMPC setting chosen by MPC Tuner Workbench.\n"
       << " * problem: " << cCommentText(x.problem.name) << " (text hash " << x.problemHash << "), study " << x.studyId
       << ", candidate " << c.index << "\n"
       << " * certificate: with confidence " << shortNumber(1 - x.options.delta, 6)
       << ", failure probability <= " << shortNumber(x.certifiedEta, 6) << " over " << x.scenariosPerSurvivor
       << " scenarios\n"
       << " * conditions: " << cCommentText(describeConditions(x.problem, x.options.eval.sim)) << "; clock "
       << toString(x.options.eval.clock) << (d.device.empty() ? std::string() : ", device " + cCommentText(d.device))
       << "\n"
       << " * solver: " << toString(d.solver) << " (" << toString(d.hessian) << " Hessian, tolerance "
       << shortNumber(d.tol, 6) << "), at most MAX_ITER iterations per update\n"
       << " * transcription: " << d.integration << "\n"
       << " * controls: " << d.parameterisation << "\n"
       << " * cost: " << d.penalty << "\n"
       << " * the controller assumed " << (d.nominalModel ? "the nominal model parameters" : "the plant's parameters")
       << "\n"
       << " * The exported controller (export --format controller) is this setting as code. */\n";
    os << "#ifndef " << guard << "\n#define " << guard << "\n\n";
    auto def = [&](const std::string& n, const std::string& v) {
        os << "#define " << P << "_" << n << " " << v << "\n";
    };
    def("KAPPA", std::to_string(c.pi.kappa));
    def("MU_D", num(c.pi.mu_d));
    def("N_STEPS", std::to_string(c.pi.nSteps()));
    def("N_PRED", std::to_string(c.pi.N_pred));
    def("N_CTR", std::to_string(c.pi.n_ctr));
    def("RHO_F", num(c.pi.rho_f));
    def("RHO_CSTR", num(c.pi.rho_cstr));
    def("MAX_ITER", std::to_string(c.pi.max_iter));
    def("TAU", num(tau));
    def("TAU_U", num(c.pi.tauU(tau)));
    def("T_PRED", num(c.pi.tPred(tau)));
    def("T", num(x.options.eval.sim.T));
    if (x.options.eval.sim.horizon == Horizon::LongRun)
        def("T_MAX", num(x.problem.settleTMax()));
    def("SOLVER", "\"" + std::string(toString(d.solver)) + "\"");
    def("HESSIAN", "\"" + std::string(toString(d.hessian)) + "\"");
    def("NOMINAL_MODEL", d.nominalModel ? "1" : "0");
    def("DELAY", "\"" + std::string(toString(x.options.eval.sim.delay)) + "\"");
    def("NU", std::to_string(x.problem.nu()));
    auto list = [](const std::vector<double>& v) {
        std::string s = "{";
        for (size_t i = 0; i < v.size(); ++i)
            s.append(i ? ", " : "").append(num(v[i]));
        return s + "}";
    };
    def("U_MIN", list(d.uMin));
    def("U_MAX", list(d.uMax));
    os << "\n";
    const std::string lower = [&] {
        std::string s = P;
        for (char& ch : s)
            ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        return s;
    }();
    os << "struct " << lower << "_setting {\n"
       << "    int kappa;\n    double mu_d;\n    int n_steps;\n    int n_pred;\n    int n_ctr;\n"
       << "    double rho_f;\n    double rho_cstr;\n    int max_iter;\n    double tau;\n    double tau_u;\n    double "
          "t_pred;\n};\n\n";
    os << "static const struct " << lower << "_setting " << lower << "_setting = {\n"
       << "    " << c.pi.kappa << ", " << num(c.pi.mu_d) << ", " << c.pi.nSteps() << ", " << c.pi.N_pred << ", "
       << c.pi.n_ctr << ",\n    " << num(c.pi.rho_f) << ", " << num(c.pi.rho_cstr) << ", " << c.pi.max_iter << ",\n    "
       << num(tau) << ", " << num(c.pi.tauU(tau)) << ", " << num(c.pi.tPred(tau)) << "\n};\n\n#endif\n";
    return os.str();
}

std::string exportAdmissibleCsv(const ExportContext& x, const std::vector<Candidate>& candidates)
{
    const double tau = x.problem.tau;
    std::ostringstream os;
    os << "candidate,kappa,tau_u,n_steps,N_pred,T_pred,n_ctr,rho_f,rho_cstr,max_iter,mu_d,alpha,cost,worst_C_RT,"
          "worst_C_gamma,worst_C_cstr,scenarios\n";
    for (const Candidate* c : admissibleByCost(candidates)) {
        const DesignVector& p = c->pi;
        os << c->index << "," << p.kappa << "," << num(p.tauU(tau)) << "," << p.nSteps() << "," << p.N_pred << ","
           << num(p.tPred(tau)) << "," << p.n_ctr << "," << num(p.rho_f) << "," << num(p.rho_cstr) << "," << p.max_iter
           << "," << num(p.mu_d) << "," << num(c->alphaHat) << "," << num(c->meanCost()) << "," << num(c->worstCRT)
           << "," << num(c->worstCGamma) << "," << num(c->worstCCstr) << "," << c->scenariosPassed << "\n";
    }
    return os.str();
}

std::string exportIndicatorsCsv(const ExportContext& x, const std::vector<Candidate>& candidates,
                                const EvaluationCache& evaluations, bool everyCandidate)
{
    std::ostringstream os;
    os << "candidate,batch,scenario,real_time,constraints,contraction,C_RT,C_gamma,C_cstr,cost\n";
    std::vector<const Candidate*> rows;
    if (everyCandidate)
        for (const Candidate& c : candidates)
            rows.push_back(&c);
    else
        rows = admissibleByCost(candidates);
    for (const Candidate* c : rows) {
        for (int b = 0; b < x.options.nBatches; ++b) {
            // The requests the study made, with the candidate's solver: on A0 the real-time
            // dichotomy's, or the admissible search's scan (all conditions).
            const BatchEvaluation* e =
                evaluations.find(EvalRequest{c->pi, b, b == 0 ? EvalMode::RealTime : EvalMode::All, c->solver});
            if (!e && b == 0)
                e = evaluations.find(EvalRequest{c->pi, b, EvalMode::All, c->solver});
            if (!e)
                continue;
            for (size_t s = 0; s < e->scenarios.size(); ++s) {
                const ScenarioOutcome& o = e->scenarios[s];
                os << c->index << "," << b + 1 << "," << s + 1 << "," << o.realTime << "," << o.constraints << ","
                   << o.contraction << "," << num(o.cRT) << "," << num(o.cGamma) << "," << num(o.cCstr) << ","
                   << num(o.cost) << "\n";
            }
        }
    }
    return os.str();
}

ExportContext exportContext(const StudyRecord& record, long sid, const std::string& project)
{
    const StoredStudy& st = record.study;
    const long n = static_cast<long>(st.options.nBatches) * st.options.batchSize;
    const int trials = certificateTrials(st.options, record.candidates);
    return ExportContext{
        record.problem,
        record.stored.hash,
        sid,
        st.options,
        n,
        certifiedEta(n, trials, st.options.delta, st.options.admittedFailures, st.options.certification),
        trials,
        project};
}

std::string exportFromProject(const ProjectStore& store, long sid, ExportFormat format, int candidate)
{
    const StudyRecord record = loadStudy(store, sid);
    requireFinished(store, record, sid);
    const ExportContext ctx = exportContext(record, sid, store.path());
    switch (format) {
    case ExportFormat::AdmissibleCsv: return exportAdmissibleCsv(ctx, record.candidates);
    case ExportFormat::IndicatorsCsv:
        // A chosen candidate's rows only (each batch it ran, to the one that excluded it); none
        // chosen: every admissible one's.
        if (candidate >= 0)
            return exportIndicatorsCsv(ctx, {chooseCandidate(record, sid, candidate)}, loadEvaluations(store, record),
                                       true);
        return exportIndicatorsCsv(ctx, record.candidates, loadEvaluations(store, record));
    case ExportFormat::Controller:
        throw StoreError(
            "the controller export is a directory of C files, not a text (give a directory to write it to)");
    case ExportFormat::SettingJson:
    case ExportFormat::SettingHeader: break;
    }
    const Candidate& chosen = chooseCandidate(record, sid, candidate);
    return format == ExportFormat::SettingJson ? exportSettingJson(ctx, chosen) : exportSettingHeader(ctx, chosen);
}

} // namespace mpct
