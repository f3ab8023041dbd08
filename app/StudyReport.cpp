#include "StudyReport.h"

#include "codec/Codec.h"
#include "design/Certificate.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

namespace mpct::cli {

namespace {
std::string fmt(const char* f, double v)
{
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

/// What to try when most candidates failed `why`.
std::string remedy(Condition why, const StudyOptions& o)
{
    switch (why) {
    case Condition::RealTime:
        return "a faster target (a larger --dev-acc), a cheaper search space (smaller N_pred, max_iter or mu_d "
               "bounds), or the fast solver";
    case Condition::Constraints:
        return std::string("larger rho_cstr bounds (--rho-cstr-min/max), a larger --c-max") +
               (o.alphaSearch == AlphaSearch::RealTime ? ", or --alpha-search admissible" : "");
    case Condition::Contraction:
        return std::string(o.eval.sim.horizon == Horizon::LongRun
                               ? "a longer window --T, a larger --gamma, larger rho_f bounds"
                               : "a longer --T, a larger --gamma, larger rho_f bounds") +
               (o.alphaSearch == AlphaSearch::RealTime ? ", or --alpha-search admissible" : "");
    case Condition::Settle:
        return "the problem's [settle] section: a longer T_max, wider tolerances, or none (then settled means at "
               "rest); mpctuner simulate --from PROJECT --candidate K shows a loop";
    case Condition::Failure:
    case Condition::None: break;
    }
    return "the failures' messages (mpctuner simulate on the setting shows them), or other bounds";
}

const Candidate* firstExcludedFor(const std::vector<Candidate>& cs, Condition why)
{
    for (const Candidate& c : cs)
        if (c.status == Candidate::Status::Excluded && c.exclusion.condition == why)
            return &c;
    return nullptr;
}
} // namespace

void StudyReport::print(std::ostream& os) const
{
    const int n = static_cast<int>(result.candidates.size());
    const auto adm = admissibleByCost(result.candidates);
    // Identical settings (several sigma reach one) are one setting, listed once with how many
    // candidates reached it.
    const auto distinct = distinctSettings(adm);
    printConditions(os, n);
    printAdmissible(os, adm, distinct, n);
    printFront(os, adm);
    printExclusions(os);
    printNotes(os, adm, distinct);
    printVerdict(os, adm, n);
}

void StudyReport::printConditions(std::ostream& os, int n) const
{
    os << "\n"
       << problem.name << ": " << n << " candidates, " << options.nBatches << " batches of " << options.batchSize
       << " scenarios, dev_acc = " << options.eval.sim.devAcc << ", gamma = " << options.eval.sim.gamma
       << ", c_max = " << options.eval.sim.cMax
       << (options.eval.sim.horizon == Horizon::LongRun ? ", long run: window T = " : ", T = ") << options.eval.sim.T
       << problem.unitSuffix()
       << (options.eval.sim.horizon == Horizon::LongRun
               ? ", T_max = " + fmt("%g", problem.settleTMax()) + problem.unitSuffix()
               : "")
       << ", eps = " << options.eps << ", clock " << toString(options.eval.clock)
       << (options.alphaSearch == AlphaSearch::Admissible ? ", alpha search: largest admissible alpha"
           : options.alphaSearch == AlphaSearch::Front    ? ", alpha search: the cost / load front on A0"
                                                          : "")
       << (options.workOrder == WorkOrder::Learned ? ", phase 2 in the learned order" : "") << "\n";
    for (const DeviceProfile& d : options.eval.devices)
        os << "device profile " << d.summary() << ": solve times modelled, dev_acc relative to it\n";
    if (!options.recertified.empty())
        os << "re-certification of candidate " << options.recertified.front().index << " (certified before with "
           << toString(options.recertified.front().solver) << ") with the " << toString(options.eval.solverKind)
           << " solver, on the same scenarios; N_trials stays " << options.nTrials << "\n";
    os << "\n";
}

void StudyReport::printAdmissible(std::ostream& os, const std::vector<const Candidate*>& adm, const Distinct& distinct,
                                  int n) const
{
    const StudyResult& r = result;
    const double tau = problem.tau;
    // Identical settings (several sigma reach one) are one setting, listed once with how many
    // candidates reached it.
    os << "admissible settings: " << adm.size() << " of " << n << " ("
       << fmt("%.0f", 100.0 * adm.size() / std::max(1, n)) << "%)";
    if (distinct.size() < adm.size())
        os << ", " << distinct.size() << " distinct";
    os << (adm.empty() ? "" : ", best first") << "\n";
    if (!adm.empty()) {
        os << "    #  kappa  tau_u  n_steps  N_pred  T_pred  n_ctr      rho_f   rho_cstr  max_iter  alpha      cost   "
              "C_RT   C_gamma  C_cstr"
           << (distinct.size() < adm.size() ? "  times" : "") << (options.sampleSolver ? "  solver" : "") << "\n";
        for (const auto& [a, times] : distinct) {
            const Candidate& c = *a;
            const DesignVector& p = c.pi;
            char line[256];
            std::snprintf(line, sizeof line,
                          "%5d  %5d  %5.3f  %7d  %6d  %6.2f  %5d  %9.3g  %9.3g  %8d  %5.3f  %8.4g  %5.2f  %8.3f  %6.3f",
                          c.index, p.kappa, p.tauU(tau), p.nSteps(), p.N_pred, p.tPred(tau), p.n_ctr, p.rho_f,
                          p.rho_cstr, p.max_iter, c.alphaHat, c.meanCost(), c.worstCRT, c.worstCGamma, c.worstCCstr);
            os << line << (distinct.size() < adm.size() ? fmt("  %5.0f", times) : std::string())
               << (options.sampleSolver ? std::string("  ") + toString(c.solver) : std::string()) << "\n";
        }
    }
    if (options.sampleSolver) {
        std::map<std::string, std::pair<int, int>> per; // solver name -> (admissible, candidates), by name
        for (const auto& c : r.candidates) {
            ++per[toString(c.solver)].second;
            per[toString(c.solver)].first += c.status == Candidate::Status::Admissible;
        }
        os << "by solver:";
        for (const auto& [name, v] : per)
            os << "  " << name << " " << v.first << " of " << v.second << " admissible";
        os << "\n";
    }
}

void StudyReport::printFront(std::ostream& os, const std::vector<const Candidate*>& adm) const
{
    const StudyResult& r = result;
    if (options.alphaSearch == AlphaSearch::Front && !adm.empty()) {
        // The answer of the front search: for each load level, the cheapest certified setting.
        const auto front = certifiedFront(r.candidates);
        // Identical settings (several sigma reach one) are one point of the front: listed once.
        const auto points = distinctSettings(front);
        os << "\ncertified front (" << points.size() << (points.size() == 1 ? " setting" : " settings")
           << (points.size() < front.size() ? " (" + std::to_string(front.size()) + " candidates)" : std::string())
           << " no other certified one beats in both cost and load, lowest load first; load = worst solve "
              "time / budget):\n"
           << "    #       load      cost  kappa  n_steps  N_pred  n_ctr      rho_f   rho_cstr  max_iter  alpha"
           << (points.size() < front.size() ? "  times" : "") << "\n";
        for (const auto& [c, times] : points) {
            const DesignVector& p = c->pi;
            char line[200];
            std::snprintf(line, sizeof line, "%5d  %9.3g  %8.4g  %5d  %7d  %6d  %5d  %9.3g  %9.3g  %8d  %5.3f",
                          c->index, c->load(), c->meanCost(), p.kappa, p.nSteps(), p.N_pred, p.n_ctr, p.rho_f,
                          p.rho_cstr, p.max_iter, c->alphaHat);
            os << line << (points.size() < front.size() ? fmt("  %5.0f", times) : std::string()) << "\n";
        }
        if (front.size() >= 2)
            os << "  load from " << fmt("%.3g", front.front()->load()) << " to " << fmt("%.3g", front.back()->load())
               << " (x" << fmt("%.1f", front.back()->load() / std::max(1e-12, front.front()->load())) << "), cost from "
               << fmt("%.4g", front.back()->meanCost()) << " to " << fmt("%.4g", front.front()->meanCost()) << "\n";
    }
}

void StudyReport::printExclusions(std::ostream& os) const
{
    const StudyResult& r = result;
    os << "\nexcluded after each batch:";
    for (int e : r.excludedAfterBatch)
        os << " " << e;
    os << "\n";
    // Per reason: the candidates, and the distinct settings among them (many candidates can be one
    // setting, excluded by one scenario).
    std::map<std::string, std::pair<int, std::set<std::string>>> phase1, phase2;
    std::map<std::string, const Candidate*> example; ///< the first candidate of each reason, when it says more
    for (const auto& c : r.candidates)
        if (c.status == Candidate::Status::Excluded) {
            const Condition cond = c.exclusion.condition;
            const std::string words = conditionWords(cond);
            auto& entry =
                c.exclusion.batch != 0
                    ? phase2[words]
                    : phase1[c.exclusion.alpha == 0.0 && (cond == Condition::RealTime || cond == Condition::Failure ||
                                                          options.alphaSearch == AlphaSearch::Admissible)
                                 ? words + " at alpha = 0"
                                 : words + " at alpha_hat"];
            ++entry.first;
            entry.second.insert(c.pi.str() + toString(c.solver));
            const std::string key = (c.exclusion.batch != 0 ? "2" : "1") + words;
            if (!c.exclusion.detail.empty() && !example.count(key))
                example[key] = &c;
        }
    auto times = [](const std::pair<int, std::set<std::string>>& v) {
        const size_t d = v.second.size();
        return std::to_string(v.first) + (d == static_cast<size_t>(v.first)
                                              ? std::string()
                                              : " (" + std::to_string(d) + (d == 1 ? " setting)" : " settings)"));
    };
    // one case of each condition, in the words of its failure ("thetadot_lower violated by ...")
    auto instance = [&](char phase, const std::string& k) {
        for (const auto& [key, c] : example)
            if (key[0] == phase && k.rfind(key.substr(1), 0) == 0)
                return "\n                  e.g. candidate " + std::to_string(c->index) + ": " + c->exclusion.detail;
        return std::string();
    };
    os << "exclusion reasons:\n";
    for (const auto& [k, v] : phase1)
        os << "  phase 1 (A0): " << times(v) << " x " << k << instance('1', k) << "\n";
    for (const auto& [k, v] : phase2)
        os << "  phase 2:      " << times(v) << " x " << k << instance('2', k) << "\n";
    if (phase1.empty() && phase2.empty())
        os << "  none\n";
}

void StudyReport::printNotes(std::ostream& os, const std::vector<const Candidate*>& adm, const Distinct& distinct) const
{
    const StudyResult& r = result;
    const double tau = problem.tau;
    if (r.alphaZeroFailures > 0) {
        // Every sigma's alpha = 0 is the same setting, all components at their cheap ends: say
        // once what it is, why it failed and which bounds make it so.
        Sigma any;
        any.fill(1);
        const DesignVector z = piOf(any, 0.0, options.bounds);
        const double step = z.tauU(tau) / z.nSteps();
        os << "note: the cheapest setting, alpha = 0 (the same for every candidate: kappa " << z.kappa << ", n_steps "
           << z.nSteps() << ", N_pred " << z.N_pred << ", n_ctr " << z.n_ctr << ", max_iter " << z.max_iter
           << "), fails numerically on A0: " << r.alphaZeroFailure << ".\n  ";
        if (z.nSteps() < z.kappa)
            os << "Its prediction takes RK4 steps of " << fmt("%g", step) << problem.unitSuffix() << " ("
               << fmt("%g", step / tau) << " tau: tau_u = " << z.kappa << " tau, from kappa's upper bound, in "
               << z.nSteps() << (z.nSteps() == 1 ? " step" : " steps") << ", from mu_d's lower bound "
               << fmt("%g", z.mu_d) << "; a larger --mu-min or a smaller --kappa-max avoids it). ";
        os << r.alphaZeroFailures << " of the " << options.nTrials
           << " sigma went on from larger alphas (the paper's search would have excluded them all).\n";
    }
    if (!r.cancelled && adm.size() > 1 && distinct.size() == 1) {
        // Many candidates, one setting: say so, and whether another search would give a choice.
        os << "note: the " << adm.size() << " admissible candidates are one and the same setting";
        if (options.alphaSearch == AlphaSearch::Front)
            os << "; no other setting passed every scenario at a lower load, so under these conditions\n"
                  "  the search space offers no other choice (other bounds may)\n";
        else
            os << "; --alpha-search front also tries each\n  candidate's cheaper settings and keeps "
                  "those that pass\n";
    }
    if (collapsedAtAlphaOne(options, r.candidates))
        os << "hint: the candidates reached alpha = 1 (real-time feasible even at the most expensive setting, the same "
              "for\n"
              "  all of them) and that setting failed; --alpha-search admissible backs off to cheaper alphas that pass "
              "A0\n";
}

void StudyReport::printVerdict(std::ostream& os, const std::vector<const Candidate*>& adm, int n) const
{
    const StudyResult& r = result;
    if (!r.cancelled && adm.empty()) {
        // Nothing to certify: say what failed most and what to try, not a certificate sentence.
        std::map<Condition, int> all;
        for (const auto& c : r.candidates)
            if (c.status == Candidate::Status::Excluded)
                ++all[c.exclusion.condition];
        const auto most =
            std::max_element(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
        os << "certificate: none, no setting passed every scenario";
        if (most != all.end()) {
            os << "; most were excluded for " << conditionWords(most->first) << " (" << most->second << " of " << n
               << ")\n";
            os << "to try: " << remedy(most->first, options) << "\n";
            if (most->first == Condition::Settle || most->first == Condition::Contraction)
                if (const Candidate* first = firstExcludedFor(r.candidates, most->first))
                    os << "  for instance candidate " << first->index << ": " << first->exclusion.describe() << "\n";
        } else {
            os << "\n";
        }
    } else if (!r.cancelled)
        os << "certificate: " << certificateStatement(problem, options, r.candidates) << "\n";
    else
        os << "certificate: none (the study was interrupted)\n";
    os << "evaluations: " << r.evaluationsRun << " run (" << r.closedLoopsRun << " closed loops), " << r.cacheHits
       << " answered by identical settings\n";
    os << "time: " << fmt("%.1f", wallSeconds) << " s wall with " << jobs << " " << workers << (jobs == 1 ? "" : "s")
       << "; " << fmt("%.0f", wallSeconds > 0 ? 100.0 * solverSeconds / (wallSeconds * jobs) : 0.0)
       << "% of the workers' time inside the solver\n";
}

std::string StudyReport::json() const
{
    using nlohmann::json;
    json cands = json::array();
    for (const auto& c : result.candidates) {
        // The stored form of a candidate, plus what a reader wants derived from it.
        json j = codec::encode(c);
        j["n_steps"] = c.pi.nSteps();
        j["tau_u"] = c.pi.tauU(problem.tau);
        j["T_pred"] = c.pi.tPred(problem.tau);
        j["cost"] = c.meanCost();
        cands.push_back(j);
    }
    json j{{"problem", problem.name},
           {"options",
            {{"trials", options.nTrials},
             {"alpha_search", toString(options.alphaSearch)},
             {"work_order", toString(options.workOrder)},
             {"batches", options.nBatches},
             {"batch_size", options.batchSize},
             {"eps", options.eps},
             {"seed", options.seed},
             {"scenario_seed", options.scenarioSeed},
             {"evaluation", codec::encode(options.eval)}}},
           {"admissible", result.admissibleByCost()},
           {"excluded_after_batch", result.excludedAfterBatch},
           {"certificate",
            {{"scenarios", result.scenariosPerSurvivor},
             {"eta", result.certifiedEta},
             {"delta", result.delta},
             {"trials", certificateTrials(options, result.candidates)},
             {"horizon", toString(options.eval.sim.horizon)},
             {"conditions", describeConditions(problem, options.eval.sim)}}},
           {"evaluations_run", result.evaluationsRun},
           {"closed_loops_run", result.closedLoopsRun},
           {"cache_hits", result.cacheHits},
           {"cancelled", result.cancelled},
           {"wall_seconds", wallSeconds},
           {"candidates", cands}};
    if (!execution.is_null())
        j["execution"] = execution;
    return j.dump(2);
}

} // namespace mpct::cli
