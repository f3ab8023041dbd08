// Problem documents: valid examples load, malformed ones give the expected message at the
// expected line:col, and load -> save -> load is the identity.
#include "problem/ProblemReader.h"
#include "model/Model.h"
#include "problem/NonFinite.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <tuple>

using namespace mpct;

namespace {

const std::vector<std::string> kBase = {
    R"~(name = "pendulum")~",                   // 1
    R"~(tau = 0.05)~",                          // 2
    R"~([variables])~",                         // 3
    R"~(x = ["th", "om"])~",                    // 4
    R"~(u = ["T"])~",                           // 5
    R"~(p = ["g"])~",                           // 6
    R"~(q = ["th_ref"])~",                      // 7
    R"~([controls])~",                          // 8
    R"~(min = [-2])~",                          // 9
    R"~(max = [2])~",                           // 10
    R"~([let])~",                               // 11
    R"~(e = "th - th_ref")~",                   // 12
    R"~([ode])~",                               // 13
    R"~(th = "om")~",                           // 14
    R"~(om = "-g*sin(th) + T")~",               // 15
    R"~([constraints])~",                       // 16
    R"~(speed = "om/4 - 1")~",                  // 17
    R"~([cost])~",                              // 18
    R"~(stage = "e^2 + 0.1*om^2 + 0.01*T^2")~", // 19
    R"~(terminal = "10*e^2")~",                 // 20
    R"~([scenario.x0])~",                       // 21
    R"~(th = "uniform(-1, 1)")~",               // 22
    R"~(om = 0)~",                              // 23
    R"~([scenario.p])~",                        // 24
    R"~(g = "relative_normal(9.81, 0.1)")~",    // 25
    R"~([scenario.q])~",                        // 26
    R"~(th_ref = 0)~",                          // 27
};

std::string join(const std::vector<std::string>& lines)
{
    std::string s;
    for (const auto& l : lines)
        s += l + "\n";
    return s;
}

/// Replaces the last line: a set-point for th, then the [settle] section from line 31.
const std::string kSettle = "th_ref = 0\n[setpoints]\nth = \"th_ref\"\n[settle]\n";

struct Case {
    int line;                ///< line of kBase to replace
    std::string replacement; ///< may hold "\n" to insert lines
    int expectLine;          ///< where the error must be reported
    std::string at;          ///< the error column is where the last occurrence of this text starts
    std::string message;     ///< fragment of the expected message
};

const std::string kStates = "th_ref = 0\n[states]\n";
/// The last line replaced: noise of th (line 29), then a [settle] band around th's set-point (line 33).
const std::string kNoise =
    "th_ref = 0\n[scenario.noise]\nth = \"normal(0, 0.05)\"\n[setpoints]\nth = \"th_ref\"\n[settle]\n";
const std::string kSteps = "th_ref = 0\n[scenario.q_steps]\n";
const std::string kForce = "th_ref = 0\n[scenario.d]\n";
const std::string kMoves = "th_ref = 0\n[moves]\n";

const std::vector<Case> kCases = {
    {2, "tau = -0.05", 2, "-0.05", "tau: the sampling period must be in [1e-06, 10000] s"},
    {2, "tau = nan", 2, "nan", "tau: number must be finite"},
    {2, "tua = 0.05", 2, "0.05", "tua: unknown key"},
    {10, "max = [-3]", 9, "-2", "lower bound -2 of 'T' is above its upper bound -3"},
    {9, "min = [-2, 0]", 9, "[-2", "controls.min: expected 1 numbers (one per control), got 2"},
    {5, R"~(u = ["T", "th"])~", 5, R"~(th"])~", "duplicate name 'th' (already declared at line 4)"},
    {5, R"~(u = ["sin"])~", 5, R"~(sin")~", "'sin' is reserved"},
    {5, R"~(u = ["2T"])~", 5, R"~(2T")~", "'2T' is not a valid name"},
    {15, R"~(oom = "-g*sin(th) + T")~", 15, R"~("-g)~", "ode.oom: 'oom' is not a state"},
    {15, R"~(om = "-g*sin(thx) + T")~", 15, "thx", "ode.om: unknown name 'thx'"},
    {15, R"~(om = "-g*sin(th) T")~", 15, "T\"", "ode.om: unexpected 'T' after a complete expression"},
    {15, R"~(om = "-g*sine(th) + T")~", 15, "sine", "ode.om: unknown function 'sine'"},
    {15, R"~(om = "-g*sin(th, T)")~", 15, "sin", "function 'sin' takes 1 argument, got 2"},
    {15, R"~(om = "-g*sin(th) + th_ref")~", 15, "th_ref",
     "'th_ref' is a task parameter (q); the ODE may depend on x, u, p and d only"},
    {15, R"~(om = "e + T")~", 15, "e +", "helper 'e' depends on a task parameter (q)"},
    {20, R"~(terminal = "10*e^2 + T")~", 20, "T\"",
     "cost.terminal: 'T' is a control (u); the terminal penalty may depend on x, p and q only"},
    {19, R"~(stage = "e^2 # + om")~", 19, "#", "cost.stage: unexpected character '#'"},
    {19, R"~(stage = "e^2 + (om")~", 19, "\"", "expected ')' to close '('"},
    {12, "e = \"th - th_ref + k\"\nk = \"2\"", 12, "k\"", "helper 'k' is defined later (line 13)"},
    {22, R"~(th = "uniform(1, -1)")~", 22, "uniform", "uniform(lo, hi) needs lo <= hi"},
    {22, R"~(th = "unifrom(-1, 1)")~", 22, "unifrom", "unknown distribution 'unifrom'"},
    {22, R"~(th = "uniform(-1)")~", 22, "uniform", "uniform takes 2 arguments, got 1"},
    {22, R"~(th = "uniform(-1, x)")~", 22, "x)", "'x' is not a constant"},
    {25, R"~(g = "normal(9.81, -1)")~", 25, "normal", "standard deviation >= 0, got -1"},
    {23, R"~(omega = 0)~", 23, "0", "scenario.x0.omega: 'omega' is not a component of x0"},
    {19, R"~(stage = "e^2)~", 19, "", "TOML syntax"},
    // [settle], after a set-point for th (lines 28-29): the band is around a set-point
    {27, kSettle + "tolerance = { om = 0.1 }", 31, "0.1", "settle.tolerance.om: 'om' has no set-point"},
    {27, kSettle + "tolerance = { th = -0.1 }", 31, "-0.1", "settle.tolerance.th: a tolerance must be > 0"},
    {27, kSettle + "tolerance = { thx = 0.1 }", 31, "0.1", "settle.tolerance.thx: 'thx' is not a state"},
    {27, kSettle + "tolerance = 0.1", 31, "0.1", "settle.tolerance: expected a table of states"},
    {27, kSettle + "T_max = 1e9", 31, "1e9", "settle.T_max: must be in (0, 5000] s (at most 100000 tau), got 1e+09"},
    {27, kSettle + "T_max = 2\ndwell = 3", 32, "3", "settle.dwell: must be in (0, T_max] s, got 3"},
    {27, kSettle + "rest = 2", 31, "2", "settle.rest: must be in (0, 1], got 2"},
    {27, kSettle + "T_max = 0.01", 31, "0.01", "settle.T_max: must be at least one tau (0.05 s), got 0.01"},
    {27, kSettle + "wait = 3", 31, "3", "settle.wait: unknown key"},
    // [states]: bounds of states (line 29), soft constraints after the document's own
    {27, kStates + "om = { min = 2, max = 1 }", 29, "2",
     "states.om.min: lower bound 2 of 'om' is above its upper bound 1"},
    {27, kStates + "omega = { max = 1 }", 29, "{", "states.omega: 'omega' is not a state"},
    {27, kStates + "om = { max = \"th_ref\" }", 29, "\"th_ref\"",
     "states.om.max: give states.om.scale (the state's unit per 100 % violation): the bound is an expression"},
    {27, kStates + "om = { max = 0 }", 29, "0", "the bound is 0, so its magnitude cannot be the scale"},
    {27, kStates + "om = { max = \"th\", scale = 1 }", 29, "th\"",
     "'th' is a state (x); a state bound may depend on p and q only"},
    {27, kStates + "om = { max = 1, scale = -1 }", 29, "-1", "states.om.scale: must be > 0"},
    {27, kStates + "om = { max = 1, step = 1 }", 29, "1 }", "states.om.step: unknown key"},
    {27, kStates + "om = { scale = 1 }", 29, "{", "states.om: declares no bound"},
    {27, kStates + "om = 3", 29, "3", "states.om: expected a table of bounds"},
    // [moves]: weights, rate limits and the first u_prev (line 29)
    {27, kMoves + "weight = [-1]", 29, "-1", "moves.weight[1]: a weight of 'T''s moves must be >= 0, got -1"},
    {27, kMoves + "weight = [1, 2]", 29, "[", "moves.weight: expected 1 numbers (one per control), got 2"},
    {27, kMoves + "rate_max = [0]", 29, "0",
     "moves.rate_max[1]: the rate limit of 'T' must be > 0 (per s; inf for none)"},
    {27, kMoves + "rate_max = [-inf]", 29, "-inf", "moves.rate_max[1]: number must be finite"},
    {27, kMoves + "initial = [3]", 29, "3", "moves.initial[1]: 3 is outside [min, max] of 'T'"},
    {27, kMoves + "delta = 1", 29, "1", "moves.delta: unknown key"},
    {19, R"~(stage = "e^2 + du_T^2")~", 19, "du_T", "unknown name 'du_T' (an expression sees u, not its moves"},
    {20, R"~(terminal = "10*e^2 + u_prev")~", 20, "u_prev", "unknown name 'u_prev' (an expression sees u"},
    {20, R"~(terminal = "10*e^2 + T_prev")~", 20, "T_prev", "[moves] with weight and rate_max"},
    // the scenarios' signals: noise (line 29), set-point steps and disturbances (line 29)
    {27, kNoise + "tolerance = { th = 0.05 }", 33, "0.05",
     "settle.tolerance.th: the band (0.05) is narrower than the measurement noise of 'th' (normal(0, 0.05), "
     "which reaches 0.1)"},
    {27, "th_ref = 0\n[scenario.noise]\nth = \"relative_normal(0, 0.05)\"", 29, "\"relative",
     "measurement noise is additive"},
    {27, "th_ref = 0\n[scenario.noise]\nomega = 0.1", 29, "0.1", "scenario.noise.omega: 'omega' is not a state"},
    {27, kSteps + "at = \"normal(3, 1)\"\nth_ref = 1", 29, "\"normal",
     "scenario.q_steps.at: the time from one step to the next must be at least 0.05 s whatever is drawn"},
    {27, kSteps + "at = 3\ng = 1", 30, "1", "scenario.q_steps.g: 'g' is not a task parameter"},
    {27, kSteps + "at = 3\ncount = 0\nth_ref = 1", 30, "0", "scenario.q_steps.count: the number of steps must be"},
    {27, kSteps + "count = 2", 28, "", "scenario.q_steps.at: missing"},
    {6, R"~(p = ["g"]
d = ["F"])~",
     22, "", "scenario.d: missing section [scenario.d]"},
    {27, kForce + "th = { signal = \"step\", at = 1, size = 1 }", 29, "{", "scenario.d.th: 'th' is not a disturbance"},
};

} // namespace

TEST(ProblemReader, BaseDocumentIsValid)
{
    ReadResult r = readProblem(join(kBase), "base.toml");
    ASSERT_TRUE(r.problem) << (r.errors.empty() ? "" : r.errors[0].str());
    EXPECT_EQ(r.problem->nx(), 2);
    EXPECT_EQ(r.problem->nc(), 1);
    EXPECT_EQ(r.problem->x0[0].kind, Distribution::Kind::Uniform);
    EXPECT_EQ(r.problem->pDist[0].kind, Distribution::Kind::RelativeNormal);
    EXPECT_DOUBLE_EQ(r.problem->nominalP()[0], 9.81);
}

TEST(ProblemReader, MalformedDocumentsReportFieldAndPlace)
{
    EXPECT_GE(kCases.size(), 15u);
    for (const Case& c : kCases) {
        std::vector<std::string> lines = kBase;
        lines[static_cast<size_t>(c.line - 1)] = c.replacement;
        const std::string text = join(lines);
        ReadResult r = readProblem(text, "bad.toml");
        ASSERT_FALSE(r.problem) << c.replacement;
        ASSERT_FALSE(r.errors.empty());
        // The line as it stands in the document, to find the expected column.
        std::istringstream is(text);
        std::string line;
        for (int i = 0; i < c.expectLine; ++i)
            std::getline(is, line);
        bool found = false;
        for (const auto& e : r.errors) {
            if (e.message.find(c.message) == std::string::npos)
                continue;
            found = true;
            EXPECT_EQ(e.file, "bad.toml");
            EXPECT_EQ(e.pos.line, c.expectLine) << e.str();
            if (!c.at.empty()) {
                const auto col = line.rfind(c.at);
                ASSERT_NE(col, std::string::npos) << c.at;
                EXPECT_EQ(e.pos.column, static_cast<int>(col) + 1) << e.str();
            }
            EXPECT_EQ(e.str().rfind("bad.toml:" + std::to_string(c.expectLine) + ":", 0), 0u) << e.str();
        }
        std::string all;
        for (const auto& e : r.errors)
            all += e.str() + "\n";
        EXPECT_TRUE(found) << "replacing line " << c.line << " with `" << c.replacement << "`: expected '" << c.message
                           << "', got\n"
                           << all;
    }
}

TEST(ProblemReader, ADisturbanceEntersTheOdeAndNothingTheControllerWeighs)
{
    std::vector<std::string> lines = kBase;
    lines[6] = "q = [\"th_ref\"]\nd = [\"F\"]";
    lines[14] = "om = \"-g*sin(th) + T + F\"";
    lines[26] =
        "th_ref = 0\n[scenario.d]\nF = { signal = \"step\", at = \"uniform(1, 2)\", size = 0.5, nominal = 0.1 }";
    ReadResult r = readProblem(join(lines), "ok.toml");
    ASSERT_TRUE(r.problem) << r.errors.at(0).str();
    ASSERT_EQ(r.problem->d, std::vector<std::string>{"F"});
    EXPECT_EQ(r.problem->disturbances[0].kind, Disturbance::Kind::Step);
    EXPECT_EQ(r.problem->nominalD(), std::vector<double>{0.1});
    EXPECT_TRUE(r.problem->hasSignals());
    // the model's parameter block: g, then F; the hash knows the disturbance and its nominal value
    const auto model = Model::compile(*r.problem);
    EXPECT_EQ(model->np(), 2);
    lines[26] =
        "th_ref = 0\n[scenario.d]\nF = { signal = \"step\", at = \"uniform(1, 2)\", size = 0.5, nominal = 0.2 }";
    EXPECT_NE(Model::compile(*readProblem(join(lines), "ok.toml").problem)->hash(), model->hash());

    lines[18] = "stage = \"e^2 + F\"";
    r = readProblem(join(lines), "bad.toml");
    ASSERT_FALSE(r.problem);
    EXPECT_NE(r.errors[0].str().find("bad.toml:20:"), std::string::npos) << r.errors[0].str();
    EXPECT_NE(r.errors[0].message.find("'F' is a disturbance (d)"), std::string::npos) << r.errors[0].str();
}

TEST(ProblemReader, MissingPiecesAreNamed)
{
    std::vector<std::string> lines = kBase;
    lines[14] = "# om has no equation";
    ReadResult r = readProblem(join(lines), "bad.toml");
    ASSERT_FALSE(r.problem);
    EXPECT_NE(r.errors[0].message.find(
                  "ode: no equation for state 'om' (the ODE needs one expression per state: 2 expected, 1 given)"),
              std::string::npos)
        << r.errors[0].str();

    lines = kBase;
    lines[26] = "# th_ref not drawn";
    r = readProblem(join(lines), "bad.toml");
    ASSERT_FALSE(r.problem);
    EXPECT_NE(r.errors[0].message.find("scenario.q: no distribution for 'th_ref'"), std::string::npos)
        << r.errors[0].str();

    r = readProblemFile("/nonexistent/problem.toml");
    ASSERT_FALSE(r.problem);
    EXPECT_NE(r.errors[0].message.find("no such file"), std::string::npos) << r.errors[0].str();
}

TEST(ProblemReader, InvalidUtf8IsRefusedWhereItIs)
{
    EXPECT_EQ(invalidUtf8Offset("ab\xc3\xa9 \xf0\x9f\x98\x80"), std::string::npos); // é and an emoji
    EXPECT_EQ(invalidUtf8Offset("\xc0\x80"), 0u);                                   // overlong
    EXPECT_EQ(invalidUtf8Offset("ab\xed\xa0\x80"), 2u);                             // a surrogate
    EXPECT_EQ(invalidUtf8Offset("\xf4\x90\x80\x80"), 0u);                           // beyond U+10FFFF
    EXPECT_EQ(invalidUtf8Offset("x\xe2\x82"), 1u);                                  // cut short
    EXPECT_EQ(invalidUtf8Offset("x\x80"), 1u);                                      // a lone continuation
    // Inside a multi-line literal string, toml11 3.7 read past its buffer to report it (the
    // fuzzer's find): the reader refuses it first, at its position.
    std::vector<std::string> lines = kBase;
    lines[0] = "name = \"x\"";
    lines.insert(lines.begin() + 1, "description = '''caf\xf3'''");
    const ReadResult r = readProblem(join(lines), "bad.toml");
    ASSERT_FALSE(r.problem);
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0].str(), "bad.toml:2:21: document: invalid UTF-8 (a TOML document is UTF-8 text)");
}

TEST(ProblemReader, EveryShippedExampleLoads)
{
    for (const char* name : {"pvtol.toml", "pvtol_deployed.toml", "cstr.toml", "cstr_hours.toml", "cartpole.toml",
                             "car.toml", "thermal.toml"}) {
        ReadResult a = readProblemFile(std::string(MPCT_SOURCE_DIR) + "/resources/examples/" + name);
        ASSERT_TRUE(a.problem) << a.errors.at(0).str();
        EXPECT_FALSE(a.problem->name.empty()) << name;
    }
}

TEST(ProblemReader, TheSettleSectionIsRead)
{
    std::vector<std::string> lines = kBase;
    lines.back() = kSettle + "T_max = 12.5\ndwell = 0.75\nrest = 0.01\ntolerance = { th = 0.02 }";
    const ReadResult a = readProblem(join(lines), "settle.toml");
    ASSERT_TRUE(a.problem) << a.errors.at(0).str();
    const SettleSpec& s = a.problem->settle;
    EXPECT_EQ(s.tMax, 12.5);
    EXPECT_EQ(s.dwell, 0.75);
    EXPECT_EQ(s.rest, 0.01);
    EXPECT_EQ(s.tolerances, (std::vector<SettleSpec::Tolerance>{{"th", 0.02}}));
    EXPECT_EQ(a.problem->settleTMax(), 12.5);
    // Without the section: at rest, by 500 tau.
    const ReadResult base = readProblem(join(kBase), "base.toml");
    ASSERT_TRUE(base.problem);
    EXPECT_TRUE(base.problem->settle.tolerances.empty());
    EXPECT_DOUBLE_EQ(base.problem->settleTMax(), 500 * 0.05);
}

TEST(ProblemReader, TheTimeUnitIsReadCheckedAndWrittenBack)
{
    // Seconds unless the document says otherwise.
    const ReadResult base = readProblem(join(kBase), "base.toml");
    ASSERT_TRUE(base.problem);
    EXPECT_EQ(base.problem->timeUnit, TimeUnit::Seconds);
    for (const auto& [text, unit, seconds] :
         {std::tuple{"\"h\"", TimeUnit::Hours, 3600.0}, std::tuple{"\"min\"", TimeUnit::Minutes, 60.0},
          std::tuple{"\"s\"", TimeUnit::Seconds, 1.0}}) {
        std::vector<std::string> lines = kBase;
        lines[1] = std::string("time_unit = ") + text + "\ntau = 0.05";
        const ReadResult a = readProblem(join(lines), "unit.toml");
        ASSERT_TRUE(a.problem) << a.errors.at(0).str();
        EXPECT_EQ(a.problem->timeUnit, unit);
        EXPECT_EQ(a.problem->secondsPerTimeUnit(), seconds);
    }
    // An unknown unit, or a number, at its place; the other limits say the unit.
    for (const char* bad : {"\"days\"", "3600"}) {
        std::vector<std::string> lines = kBase;
        lines[1] = std::string("time_unit = ") + bad + "\ntau = 0.05";
        const ReadResult r = readProblem(join(lines), "unit.toml");
        ASSERT_FALSE(r.problem);
        EXPECT_EQ(r.errors.at(0).pos.line, 2) << r.errors[0].str();
        EXPECT_EQ(r.errors[0].pos.column, 13) << r.errors[0].str();
        EXPECT_NE(r.errors[0].message.find("time_unit: expected \"s\", \"min\" or \"h\""), std::string::npos)
            << r.errors[0].str();
    }
    std::vector<std::string> lines = kBase;
    lines[1] = "time_unit = \"h\"\ntau = 1e9";
    const ReadResult r = readProblem(join(lines), "unit.toml");
    ASSERT_FALSE(r.problem);
    EXPECT_NE(r.errors.at(0).message.find("] h, got"), std::string::npos) << r.errors[0].str();
}

TEST(ProblemReader, StateBoundsAndMovesAreRead)
{
    std::vector<std::string> lines = kBase;
    lines[26] = "th_ref = 0\n[states]\nom = { min = -3, max = \"2*g\", scale = 0.5 }\nth = { max = 1.5 }\n"
                "[moves]\nweight = [0.25]\nrate_max = [inf]\ninitial = [0.5]";
    const ReadResult r = readProblem(join(lines), "bounds.toml");
    ASSERT_TRUE(r.problem) << r.errors.at(0).str();
    const Problem& p = *r.problem;
    // The document's constraint, then one per bound, in the document's order.
    ASSERT_EQ(p.nc(), 4);
    EXPECT_EQ(p.boundConstraints(), 3);
    EXPECT_EQ(p.constraints[0].name, "speed");
    EXPECT_EQ(p.constraints[1].name, "om.min");
    EXPECT_EQ(p.constraints[2].name, "om.max");
    EXPECT_EQ(p.constraints[3].name, "th.max");
    EXPECT_EQ(p.constraints[1].expr.pos.line, 29);
    // Their values: (min - x) / scale and (x - max) / scale, the scale defaulting to |bound|.
    const auto model = Model::compile(p);
    std::vector<double> in{0.9, -4.0, 0.0, 9.81, 0.0}, c(4), work(static_cast<size_t>(model->workSize()));
    model->constraints().eval(in.data(), c.data(), work.data());
    EXPECT_DOUBLE_EQ(c[1], (-3 - -4.0) / 0.5);
    EXPECT_DOUBLE_EQ(c[2], (-4.0 - 2 * 9.81) / 0.5);
    EXPECT_DOUBLE_EQ(c[3], (0.9 - 1.5) / 1.5);
    EXPECT_TRUE(p.moves.any());
    EXPECT_EQ(p.moves.weight, std::vector<double>{0.25});
    EXPECT_TRUE(std::isinf(p.moves.rateMax.at(0)));
    EXPECT_EQ(p.firstUPrev(), std::vector<double>{0.5});
    // The moves' weights change what the OCP computes, so the model's hash; u_prev's start does not.
    Problem heavier = p, elsewhere = p;
    heavier.moves.weight = {1.0};
    elsewhere.moves.initial = std::vector<double>{0.0};
    EXPECT_NE(modelHash(heavier), modelHash(p));
    EXPECT_EQ(modelHash(elsewhere), modelHash(p));
    // Without [moves], u_prev starts at the nominal control (here mid-bounds).
    const ReadResult base = readProblem(join(kBase), "base.toml");
    ASSERT_TRUE(base.problem);
    EXPECT_FALSE(base.problem->moves.any());
    EXPECT_EQ(base.problem->firstUPrev(), std::vector<double>{0.0});
}

TEST(ProblemReader, PvtolMatchesThePaper)
{
    ReadResult r = readProblemFile(std::string(MPCT_SOURCE_DIR) + "/resources/examples/pvtol.toml");
    ASSERT_TRUE(r.problem);
    const Problem& p = *r.problem;
    EXPECT_EQ(p.nx(), 6);
    EXPECT_EQ(p.nu(), 2);
    EXPECT_EQ(p.np(), 2);
    EXPECT_EQ(p.nq(), 4);
    EXPECT_EQ(p.nc(), 4);
    EXPECT_DOUBLE_EQ(p.tau, 0.02);
    EXPECT_EQ(p.uMin, (std::vector<double>{-50, -50}));
    EXPECT_EQ(*p.uNom, (std::vector<double>{1, 0}));
    EXPECT_NEAR(p.x0[2].b, 0.8 * M_PI, 1e-15);
    EXPECT_DOUBLE_EQ(p.qDist[3].a, M_PI);
}

TEST(NonFinite, TheOperationThatIsNotFiniteIsNamedWithItsExpressionAndPlace)
{
    auto problemWith = [](const std::string& let, const std::string& stage) {
        std::vector<std::string> lines = kBase;
        lines[11] = let;
        lines[18] = "stage = \"" + stage + "\"";
        const ReadResult r = readProblem(join(lines), "nf.toml");
        EXPECT_TRUE(r.problem) << r.errors.at(0).str();
        return *r.problem;
    };
    // x = (th, om), u = T, p = g, q = th_ref
    auto why = [&](const std::string& let, const std::string& stage, double th) {
        return explainNonFinite(problemWith(let, stage), {th, 0.5}, {0.25}, {9.81}, {}, {0.0});
    };
    EXPECT_EQ(why("e = \"th - th_ref\"", "sqrt(max(th, 0)) + T^2", 0.0),
              "cost.stage: sqrt(max(th, 0)) at 0: the derivative of sqrt at 0 is not finite (where th = 0, om = 0.5, "
              "T = 0.25)");
    EXPECT_EQ(why("e = \"th - th_ref\"", "log(th) + e^2", 0.0),
              "cost.stage: log(th) at 0: its value is not finite (where th = 0, om = 0.5, T = 0.25)");
    EXPECT_NE(why("e = \"1/(th - th_ref)\"", "e^2", 0.0).find("let.e: 1/(th - th_ref) at (1, 0): a division by 0"),
              std::string::npos);
    EXPECT_NE(why("e = \"th - th_ref\"", "asin(th) + e^2", 1.0).find("the derivative of asin at 1 is not finite"),
              std::string::npos);
    EXPECT_NE(why("e = \"th - th_ref\"", "th^0.5 + e^2", 0.0).find("the derivative of x^0.5 at x = 0 is not finite"),
              std::string::npos);
    EXPECT_EQ(why("e = \"th - th_ref\"", "sqrt(max(th, 0)) + T^2", 0.3), "") << "finite there";
}
