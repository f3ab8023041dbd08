// The loop as deployed (method.md §5), end to end: studies through the binary, their certified
// settings exported as C and run by a closed loop written apart from the tool
// (tests/app/deployed/independent_loop.c: a plant integrated there, the control applied one updating
// period late, noise of its own generator), on scenarios no study drew; the replay of a loop with
// noise, a disturbance and a set-point step, bit for bit; the window T from the problem's time scale.
#include "CliSupport.h"

#include "problem/ProblemReader.h"
#include "sim/Scenario.h"
#include "sim/Signals.h"
#include "store/ProjectStore.h"
#include "store/StudyRecord.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

using namespace mpct;
using namespace mpct::test;

namespace {

std::string g17(double v)
{
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}

std::string csv(const std::vector<double>& v)
{
    std::string s;
    for (size_t i = 0; i < v.size(); ++i)
        s.append(i ? "," : "").append(g17(v[i]));
    return s;
}

/// The rows of a CSV after its header, split at commas.
std::vector<std::vector<std::string>> rows(const std::string& text)
{
    std::vector<std::vector<std::string>> out;
    std::istringstream is(text);
    std::string line;
    std::getline(is, line);
    while (std::getline(is, line)) {
        std::vector<std::string> f;
        std::stringstream ss(line);
        std::string c;
        while (std::getline(ss, c, ','))
            f.push_back(c);
        out.push_back(f);
    }
    return out;
}

std::string slurp(const std::string& path)
{
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

/// One fresh scenario of the independent loop: x0, p, q, and its events (t, kind 0 = d / 1 = q,
/// index, value), the signals of a scenario the study never drew; and the q it ends with.
struct Fresh {
    Scenario sc;
    std::string events;
    std::vector<double> qLast;
};

/// `count` scenarios from a seed no study uses, their disturbance and set-point steps as events.
std::vector<Fresh> freshScenarios(const Problem& prob, int count, double duration)
{
    std::vector<Fresh> out;
    for (const Scenario& sc : drawScenarios(prob, 4242, count)) {
        Fresh f{sc, {}, sc.q};
        const ScenarioSignals signals(prob, sc, true);
        std::vector<double> d(prob.d.size()), before(prob.d.size(), NAN);
        const long samples = std::lround(duration / prob.tau);
        for (long i = 0; i <= samples && !prob.d.empty(); ++i) {
            signals.disturbances(i, d.data());
            for (size_t j = 0; j < d.size(); ++j)
                if (d[j] != before[j]) // appended: GCC 12 takes ";" + a string for an overlap (-Wrestrict)
                    f.events.append(";")
                        .append(g17(static_cast<double>(i) * prob.tau))
                        .append(",0,")
                        .append(std::to_string(j))
                        .append(",")
                        .append(g17(d[j]));
            before = d;
        }
        for (const ScenarioSignals::Step& s : signals.steps())
            if (s.setpoint) {
                for (size_t i = 0; i < s.q.size(); ++i)
                    f.events.append(";")
                        .append(g17(static_cast<double>(s.sample) * prob.tau))
                        .append(",1,")
                        .append(std::to_string(i))
                        .append(",")
                        .append(g17(s.q[i]));
                f.qLast = s.q;
            }
        out.push_back(f);
    }
    return out;
}

/// The largest distance to the settle band over the last second of each loop the independent loop
/// wrote, in band widths (inf: the loop did not reach its end).
std::vector<double> bandWidths(const Problem& prob, const std::vector<Fresh>& fresh, const std::string& output,
                               double end)
{
    std::vector<double> worst(fresh.size(), INFINITY);
    std::vector<double> reached(fresh.size(), -1);
    std::vector<std::vector<std::vector<double>>> tail(fresh.size());
    for (const auto& r : rows(output)) {
        const size_t s = static_cast<size_t>(std::stoi(r.at(0)));
        const double t = std::strtod(r.at(1).c_str(), nullptr);
        reached[s] = t;
        if (t >= end - 1.0 - 1e-9) {
            std::vector<double> x;
            for (size_t i = 2; i < r.size(); ++i)
                x.push_back(std::strtod(r[i].c_str(), nullptr));
            tail[s].push_back(x);
        }
    }
    for (size_t s = 0; s < fresh.size(); ++s) {
        if (reached[s] < end - 1e-9 * end)
            continue;
        double w = 0;
        for (const auto& [i, target] : prob.setpointValues(fresh[s].sc.p, fresh[s].qLast))
            for (const SettleSpec::Tolerance& t : prob.settle.tolerances)
                if (prob.x[static_cast<size_t>(i)] == t.state)
                    for (const auto& x : tail[s])
                        w = std::max(w, std::fabs(x[static_cast<size_t>(i)] - target) / t.value);
        worst[s] = std::isfinite(w) ? w : INFINITY;
    }
    return worst;
}

struct Deployment {
    std::string example;   ///< a shipped problem
    std::string studyArgs; ///< beyond the defaults
    int scenarios = 20;
};

/// Studies `d.example` with the defaults (the real-time delay, compensated; its signals), exports
/// each distinct certified setting, builds it with the independent loop and runs it on fresh
/// scenarios until 2 T_max after the last step: every loop must end inside the document's band.
void everyCertifiedSettingHoldsItsBand(const Deployment& d)
{
    const std::string project = tmp("study.mpcproj");
    removeProject(project);
    const Outcome study = run("study " + example(d.example.c_str()) + " " + d.studyArgs + " --project " + project);
    ASSERT_EQ(study.code, 0) << study.out;
    ASSERT_NE(study.out.find("each solve's control applied at the next updating instant, the controller optimising "
                             "from the state it predicts there"),
              std::string::npos)
        << study.out;
    const auto store = ProjectStore::open(project, ProjectStore::Mode::ReadOnly);
    const StudyRecord record = loadStudy(*store, 1);
    const Problem& prob = record.problem;
    double last = 0;
    for (const Disturbance& s : prob.disturbances)
        if (s.kind == Disturbance::Kind::Step)
            last = std::max(last, s.at.kind == Distribution::Kind::Uniform ? s.at.b : s.at.a);
    last = std::max(last, prob.steps.count *
                              (prob.steps.at.kind == Distribution::Kind::Uniform ? prob.steps.at.b : prob.steps.at.a));
    const double duration = last + 2 * prob.settleTMax();
    const std::vector<Fresh> fresh = freshScenarios(prob, d.scenarios, duration);
    const std::string scenarios = tmp("fresh.csv");
    {
        std::ofstream f(scenarios);
        for (const Fresh& s : fresh)
            f << csv(s.sc.x0) << (s.sc.p.empty() ? "" : ",") << csv(s.sc.p) << (s.sc.q.empty() ? "" : ",")
              << csv(s.sc.q) << s.events << "\n";
    }
    std::vector<double> noise;
    for (const Distribution& n : prob.noise)
        noise.push_back(n.kind == Distribution::Kind::Normal ? n.b : 0.0);
    std::set<std::string> seen;
    int settings = 0;
    for (const Candidate& c : record.candidates) {
        if (c.status != Candidate::Status::Admissible || !seen.insert(c.pi.str()).second)
            continue;
        ++settings;
        const std::string dir = tmp(std::string("c").append(std::to_string(c.index)));
        std::filesystem::remove_all(dir);
        const Outcome exported =
            run("export " + project + " --candidate " + std::to_string(c.index) + " --format controller --out " + dir);
        ASSERT_EQ(exported.code, 0) << exported.out;
        const Outcome built =
            shell("cc -std=c99 -O2 -ffp-contract=off -I " + dir + " -o " + dir + "/loop " + MPCT_SOURCE_DIR +
                  "/tests/app/deployed/independent_loop.c " + dir + "/mpct_controller.c -lm");
        ASSERT_EQ(built.code, 0) << built.out;
        const std::string noiseArg = noise.empty() ? std::string() : std::string(" ").append(csv(noise));
        const Outcome ran =
            shell(dir + "/loop " + scenarios + " " + g17(duration) + noiseArg + " > " + dir + "/loops.csv");
        ASSERT_EQ(ran.code, 0) << ran.out;
        const double tauU = c.pi.tauU(prob.tau);
        const std::vector<double> w =
            bandWidths(prob, fresh, slurp(dir + "/loops.csv"), std::lround(duration / tauU) * tauU);
        for (size_t s = 0; s < w.size(); ++s)
            EXPECT_LE(w[s], 1.0) << d.example << ": candidate " << c.index << " (" << c.pi.str() << "), fresh scenario "
                                 << s << " ends " << w[s] << " band widths from its set-points";
    }
    EXPECT_GE(settings, 2) << study.out;
}

} // namespace

TEST(DeployedLoop, AStudyExcludesTheHighGainSettingLateAndCertifiesItCompensated)
{
    // tests/core/sim/DeployedLoopTest.cpp works this double integrator out by hand; here the design
    // space holds that one setting, and the study says so in every form.
    const std::string doc = tmp("double-integrator.toml");
    std::ofstream(doc)
        << "name = \"double integrator\"\ntau = 0.05\n[variables]\nx = [\"p\", \"v\"]\nu = [\"a\"]\n"
           "[controls]\nmin = [-1000]\nmax = [1000]\n[ode]\np = \"v\"\nv = \"a\"\n[cost]\nstage = \"p^2\"\n"
           "terminal = \"(p + 0.1*v)^2\"\n[scenario.x0]\np = \"uniform(-1, 1)\"\nv = 0\n[setpoints]\n"
           "p = \"0\"\n[settle]\ntolerance = { p = 0.001 }\ndwell = 0.5\nT_max = 20\n";
    const std::string pinned =
        " --kappa-min 5 --kappa-max 5 --mu-min 0 --mu-max 0 --n-pred-min 1 --n-pred-max 1 "
        "--n-ctr-min 1 --rho-f-min 1 --rho-f-max 1 --rho-cstr-min 1e3 --rho-cstr-max 1e3 "
        "--max-iter-min 10 --max-iter-max 10 --trials 3 --batches 3 --batch-size 4 --clock model";
    const Outcome late = run("study " + doc + pinned + " --delay update-uncompensated --json " + tmp("late.json"));
    ASSERT_EQ(late.code, 0) << late.out;
    EXPECT_NE(late.out.find("admissible settings: 0 of 3"), std::string::npos) << late.out;
    EXPECT_NE(late.out.find("3 (1 setting) x contraction at alpha_hat"), std::string::npos)
        << "it diverges: J_ol grows\n"
        << late.out;
    EXPECT_EQ(readJson(tmp("late.json"))["options"]["evaluation"]["delay"], "update-uncompensated");
    const Outcome compensated = run("study " + doc + pinned + " --json " + tmp("compensated.json"));
    ASSERT_EQ(compensated.code, 0) << compensated.out;
    EXPECT_NE(compensated.out.find("admissible settings: 3 of 3 (100%), 1 distinct"), std::string::npos)
        << compensated.out;
    EXPECT_NE(compensated.out.find("the controller optimising from the state it predicts there"), std::string::npos)
        << compensated.out;
    const nlohmann::json j = readJson(tmp("compensated.json"));
    EXPECT_EQ(j["options"]["evaluation"]["delay"], "update") << j["options"].dump();
    EXPECT_NE(j.dump().find("applied at the next updating instant"), std::string::npos);
    const Outcome paper = run("study " + doc + pinned + " --delay none");
    EXPECT_NE(paper.out.find("admissible settings: 3 of 3"), std::string::npos) << paper.out;
}

TEST(DeployedLoop, TheWindowComesFromTheProblemsTimeScaleAndAShorterOneIsRefused)
{
    // The furnace in seconds, tau = 18 s: the window is 25 tau = 450 s, 2.5 updates of the slowest
    // setting (kappa 10) and 25 of the fastest.
    std::ifstream in(example("thermal.toml"));
    std::stringstream text;
    text << in.rdbuf();
    std::string doc = text.str();
    auto replace = [&](const std::string& a, const std::string& b) {
        const size_t at = doc.find(a);
        ASSERT_NE(at, std::string::npos) << a;
        doc.replace(at, a.size(), b);
    };
    replace("time_unit = \"min\"", "time_unit = \"s\"");
    replace("tau = 0.5   # min", "tau = 18");
    replace("T1 = \"(Q - 0.5*(T1 - T2))/2\"", "T1 = \"(Q - 0.5*(T1 - T2))/120\"");
    replace("T2 = \"(0.5*(T1 - T2) - h_loss*(T2 - 20))/10\"", "T2 = \"(0.5*(T1 - T2) - h_loss*(T2 - 20))/600\"");
    const std::string file = tmp("slow.toml");
    std::ofstream(file) << doc;
    const Outcome sim = run("simulate " + file +
                            " --clock model --setting kappa=10,mu_d=0.5,N_pred=10,n_ctr=4,rho_f=10,rho_cstr=1e6,"
                            "max_iter=10");
    ASSERT_EQ(sim.code, 0) << sim.out;
    EXPECT_NE(sim.out.find("long run (window T = 450 s, T_max = 9000 s)"), std::string::npos) << sim.out;
    const Outcome study = run("study " + file + " --trials 3 --batches 2 --batch-size 2 --clock model");
    ASSERT_EQ(study.code, 0) << study.out;
    EXPECT_NE(study.out.find("long run: window T = 450 s"), std::string::npos) << study.out;
    const Outcome refused = run("study " + file + " --trials 3 --batches 2 --batch-size 2 --clock model --T 60");
    EXPECT_EQ(refused.code, 2) << refused.out;
    EXPECT_NE(refused.out.find("T (--T) = 60 s is shorter than one updating period of the slowest setting (kappa 10: "
                               "tau_u = 180 s): a contraction window must hold one update at least; use --T 450"),
              std::string::npos)
        << refused.out;
}

TEST(DeployedLoop, PvtolsCertifiedSettingsSettleWithTheControlAppliedOneUpdateLate)
{
    everyCertifiedSettingHoldsItsBand({"pvtol.toml", "--trials 12 --batches 5 --batch-size 6 --clock model --jobs 2"});
}

TEST(DeployedLoop, TheCartPolesCertifiedSettingsSettleWithTheControlAppliedOneUpdateLate)
{
    everyCertifiedSettingHoldsItsBand(
        {"cartpole.toml", "--trials 8 --batches 5 --batch-size 6 --clock model --jobs 2"});
}

TEST(DeployedLoop, ASlowProcessInMinutesSettlesWithTheControlAppliedOneUpdateLate)
{
    everyCertifiedSettingHoldsItsBand({"thermal.toml", "--trials 8 --batches 5 --batch-size 6 --clock model --jobs 2"});
}

TEST(DeployedLoop, TheDeployedPvtolHoldsItsBandWithNoiseAnUnknownForceAndASetPointStep)
{
    everyCertifiedSettingHoldsItsBand(
        {"pvtol_deployed.toml", "--trials 20 --batches 5 --batch-size 6 --clock model --jobs 2"});
}
