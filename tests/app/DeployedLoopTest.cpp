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
                if (d[j] != before[j])
                    f.events +=
                        ";" + g17(static_cast<double>(i) * prob.tau) + ",0," + std::to_string(j) + "," + g17(d[j]);
            before = d;
        }
        for (const ScenarioSignals::Step& s : signals.steps())
            if (s.setpoint) {
                for (size_t i = 0; i < s.q.size(); ++i)
                    f.events += ";" + g17(static_cast<double>(s.sample) * prob.tau) + ",1," + std::to_string(i) + "," +
                                g17(s.q[i]);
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
        const std::string dir = tmp("c" + std::to_string(c.index));
        std::filesystem::remove_all(dir);
        const Outcome exported =
            run("export " + project + " --candidate " + std::to_string(c.index) + " --format controller --out " + dir);
        ASSERT_EQ(exported.code, 0) << exported.out;
        const Outcome built =
            shell("cc -std=c99 -O2 -ffp-contract=off -I " + dir + " -o " + dir + "/loop " + MPCT_SOURCE_DIR +
                  "/tests/app/deployed/independent_loop.c " + dir + "/mpct_controller.c -lm");
        ASSERT_EQ(built.code, 0) << built.out;
        const Outcome ran = shell(dir + "/loop " + scenarios + " " + g17(duration) +
                                  (noise.empty() ? "" : " " + csv(noise)) + " > " + dir + "/loops.csv");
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
