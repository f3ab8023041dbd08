#include "exec/Protocol.h"

#include <nlohmann/json.hpp>

namespace mpct::protocol {

using nlohmann::json;

json toJson(const DesignVector& p)
{
    return json{{"kappa", p.kappa},   {"mu_d", p.mu_d},         {"N_pred", p.N_pred},   {"n_ctr", p.n_ctr},
                {"rho_f", p.rho_f},   {"rho_cstr", p.rho_cstr}, {"max_iter", p.max_iter}};
}

DesignVector designVectorFromJson(const json& j)
{
    DesignVector p;
    p.kappa = j.at("kappa").get<int>();
    p.mu_d = j.at("mu_d").get<double>();
    p.N_pred = j.at("N_pred").get<int>();
    p.n_ctr = j.at("n_ctr").get<int>();
    p.rho_f = j.at("rho_f").get<double>();
    p.rho_cstr = j.at("rho_cstr").get<double>();
    p.max_iter = j.at("max_iter").get<int>();
    return p;
}

json toJson(const Scenario& s) { return json{{"x0", s.x0}, {"p", s.p}, {"q", s.q}}; }

Scenario scenarioFromJson(const json& j)
{
    return Scenario{j.at("x0").get<std::vector<double>>(), j.at("p").get<std::vector<double>>(),
                    j.at("q").get<std::vector<double>>()};
}

json toJson(const ScenarioOutcome& o)
{
    return json{{"rt", o.realTime},   {"cstr", o.constraints}, {"contr", o.contraction}, {"failed", o.failed},
                {"cRT", o.cRT},       {"cGamma", o.cGamma},    {"cCstr", o.cCstr},       {"cost", o.cost},
                {"failure", o.failure}};
}

ScenarioOutcome outcomeFromJson(const json& j)
{
    ScenarioOutcome o;
    o.realTime = j.at("rt").get<bool>();
    o.constraints = j.at("cstr").get<bool>();
    o.contraction = j.at("contr").get<bool>();
    o.failed = j.at("failed").get<bool>();
    o.cRT = j.at("cRT").get<double>();
    o.cGamma = j.at("cGamma").get<double>();
    o.cCstr = j.at("cCstr").get<double>();
    o.cost = j.at("cost").get<double>();
    o.failure = j.at("failure").get<std::string>();
    return o;
}

json toJson(const BatchEvaluation& e)
{
    json a = json::array();
    for (const auto& s : e.scenarios)
        a.push_back(toJson(s));
    return a;
}

BatchEvaluation batchFromJson(const json& j)
{
    BatchEvaluation e;
    for (const auto& s : j)
        e.scenarios.push_back(outcomeFromJson(s));
    return e;
}

json toJson(const Candidate& c)
{
    return json{{"index", c.index},
                {"sigma", std::vector<int>(c.sigma.begin(), c.sigma.end())},
                {"solver", c.solver},
                {"status", toString(c.status)},
                {"alpha_hat", c.alphaHat},
                {"pi", toJson(c.pi)},
                {"cumulated_cost", c.cumulatedCost},
                {"scenarios_passed", c.scenariosPassed},
                {"batches_passed", c.batchesPassed},
                {"worst_c_rt", c.worstCRT},
                {"worst_c_gamma", c.worstCGamma},
                {"worst_c_cstr", c.worstCCstr},
                {"exclusion",
                 {{"batch", c.exclusion.batch},
                  {"scenario", c.exclusion.scenario},
                  {"condition", c.exclusion.condition},
                  {"alpha", c.exclusion.alpha}}},
                {"dichotomy_evaluations", c.dichotomyEvaluations}};
}

Candidate candidateFromJson(const json& j)
{
    Candidate c;
    c.index = j.at("index").get<int>();
    c.solver = j.value("solver", std::string()); // empty: the study's solver (older projects)
    const auto s = j.at("sigma").get<std::vector<int>>();
    for (size_t i = 0; i < c.sigma.size() && i < s.size(); ++i)
        c.sigma[i] = s[i];
    const std::string st = j.at("status").get<std::string>();
    c.status = st == "admissible" ? Candidate::Status::Admissible
             : st == "excluded"   ? Candidate::Status::Excluded
                                  : Candidate::Status::Pending;
    c.alphaHat = j.at("alpha_hat").get<double>();
    c.pi = designVectorFromJson(j.at("pi"));
    c.cumulatedCost = j.at("cumulated_cost").get<double>();
    c.scenariosPassed = j.at("scenarios_passed").get<int>();
    c.batchesPassed = j.at("batches_passed").get<int>();
    c.worstCRT = j.at("worst_c_rt").get<double>();
    c.worstCGamma = j.at("worst_c_gamma").get<double>();
    c.worstCCstr = j.at("worst_c_cstr").get<double>();
    const json& e = j.at("exclusion");
    c.exclusion = Exclusion{e.at("batch").get<int>(), e.at("scenario").get<int>(), e.at("condition").get<std::string>(),
                            e.at("alpha").get<double>()};
    c.dichotomyEvaluations = j.at("dichotomy_evaluations").get<int>();
    return c;
}

json toJson(const EvalOptions& o)
{
    return json{{"T", o.sim.T},
                {"dev_acc", o.sim.devAcc},
                {"gamma", o.sim.gamma},
                {"c_max", o.sim.cMax},
                {"nominal_model", o.sim.nominalModel},
                {"hessian", toString(o.solver.hessian)},
                {"tol", o.solver.tol},
                {"clock", o.clock},
                {"solver", o.solverName}};
}

EvalOptions evalOptionsFromJson(const json& j)
{
    EvalOptions o;
    o.sim.T = j.at("T").get<double>();
    o.sim.devAcc = j.at("dev_acc").get<double>();
    o.sim.gamma = j.at("gamma").get<double>();
    o.sim.cMax = j.at("c_max").get<double>();
    o.sim.nominalModel = j.at("nominal_model").get<bool>();
    o.solver.hessian = hessianModeFromString(j.at("hessian").get<std::string>());
    o.solver.tol = j.at("tol").get<double>();
    o.clock = j.at("clock").get<std::string>();
    o.solverName = j.value("solver", std::string("ipopt")); // projects written before the option
    return o;
}

std::string encodeSetup(const WorkerSetup& s)
{
    json b = json::array();
    for (const auto& batch : s.batches) {
        json a = json::array();
        for (const auto& sc : batch)
            a.push_back(toJson(sc));
        b.push_back(a);
    }
    return json{{"problem", s.problemText}, {"file", s.problemFile}, {"batches", b}, {"options", toJson(s.options)}}.dump();
}

WorkerSetup decodeSetup(const std::string& line)
{
    const json j = json::parse(line);
    WorkerSetup s;
    s.problemText = j.at("problem").get<std::string>();
    s.problemFile = j.at("file").get<std::string>();
    for (const auto& batch : j.at("batches")) {
        std::vector<Scenario> v;
        for (const auto& sc : batch)
            v.push_back(scenarioFromJson(sc));
        s.batches.push_back(std::move(v));
    }
    s.options = evalOptionsFromJson(j.at("options"));
    return s;
}

std::string encodeRequest(long id, const EvalRequest& r)
{
    return json{{"id", id},
                {"pi", toJson(r.pi)},
                {"batch", r.batch},
                {"mode", r.mode == EvalMode::RealTime ? "rt" : "all"},
                {"solver", r.solver}}
        .dump();
}

EvalRequest decodeRequest(const std::string& line, long& id)
{
    const json j = json::parse(line);
    id = j.at("id").get<long>();
    EvalRequest r;
    r.pi = designVectorFromJson(j.at("pi"));
    r.batch = j.at("batch").get<int>();
    r.mode = j.at("mode").get<std::string>() == "rt" ? EvalMode::RealTime : EvalMode::All;
    r.solver = j.value("solver", std::string());
    return r;
}

std::string encodeError(long id, const std::string& message) { return json{{"id", id}, {"error", message}}.dump(); }

std::string encodeResult(long id, const BatchEvaluation& e)
{
    return json{{"id", id}, {"outcomes", toJson(e)}, {"seconds", e.seconds}, {"solver_seconds", e.solverSeconds}}.dump();
}

BatchEvaluation decodeResult(const std::string& line, long& id)
{
    const json j = json::parse(line);
    id = j.at("id").get<long>();
    if (j.contains("error"))
        throw std::runtime_error("worker: " + j.at("error").get<std::string>());
    BatchEvaluation e = batchFromJson(j.at("outcomes"));
    e.seconds = j.value("seconds", 0.0);
    e.solverSeconds = j.value("solver_seconds", 0.0);
    return e;
}

} // namespace mpct::protocol
