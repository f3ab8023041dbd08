// Device profiles: the cost model's arithmetic, the fit against known coefficients, profile files
// and solve-time CSVs as untrusted input, and studies whose verdicts a profile fixes.
#include "../TestProblems.h"

#include "design/Study.h"
#include "device/Calibration.h"
#include "device/ProfileFile.h"
#include "device/TimesCsv.h"
#include "solver/SolverRegistry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace mpct {
namespace {

/// Work counters of a made-up solve, spread like real ones (iterations 1..20, nz 2..60).
SolveWork someWork(Rng& rng)
{
    SolveWork w;
    w.iterations = rng.uniformInt(1, 20);
    w.costEvaluations = rng.uniformInt(0, 2 * w.iterations);
    w.gradientEvaluations = rng.uniformInt(0, 2);
    w.hessianEvaluations = rng.uniformInt(1, w.iterations + 1);
    w.steps = rng.uniformInt(5, 25);
    w.subSteps = w.steps * rng.uniformInt(1, 10);
    w.nz = rng.uniformInt(2, 60);
    w.factorisations = w.iterations + rng.uniformInt(0, 5);
    w.qpSteps = w.iterations * (1 + w.nz % 12); // 1 to 12 per iteration, without another draw
    return w;
}

ModelClock::Costs knownCosts()
{
    ModelClock::Costs c;
    c.perSolve = 4e-6;
    c.perIteration = 1.5e-6;
    c.perSubStep = 9e-8;
    c.perSubStepGradient = 3e-8;
    c.perSubStepHessian = 0.0; // a cost that is not there: the fit must not invent it
    c.perIterationNz2 = 2e-9;
    c.perFactorisationNz3 = 4e-11;
    c.perHessianNz2 = 5e-9;
    c.perHessianStepNz = 3e-10;
    c.perDerivativeStep = 2e-8;
    c.perSolveNz2 = 1e-9;
    c.perQpStepNz2 = 1.5e-9;
    return c;
}

/// `loops` closed loops of `perLoop` solves timed by `costs`, each time off by up to +-noise and,
/// with `outliers`, every 50th solve disturbed (x 3, as a preempted solve is).
std::vector<TimedSolve> synthetic(const ModelClock::Costs& costs, int loops, int perLoop, double noise,
                                  std::uint64_t seed = 7, bool outliers = true)
{
    Rng rng(seed);
    std::vector<TimedSolve> out;
    for (int l = 0; l < loops; ++l)
        for (int k = 0; k < perLoop; ++k) {
            const SolveWork w = someWork(rng);
            double t = ModelClock::predict(costs, w) * (1.0 + noise * (2.0 * rng.uniform() - 1.0));
            if (outliers && out.size() % 50 == 49)
                t *= 3.0;
            out.push_back(TimedSolve{l, w, t});
        }
    return out;
}

TEST(ModelClock, PredictIsTheSumOfCostsTimesTerms)
{
    Rng rng(3);
    const auto c = knownCosts().asArray();
    for (int i = 0; i < 100; ++i) {
        const SolveWork w = someWork(rng);
        const auto t = ModelClock::terms(w);
        double sum = 0.0;
        for (int j = 0; j < ModelClock::kTerms; ++j)
            sum += c[static_cast<size_t>(j)] * t[static_cast<size_t>(j)];
        EXPECT_NEAR(ModelClock::predict(knownCosts(), w), sum, 1e-12 * sum);
    }
    // By hand: one solve of 2 iterations, 3 cost, 1 gradient and 3 Hessian evaluations, 10
    // sub-steps in 5 steps, nz 4, 3 factorisations, 7 QP steps.
    SolveWork w{2, 3, 1, 3, 10, 5, 4, 3, 7};
    const ModelClock::Costs k = knownCosts();
    const double expected = 4e-6 + 1.5e-6 * 2 + 10 * (9e-8 * 7 + 3e-8 * 4) + 2e-9 * 2 * 16 + 4e-11 * 3 * 64 +
                            5e-9 * 3 * 16 + 3e-10 * 3 * 5 * 4 + 2e-8 * 4 * 5 + 1e-9 * 16 + 1.5e-9 * 7 * 16;
    EXPECT_NEAR(ModelClock::predict(k, w), expected, 1e-15);
    // With the reference costs (the last five zero) the charge is the three-term model's, bit for
    // bit, so studies stored before profiles resume identically.
    const ModelClock::Costs ref = solverInfo(SolverKind::Ipopt).modelClock;
    const double values = w.costEvaluations + w.gradientEvaluations + w.hessianEvaluations;
    const double old = ref.perSolve + ref.perIteration * w.iterations +
                       w.subSteps * (ref.perSubStep * values +
                                     (ref.perSubStepGradient * (w.gradientEvaluations + w.hessianEvaluations) +
                                      ref.perSubStepHessian * w.hessianEvaluations));
    EXPECT_EQ(ModelClock(ref).elapsed(0.0, w), old);
    EXPECT_EQ(ModelClock(ref, 1.5).elapsed(0.0, w), 1.5 * old);
}

TEST(Calibration, TheFitRecoversKnownCostsFromSyntheticTimings)
{
    const ModelClock::Costs truth = knownCosts();
    const std::vector<TimedSolve> solves = synthetic(truth, 60, 30, 0.01);
    const ModelClock::Costs fit = fitCosts(solves);
    const auto t = truth.asArray(), f = fit.asArray();
    std::vector<double> seconds;
    std::array<double, ModelClock::kTerms> largest{};
    for (const TimedSolve& s : solves) {
        seconds.push_back(s.seconds);
        const auto terms = ModelClock::terms(s.work);
        for (int j = 0; j < ModelClock::kTerms; ++j)
            largest[static_cast<size_t>(j)] = std::max(largest[static_cast<size_t>(j)], terms[static_cast<size_t>(j)]);
    }
    std::sort(seconds.begin(), seconds.end());
    const double typical = seconds[seconds.size() / 2];
    for (int j = 0; j < ModelClock::kTerms; ++j) {
        const size_t k = static_cast<size_t>(j);
        EXPECT_GE(f[k], 0.0) << ModelClock::kTermNames[j];
        // Each cost as far from the truth as the data can tell: its error moves no solve by more
        // than 3 % of a typical solve (terms that are nearly collinear trade a little).
        EXPECT_LE(std::abs(f[k] - t[k]) * largest[k], 0.03 * typical)
            << ModelClock::kTermNames[j] << ": " << f[k] << " vs " << t[k];
    }
    // The dominant costs themselves within 5 %.
    EXPECT_NEAR(fit.perSolve, truth.perSolve, 0.05 * truth.perSolve);
    EXPECT_NEAR(fit.perFactorisationNz3, truth.perFactorisationNz3, 0.05 * truth.perFactorisationNz3);
    // On new solves, the fitted costs predict within the noise; the outliers did not pull it.
    const ProfileValidation v = validateCosts(fit, 1.0, synthetic(truth, 20, 30, 0.0, 99));
    EXPECT_LT(v.solveMedianError, 0.01);
}

TEST(Calibration, AProfileFromSolvesHasAMarginThatCoversHeldOutWorstSolves)
{
    ModelClock::Costs truth = knownCosts();
    const std::vector<TimedSolve> solves = synthetic(truth, 80, 20, 0.2, 7, false);
    const DeviceProfile d = profileFromSolves(solves, SolverKind::Fast, "0123456789abcdef");
    EXPECT_EQ(d.solver, SolverKind::Fast);
    EXPECT_GE(d.margin, 1.0);
    EXPECT_LE(d.margin, 1.3);                // the worst solve of a loop is at most 1.2 x the model
    EXPECT_EQ(d.validation.closedLoops, 20); // a quarter of the closed loops
    EXPECT_EQ(d.validation.solves, 400);
    EXPECT_GE(d.validation.coverage, 0.95);
    EXPECT_LT(d.validation.solveMedianError, 0.15);
    EXPECT_NO_THROW(d.validate());
    EXPECT_THROW(profileFromSolves(synthetic(truth, 3, 20, 0.0), SolverKind::Fast, "0123456789abcdef"),
                 std::invalid_argument);
    EXPECT_THROW(fitCosts(synthetic(truth, 1, 5, 0.0)), std::invalid_argument);
}

TEST(Calibration, MeasuringThisMachineTimesEverySolveOfTheDrawnSettings)
{
    const auto model = test::example("pvtol.toml");
    CalibrationOptions o;
    o.settings = 4;
    o.scenariosPerSetting = 2;
    o.maxUpdates = 5;
    int last = 0;
    const std::vector<TimedSolve> s = measureSolves(model, o, [&](int done, int total) {
        EXPECT_EQ(done, last + 1);
        EXPECT_EQ(total, 8);
        last = done;
    });
    EXPECT_EQ(last, 8);
    ASSERT_FALSE(s.empty());
    EXPECT_LE(s.size(), 8u * 5u);
    for (const TimedSolve& t : s) {
        EXPECT_GE(t.loop, 0);
        EXPECT_LT(t.loop, 8);
        EXPECT_GT(t.seconds, 0.0);
        EXPECT_GE(t.work.iterations, 1);
        EXPECT_EQ(t.work.subSteps % t.work.steps, 0);
        EXPECT_GE(t.work.factorisations, 1);
    }
}

DeviceProfile aProfile()
{
    DeviceProfile d;
    d.name = "bench \"rig\"";
    d.processor = "ARM Cortex-A53";
    d.date = "2026-12-16T10:00:00Z";
    d.source = "times from rig.csv";
    d.solver = SolverKind::Fast;
    d.modelHash = "00ff00ff00ff00ff";
    d.costs = knownCosts();
    d.costs.perSolve = 1.0 / 3.0 * 1e-5;
    d.margin = 1.2345678901234567;
    d.validation.solves = 10;
    d.validation.closedLoops = 2;
    d.validation.coverage = 1.0;
    d.validation.worstRatioMax = 1.1;
    return d;
}

TEST(ProfileFile, RoundTripsExactly)
{
    const DeviceProfile d = aProfile();
    const std::string text = profileToToml(d);
    EXPECT_NE(text.find("# mpctuner device profile"), std::string::npos);
    EXPECT_EQ(readProfile(text, "rig.toml"), d);
}

std::string refusal(const std::string& text)
{
    try {
        readProfile(text, "rig.toml");
    } catch (const ProfileError& e) {
        return e.what();
    }
    return "accepted";
}

/// The line of `text` that starts with `key`, replaced by `line` (empty: removed).
std::string edit(std::string text, const std::string& key, const std::string& line)
{
    const size_t at = text.find("\n" + key + " ");
    EXPECT_NE(at, std::string::npos) << key;
    const size_t end = text.find('\n', at + 1);
    text.replace(at + 1, end - at - 1 + (line.empty() ? 1 : 0), line);
    return text;
}

int lineOf(const std::string& text, const std::string& key)
{
    const size_t at = text.find("\n" + key + " ");
    return 2 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

TEST(ProfileFile, AProfileWrittenBeforeTheQpStepCostChargesNothingForIt)
{
    DeviceProfile d = aProfile();
    d.costs.perQpStepNz2 = 2.5e-9;
    const std::string text = profileToToml(d);
    EXPECT_EQ(readProfile(text, "rig.toml").costs.perQpStepNz2, 2.5e-9);
    const size_t at = text.find("\nper_qp_step_nz2 ");
    ASSERT_NE(at, std::string::npos);
    std::string older = text;
    older.erase(at + 1, text.find('\n', at + 1) - at);
    const DeviceProfile back = readProfile(older, "rig.toml");
    EXPECT_EQ(back.costs.perQpStepNz2, 0.0);
    EXPECT_EQ(back.costs.perSolveNz2, d.costs.perSolveNz2);
    // Present, it is checked like every other cost.
    std::string bad = text;
    bad.replace(at + 1, text.find('\n', at + 1) - at - 1, "per_qp_step_nz2 = -1");
    EXPECT_EQ(refusal(bad), "rig.toml:" + std::to_string(lineOf(text, "per_qp_step_nz2")) +
                                ":19: costs.per_qp_step_nz2: must be a time in [0, 1000] s, got -1");
}

TEST(ProfileFile, BadProfilesAreRefusedNamingTheFileLineAndField)
{
    const std::string good = profileToToml(aProfile());
    const int solveLine = lineOf(good, "per_solve");
    EXPECT_EQ(refusal(edit(good, "per_solve", "per_solve = -1e-6")),
              "rig.toml:" + std::to_string(solveLine) +
                  ":13: costs.per_solve: must be a time in [0, 1000] s, got -1e-06");
    EXPECT_NE(refusal(edit(good, "per_solve", "")).find("costs.per_solve: missing"), std::string::npos);
    EXPECT_EQ(refusal(edit(good, "per_solve", "per_solve = \"fast\"")),
              "rig.toml:" + std::to_string(solveLine) + ":13: costs.per_solve: expected a number");
    EXPECT_EQ(refusal(edit(good, "per_solve", "per_solve = nan")),
              "rig.toml:" + std::to_string(solveLine) + ":13: costs.per_solve: must be a time in [0, 1000] s, got nan");
    EXPECT_EQ(refusal(edit(good, "margin", "margin = 0.5")),
              "rig.toml:" + std::to_string(lineOf(good, "margin")) + ":10: margin: must be in [1, 1000], got 0.5");
    EXPECT_NE(refusal(edit(good, "solver", "solver = \"osqp\"")).find("solver: unknown solver 'osqp' (ipopt or fast)"),
              std::string::npos);
    EXPECT_NE(refusal(edit(good, "model_hash", "model_hash = \"xyz\"")).find("model_hash: expected 16 hexadecimal"),
              std::string::npos);
    EXPECT_NE(
        refusal(edit(good, "per_solve", "per_solve = 1e-6\nper_flop = 1e-12")).find("costs.per_flop: unknown key"),
        std::string::npos);
    EXPECT_EQ(refusal("name = \"x\"\nmargin = ["),
              "rig.toml:3:1: TOML syntax: value having invalid format appeared in an array");
    EXPECT_NE(refusal(std::string(2u << 20, '#')).find("a device profile is a few hundred bytes"), std::string::npos);
    EXPECT_EQ(refusal("name = \"x\"\nprocessor = '''\xff'''\n"),
              "rig.toml:2:16: document: invalid UTF-8 (a TOML document is UTF-8 text)");
    EXPECT_THROW(readProfileFile("/nonexistent/rig.toml"), ProfileError);
}

TEST(DeviceProfiles, AProfileMustFitTheStudysSolverAndModel)
{
    const auto model = test::example("pvtol.toml");
    DeviceProfile d = aProfile();
    d.modelHash = model->model().hash();
    StudyOptions o;
    o.eval.clock = ClockKind::Model;
    o.eval.solverKind = SolverKind::Ipopt;
    o.eval.devices = {d}; // the fast solver's
    try {
        o.validate();
        ADD_FAILURE() << "another solver's profile accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("none for the solver ipopt"), std::string::npos) << e.what();
    }
    o.eval.solverKind = SolverKind::Fast;
    EXPECT_NO_THROW(o.validate());
    o.eval.clock = ClockKind::Cpu;
    EXPECT_THROW(o.validate(), std::invalid_argument); // a profile is a model clock
    o.eval.clock = ClockKind::Model;
    o.eval.devices = {d, d};
    EXPECT_THROW(o.validate(), std::invalid_argument); // two for one solver
    o.eval.devices = {d};
    o.eval.devices[0].modelHash = "0123456789abcdef";
    try {
        o.eval.checkDevices(model->model().hash());
        ADD_FAILURE() << "another model's profile accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("calibrated for another model"), std::string::npos) << e.what();
    }
}

TEST(DeviceProfiles, TheModelHashFollowsWhatTheOcpComputesNotTheLayout)
{
    const std::string body = "[variables]\nx = [\"a\"]\nu = [\"v\"]\n[controls]\nmin = [-1]\nmax = [1]\nnominal = [0]\n"
                             "[ode]\na = \"v - a\"\n[cost]\nstage = \"a^2\"\nterminal = \"a^2\"\n"
                             "[scenario.x0]\na = \"uniform(-1, 1)\"\n";
    const std::string h = test::compileText(test::document(body))->model().hash();
    EXPECT_EQ(h.size(), 16u);
    EXPECT_EQ(test::compileText(test::document("# a comment\n" + body))->model().hash(), h);
    std::string other = body;
    other.replace(other.find("v - a"), 5, "v - 2*a");
    EXPECT_NE(test::compileText(test::document(other))->model().hash(), h);
    std::string bounds = body;
    bounds.replace(bounds.find("max = [1]"), 9, "max = [2]");
    EXPECT_NE(test::compileText(test::document(bounds))->model().hash(), h);
}

TEST(TimesCsv, ReadsWhatItWritesAndColumnsInAnyOrder)
{
    const std::vector<TimedSolve> s = synthetic(knownCosts(), 3, 4, 0.1);
    EXPECT_EQ(readTimesCsv(timesToCsv(s), "t.csv").size(), s.size());
    const std::vector<TimedSolve> back = readTimesCsv(timesToCsv(s), "t.csv");
    for (size_t i = 0; i < s.size(); ++i) {
        EXPECT_EQ(back[i].work, s[i].work);
        EXPECT_EQ(back[i].loop, s[i].loop);
        EXPECT_NEAR(back[i].seconds, s[i].seconds, 1e-8 * s[i].seconds);
    }
    const auto r = readTimesCsv("# from the rig\nseconds, u0, nz,loop,iterations,cost_evaluations,gradient_evaluations,"
                                "hessian_evaluations,sub_steps,steps,factorisations\r\n"
                                "0.001, 0.5, 12, 3, 4, 5, 1, 5, 20, 10, 6\r\n",
                                "rig.csv");
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].loop, 3);
    EXPECT_EQ(r[0].work, (SolveWork{4, 5, 1, 5, 20, 10, 12, 6})); // no qp_steps column (older files): 0
    EXPECT_EQ(r[0].seconds, 0.001);
    const auto q = readTimesCsv("qp_steps,seconds,nz,loop,iterations,cost_evaluations,gradient_evaluations,"
                                "hessian_evaluations,sub_steps,steps,factorisations\n"
                                "17,0.002,12,3,4,5,1,5,20,10,6\n",
                                "rig.csv");
    ASSERT_EQ(q.size(), 1u);
    EXPECT_EQ(q[0].work, (SolveWork{4, 5, 1, 5, 20, 10, 12, 6, 17}));
}

std::string csvRefusal(const std::string& text)
{
    try {
        readTimesCsv(text, "rig.csv");
    } catch (const TimesCsvError& e) {
        return e.what();
    }
    return "accepted";
}

TEST(TimesCsv, AMalformedFileGetsLineAndColumn)
{
    const std::string header = "loop,iterations,cost_evaluations,gradient_evaluations,hessian_evaluations,sub_steps,"
                               "steps,nz,factorisations,seconds\n";
    EXPECT_EQ(csvRefusal(header + "0,4,5,1,5,20,10,12,6,0.001\n0,4,5,1,5,20,10,12,6,abc\n"),
              "rig.csv:3:22: column 'seconds': expected a number, got 'abc'");
    EXPECT_EQ(csvRefusal(header + "0,4,5,1,5,20,10,12,6\n"), "rig.csv:2:20: 9 fields, the header has 10");
    EXPECT_EQ(csvRefusal(header + "0,-4,5,1,5,20,10,12,6,0.001\n"),
              "rig.csv:2:3: column 'iterations': expected a count >= 0, got '-4'");
    EXPECT_EQ(csvRefusal(header + "0,4.5,5,1,5,20,10,12,6,0.001\n"),
              "rig.csv:2:3: column 'iterations': expected a count >= 0, got '4.5'");
    EXPECT_EQ(csvRefusal(header + "0,4,5,1,5,20,10,12,6,inf\n"),
              "rig.csv:2:22: column 'seconds': expected a number, got 'inf'");
    EXPECT_NE(csvRefusal("loop,iterations,seconds\n0,1,0.1\n")
                  .find("rig.csv:1:1: the header has no column "
                        "'cost_evaluations'"),
              std::string::npos);
    EXPECT_EQ(csvRefusal(header), "rig.csv:1:1: no solves after the header");
    EXPECT_EQ(csvRefusal(""), "rig.csv:1:1: no header line");
}

} // namespace
} // namespace mpct

namespace mpct {
namespace {

TEST(ProfileFile, TheShippedProfilesReadAndFitTheirExamples)
{
    for (const char* ex : {"pvtol", "cstr"})
        for (const char* solver : {"fast", "ipopt"}) {
            const std::string path =
                std::string(MPCT_SOURCE_DIR) + "/resources/devices/" + ex + "." + solver + ".device.toml";
            const DeviceProfile d = readProfileFile(path);
            EXPECT_EQ(toString(d.solver), std::string(solver)) << path;
            EXPECT_EQ(d.modelHash, test::example(std::string(ex) + ".toml")->model().hash()) << path;
            EXPECT_GE(d.validation.coverage, 0.95) << path;
            EXPECT_LE(d.validation.solveMedianError, 0.10) << path;
        }
}

} // namespace
} // namespace mpct
