// The certified controller as code: a small study with the fast solver, `export --format
// controller`, the directory compiled as a user would (C99, pedantic, warnings as errors), and
// its replay of stored scenarios giving the study's stored u(k) bit for bit.
#include "CliSupport.h"

#include "device/TimesCsv.h"
#include "store/ProjectStore.h"
#include "store/StudyRecord.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

using namespace mpct;
using namespace mpct::test;

namespace {

int shell(const std::string& cmd, std::string* output = nullptr)
{
    const std::string full = cmd + " 2>&1";
    FILE* p = ::popen(full.c_str(), "r");
    if (!p)
        return -1;
    std::string out;
    char buf[4096];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0)
        out.append(buf, n);
    const int status = ::pclose(p);
    if (output)
        *output = out;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string values(const std::vector<double>& v)
{
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) {
        char b[40];
        std::snprintf(b, sizeof b, "%.17g", v[i]);
        s.append(i ? "," : "").append(b);
    }
    return s;
}

std::string slurpFile(const std::string& path)
{
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

/// The rows of a CSV with a header, as column name -> text.
std::vector<std::map<std::string, std::string>> readCsv(const std::string& text)
{
    std::istringstream is(text);
    std::string line;
    std::vector<std::string> names;
    std::vector<std::map<std::string, std::string>> rows;
    auto split = [](const std::string& l) {
        std::vector<std::string> f;
        std::stringstream ss(l);
        std::string c;
        while (std::getline(ss, c, ','))
            f.push_back(c);
        return f;
    };
    if (!std::getline(is, line))
        return rows;
    names = split(line);
    while (std::getline(is, line)) {
        const auto f = split(line);
        std::map<std::string, std::string> r;
        for (size_t i = 0; i < f.size() && i < names.size(); ++i)
            r[names[i]] = f[i];
        rows.push_back(r);
    }
    return rows;
}

/// The controller and replay of `dir` compile without a warning at every optimisation level, with
/// GCC and with Clang (GCC 12 took a row for uninitialised at -O3; Clang warned of unused helpers).
void expectWarningFree(const std::string& dir)
{
    for (const char* cc : {"gcc", "clang"})
        for (const char* level : {"-O0", "-O2", "-O3"})
            for (const char* file : {"mpct_controller.c", "replay.c"}) {
                std::string log;
                EXPECT_EQ(shell(std::string(cc) + " -std=c99 -pedantic -Wall -Wextra -Werror " + level +
                                    " -ffp-contract=off -c -o /dev/null " + dir + "/" + file,
                                &log),
                          0)
                    << cc << " " << level << " " << file << "\n"
                    << log;
            }
}

/// Studies `problem` with the fast solver, exports its best setting as a controller, compiles it
/// and replays up to three stored scenarios; every u(k), iteration count and J_ol must be the
/// study's. The export directory is tmp("controller").
void replayStudy(const std::string& project, long sid, std::vector<std::string>* replayArgs = nullptr);

void exportAndReplay(const std::string& problem, const std::string& studyArgs,
                     std::vector<std::string>* replayArgs = nullptr)
{
    const std::string project = tmp("study.mpcproj");
    std::filesystem::remove(project);
    const Outcome study = run("study " + example(problem.c_str()) + " " + studyArgs + " --project " + project);
    ASSERT_EQ(study.code, 0) << study.out;
    replayStudy(project, 1, replayArgs);
}

/// Exports the best setting of study `sid` as a controller into tmp("controller"), builds it and
/// replays up to three of the study's stored closed loops.
void replayStudy(const std::string& project, long sid, std::vector<std::string>* replayArgs)
{
    const std::string dir = tmp("controller");
    std::filesystem::remove_all(dir);
    const Outcome exported =
        run("export " + project + " --study " + std::to_string(sid) + " --best --format controller --out " + dir);
    EXPECT_EQ(exported.code, 0) << exported.out;
    for (const char* f : {"mpct_controller.h", "mpct_controller.c", "replay.c", "README.md", "Makefile"})
        EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;

    // C99 with every warning an error; then built as the README says, with its Makefile.
    std::string log;
    EXPECT_EQ(shell("cc -std=c99 -pedantic -Wall -Wextra -Werror -O2 -ffp-contract=off -o " + dir + "/replay-strict " +
                        dir + "/replay.c " + dir + "/mpct_controller.c -lm",
                    &log),
              0)
        << log;
    EXPECT_EQ(shell("make -C " + dir + " CC=cc", &log), 0) << log;
    expectWarningFree(dir);

    const auto store = ProjectStore::open(project, ProjectStore::Mode::ReadOnly);
    const StudyRecord record = loadStudy(*store, sid);
    const auto best = admissibleByCost(record.candidates);
    EXPECT_FALSE(best.empty());
    if (best.empty())
        return;
    const Candidate& c = *best.front();
    const auto trajectories = loadTrajectories(*store, record, c.index);
    EXPECT_GE(trajectories.size(), 2u);
    int replayed = 0;
    for (const StoredTrajectory& t : trajectories) {
        if (replayed == 3)
            break;
        ++replayed;
        const Scenario& sc = record.batches[static_cast<size_t>(t.batch)][static_cast<size_t>(t.scenario)];
        std::string out;
        // As many updates as the study ran (in the long run, until the loop had settled).
        const std::string args = " --x0 " + values(sc.x0) + " --p " + values(sc.p) + " --q " + values(sc.q) +
                                 " --loop " + std::to_string(t.scenario) + " --T " +
                                 values({static_cast<double>(t.result.Jol.size()) * c.pi.tauU(record.problem.tau)});
        if (replayArgs)
            replayArgs->push_back(args);
        const std::string cmd = dir + "/replay" + args;
        ASSERT_EQ(shell(cmd, &out), 0) << cmd << "\n" << out.substr(0, 2000);
        const auto rows = readCsv(out);
        if (replayed == 1) {
            // -O2 without the Makefile's other flags: the same controls
            std::string strict;
            ASSERT_EQ(shell(dir + "/replay-strict" + args, &strict), 0) << strict;
            const auto other = readCsv(strict);
            ASSERT_EQ(other.size(), rows.size());
            for (size_t k = 0; k < rows.size(); ++k)
                EXPECT_EQ(other[k].at("u0"), rows[k].at("u0")) << "update " << k;
        }
        const ClosedLoopResult& r = t.result;
        ASSERT_EQ(rows.size(), r.Jol.size()) << "one row per update";
        const int nu = static_cast<int>(r.u.front().size());
        for (size_t k = 0; k < rows.size(); ++k) {
            const std::vector<double>& u = r.u[k * static_cast<size_t>(c.pi.kappa)];
            for (int j = 0; j < nu; ++j) {
                std::string column = "u"; // appended, not "u" + ...: GCC 12 warns about that (-Wrestrict)
                column += std::to_string(j);
                ASSERT_EQ(std::strtod(rows[k].at(column).c_str(), nullptr), u[static_cast<size_t>(j)])
                    << "scenario " << t.scenario << ", update " << k << ", " << column;
            }
            EXPECT_EQ(std::stoi(rows[k].at("iterations")), r.iterations[k]) << "update " << k;
            EXPECT_EQ(std::strtod(rows[k].at("cost").c_str(), nullptr), r.Jol[k]) << "update " << k;
            EXPECT_EQ(std::stoi(rows[k].at("loop")), t.scenario);
        }
        // What it prints is what `mpctuner calibrate --from-times` reads: every counter the device
        // profile charges, the fast solver's QP steps included (its header and rows are written by
        // hand in the generated C, apart from kTimesColumns).
        const std::vector<TimedSolve> timed = readTimesCsv(out, "replay");
        ASSERT_EQ(timed.size(), rows.size());
        long qpSteps = 0;
        for (size_t k = 0; k < timed.size(); ++k) {
            EXPECT_EQ(timed[k].work.iterations, r.iterations[k]) << "update " << k;
            EXPECT_EQ(timed[k].work.steps, c.pi.N_pred);
            qpSteps += timed[k].work.qpSteps;
        }
        EXPECT_GT(qpSteps, 0);
    }
    EXPECT_GE(replayed, 2);
}

/// The exported object's undefined symbols and writable data: no heap, no I/O, no globals.
void expectSelfContained(const std::string& dir)
{
    std::string log;
    ASSERT_EQ(
        shell("cc -std=c99 -O2 -ffp-contract=off -c -o " + dir + "/mpct_controller.o " + dir + "/mpct_controller.c",
              &log),
        0)
        << log;
    std::string nm;
    ASSERT_EQ(shell("nm " + dir + "/mpct_controller.o", &nm), 0) << nm;
    // memset, memcpy and memmove: GCC needs them even freestanding (it emits them for loops).
    const std::set<std::string> allowed{"memset", "memcpy", "memmove", "sqrt",  "sin",  "cos",   "sincos",
                                        "tan",    "exp",    "log",     "pow",   "atan", "atan2", "tanh",
                                        "sinh",   "cosh",   "asin",    "acos",  "fabs", "log1p", "expm1",
                                        "hypot",  "fmin",   "fmax",    "floor", "ceil"};
    std::istringstream is(nm);
    std::string line;
    int functions = 0;
    while (std::getline(is, line)) {
        std::istringstream ls(line);
        std::vector<std::string> f;
        std::string w;
        while (ls >> w)
            f.push_back(w);
        if (f.size() == 2 && f[0] == "U") {
            EXPECT_TRUE(allowed.count(f[1])) << "the controller calls " << f[1];
        }
        if (f.size() == 3) {
            const char type = f[1][0];
            EXPECT_TRUE(type != 'D' && type != 'd' && type != 'B' && type != 'b' && type != 'C')
                << "writable data in the controller: " << line;
            functions += type == 'T';
        }
    }
    // The API and nothing else is external.
    EXPECT_EQ(functions, 7) << nm;
}

} // namespace

TEST(ControllerExport, PvtolReplaysTheStudysTrajectoriesBitForBit)
{
    std::vector<std::string> scenarios;
    exportAndReplay("pvtol.toml",
                    "--trials 6 --batches 3 --batch-size 2 --dev-acc 0.005 --clock model --solver fast --seed 3",
                    &scenarios);
    const std::string dir = tmp("controller");
    expectSelfContained(dir);

    // The study's closed loop and the exported controller's, in one format: byte for byte the
    // same file, for a scenario of the user's own, past what the study certified.
    {
        const std::string sim = tmp("simulated.csv"), rep = tmp("replayed.csv");
        const std::string scenario = " --x0 1,0.5,0.3,0,0,0.1 --p 0.04,1 --q 0.2,-0.3,1,3.14159";
        const Outcome s =
            run("simulate --from " + tmp("study.mpcproj") + scenario + " --duration 4 --per-update --out " + sim);
        ASSERT_EQ(s.code, 0) << s.out;
        std::string out;
        ASSERT_EQ(shell(dir + "/replay" + scenario + " --T 4 --format trajectory > " + rep, &out), 0) << out;
        std::string diff;
        EXPECT_EQ(shell("cmp " + sim + " " + rep, &diff), 0) << diff;
        EXPECT_GT(readCsv(slurpFile(sim)).size(), 10u);
    }

    // A second architecture: cross-compiled for 64-bit ARM, run under qemu (tools/packages.txt
    // installs both). PVTOL's sweeps call no libm function (sin and cos are expr/mpct_math.h's,
    // inline in the text; sqrt is correctly rounded everywhere), so the replay is the host's bit
    // for bit: every number printed with 17 digits, the states too.
    std::string log;
    ASSERT_EQ(shell("aarch64-linux-gnu-gcc -std=c99 -pedantic -Wall -Werror -O2 -ffp-contract=off -static -o " + dir +
                        "/replay-aarch64 " + dir + "/replay.c " + dir + "/mpct_controller.c -lm",
                    &log),
              0)
        << log;
    ASSERT_FALSE(scenarios.empty());
    for (const std::string& args : scenarios) {
        std::string host, arm;
        ASSERT_EQ(shell(dir + "/replay" + args, &host), 0) << host;
        ASSERT_EQ(shell("qemu-aarch64 " + dir + "/replay-aarch64" + args, &arm), 0) << arm;
        const auto h = readCsv(host), a = readCsv(arm);
        ASSERT_EQ(h.size(), a.size());
        for (size_t k = 0; k < h.size(); ++k)
            for (const std::string col : {"x0", "x2", "x5", "u0", "u1", "cost", "iterations"})
                EXPECT_EQ(h[k].at(col), a[k].at(col)) << col << " at update " << k;
    }
    // The README states the setting and the certificate.
    std::string readme;
    shell("cat " + dir + "/README.md", &readme);
    EXPECT_NE(readme.find("## The certificate"), std::string::npos);
    EXPECT_NE(readme.find("max_iter = "), std::string::npos);
    EXPECT_NE(readme.find("c_max = 0.1"), std::string::npos) << readme;
    // The struct's size the README states is the compiler's.
    {
        std::ofstream(dir + "/size.c") << "#include <stdio.h>\n#include \"mpct_controller.h\"\n"
                                          "int main(void) { printf(\"%zu\", sizeof(mpct_controller)); return 0; }\n";
    }
    std::string size;
    ASSERT_EQ(shell("cc -std=c99 -o " + dir + "/size " + dir + "/size.c && " + dir + "/size", &size), 0) << size;
    EXPECT_NE(readme.find("static mpct_controller c;          /* " + size + " bytes"), std::string::npos)
        << "sizeof is " << size;
}

TEST(ControllerExport, ALoopGoesOnPastItsFailedWindowAsTheExportedControllerDoes)
{
    // Candidate 12 of this study (the paper's loop, no delay) is excluded; on this scenario its
    // long run fails at the window ending at t = 1.08 s. `simulate --duration` goes on past it with
    // one solve per instant, as the deployed controller does: the trajectory is the exported
    // replay's, byte for byte.
    const std::string project = tmp("failed-window.mpcproj"), dir = tmp("failed-window");
    std::filesystem::remove(project);
    std::filesystem::remove_all(dir);
    ASSERT_EQ(run("study " + example("pvtol.toml") +
                  " --trials 6 --batches 3 --batch-size 2 --dev-acc 0.005 --clock model --solver fast --seed 3 "
                  "--delay none --project " +
                  project)
                  .code,
              0);
    ASSERT_EQ(run("export " + project + " --candidate 12 --format controller --out " + dir).code, 0);
    std::string log;
    ASSERT_EQ(shell("make -C " + dir + " CC=cc", &log), 0) << log;
    const std::string scenario = " --x0 -1.36755,-0.0370658,-0.457988,0.0700659,0.0733534,0.0826955"
                                 " --p 0.0451821,0.962062 --q 0.568631,0.818001,1,3.14159";
    const std::string sim = tmp("failed-window-simulated.csv"), rep = tmp("failed-window-replayed.csv");
    const Outcome s =
        run("simulate --from " + project + " --candidate 12" + scenario + " --duration 4 --per-update --out " + sim);
    ASSERT_EQ(s.code, 0) << s.out;
    ASSERT_NE(s.out.find("it turned away: J_ol - J_s went from 6.247 at t = 0.72 s to 10.29 at t = 1.08 s"),
              std::string::npos)
        << "the premise: this loop's window fails\n"
        << s.out;
    ASSERT_EQ(shell(dir + "/replay" + scenario + " --T 4 --format trajectory > " + rep, &log), 0) << log;
    EXPECT_EQ(readCsv(slurpFile(sim)).size(), 22u) << "round(4 s / tau_u) updates, tau_u = 0.18 s";
    std::string diff;
    EXPECT_EQ(shell("cmp " + sim + " " + rep, &diff), 0) << diff;
}

TEST(ControllerExport, ALoopWithNoiseAForceAndASetPointStepReplaysBitForBit)
{
    // The study's own stored loops first: simulate --batch B --scenario I runs exactly the scenario
    // the study ran, its signals included (they come from the scenario's seed).
    const std::string project = tmp("deployed.mpcproj"), dir = tmp("deployed");
    std::filesystem::remove(project);
    std::filesystem::remove_all(dir);
    const Outcome study = run("study " + example("pvtol_deployed.toml") +
                              " --trials 8 --batches 3 --batch-size 4 --clock model --seed 3 --project " + project);
    ASSERT_EQ(study.code, 0) << study.out;
    const auto store = ProjectStore::open(project, ProjectStore::Mode::ReadOnly);
    const StudyRecord record = loadStudy(*store, 1);
    const auto best = admissibleByCost(record.candidates);
    ASSERT_FALSE(best.empty()) << study.out;
    const Candidate& c = *best.front();
    const std::vector<StoredTrajectory> stored = loadTrajectories(*store, record, c.index);
    ASSERT_FALSE(stored.empty());
    const StoredTrajectory& t = stored.front();
    ASSERT_FALSE(t.result.xMeasured.empty()) << "measured with noise";
    ASSERT_FALSE(t.result.d.empty()) << "a disturbance";
    ASSERT_FALSE(t.result.q.empty()) << "a set-point step";
    const std::string which = " --batch " + std::to_string(t.batch) + " --scenario " + std::to_string(t.scenario);
    const std::string again = tmp("again.csv");
    const Outcome rerun = run("simulate --from " + project + " --candidate " + std::to_string(c.index) + which +
                              " --per-update --out " + again);
    ASSERT_EQ(rerun.code, 0) << rerun.out;
    const auto rows = readCsv(slurpFile(again));
    ASSERT_EQ(rows.size(), t.result.Jol.size());
    for (size_t k = 0; k < rows.size(); ++k)
        ASSERT_EQ(std::strtod(rows[k].at("J_ol").c_str(), nullptr), t.result.Jol[k]) << "update " << k;

    // Then past the certified part, with what the plant and the sensor met written out: the exported
    // controller and its replay compute the same loop, byte for byte.
    ASSERT_EQ(
        run("export " + project + " --candidate " + std::to_string(c.index) + " --format controller --out " + dir).code,
        0);
    std::string log;
    ASSERT_EQ(shell("make -C " + dir + " CC=cc", &log), 0) << log;
    const std::string sim = tmp("simulated.csv"), rep = tmp("replayed.csv"), signals = tmp("signals.csv");
    const Outcome s = run("simulate --from " + project + " --candidate " + std::to_string(c.index) + which +
                          " --duration 16 --per-update --out " + sim + " --signals-out " + signals);
    ASSERT_EQ(s.code, 0) << s.out;
    const Scenario& sc = record.batches[static_cast<size_t>(t.batch)][static_cast<size_t>(t.scenario)];
    for (const std::vector<double>* v : {&sc.x0, &sc.p, &sc.q})
        EXPECT_NE(s.out.find(std::string("(") +
                             [&] {
                                 std::string r;
                                 for (size_t i = 0; i < v->size(); ++i) {
                                     char b[40];
                                     std::snprintf(b, sizeof b, "%.17g", (*v)[i]);
                                     r.append(i ? ", " : "").append(b);
                                 }
                                 return r;
                             }() +
                             ")"),
                  std::string::npos)
            << "the scenario printed to 17 digits\n"
            << s.out;
    ASSERT_EQ(shell(dir + "/replay --x0 " + values(sc.x0) + " --p " + values(sc.p) + " --q " + values(sc.q) +
                        " --signals " + signals + " --T 16 --format trajectory > " + rep,
                    &log),
              0)
        << log;
    EXPECT_GE(readCsv(slurpFile(sim)).size() + 0.0, std::floor(16 / c.pi.tauU(record.problem.tau))) << "past the step";
    std::string diff;
    EXPECT_EQ(shell("cmp " + sim + " " + rep, &diff), 0) << diff;
    // The same replay without the signals is another loop: they are what makes it the study's.
    ASSERT_EQ(shell(dir + "/replay --x0 " + values(sc.x0) + " --p " + values(sc.p) + " --q " + values(sc.q) +
                        " --T 16 --format trajectory > " + rep,
                    &log),
              0);
    EXPECT_NE(shell("cmp -s " + sim + " " + rep, &log), 0);
    // A signals file shorter than the loop is refused.
    const Outcome shortFile = run("simulate --from " + project + " --candidate " + std::to_string(c.index) + which +
                                  " --duration 2 --signals-out " + signals);
    ASSERT_EQ(shortFile.code, 0) << shortFile.out;
    EXPECT_EQ(shell(dir + "/replay --x0 " + values(sc.x0) + " --signals " + signals + " --T 16", &log), 1);
    EXPECT_NE(log.find("replay: --signals has"), std::string::npos) << log;
}

TEST(ControllerExport, CstrReplaysTheStudysTrajectoriesBitForBit)
{
    exportAndReplay("cstr.toml", "--trials 4 --batches 2 --batch-size 2 --dev-acc 0.05 --clock model --solver fast "
                                 "--seed 3 --T 2 --gamma 2 --nominal-model");
}

TEST(ControllerExport, MovesReplayBitForBitInHours)
{
    // The CSTR in hours: its controller carries the last control applied (the moves' u_prev) from
    // one update to the next, and weighs and limits each move as the study's Ocp did.
    exportAndReplay("cstr_hours.toml", "--trials 8 --batches 2 --batch-size 2 --clock model --solver fast --seed 3");
    std::ifstream source(tmp("controller") + "/mpct_controller.c");
    std::stringstream text;
    text << source.rdbuf();
    EXPECT_NE(text.str().find("#define MPCT_MOVES 1"), std::string::npos);
    EXPECT_NE(text.str().find("static const double mpct_move_weight[MPCT_NU] = {0x1p-1};"), std::string::npos)
        << "0.5, exactly";
}

TEST(ControllerExport, IpoptSettingsAreRefusedThenRecertifiedWithTheFastSolver)
{
    const std::string project = tmp("ipopt.mpcproj");
    std::filesystem::remove(project);
    // Seed 2: a certificate is the solver's too, and with seeds 1 and 8 the best Ipopt setting
    // does not settle with the fast solver, which is what recertify exists to find out; here it is
    // to pass, to be exported.
    const Outcome study = run("study " + example("pvtol.toml") +
                              " --trials 6 --batches 3 --batch-size 2 --dev-acc 0.05 --clock model --solver ipopt "
                              "--seed 2 --project " +
                              project);
    ASSERT_EQ(study.code, 0) << study.out;
    const Outcome refused = run("export " + project + " --candidate 0 --format controller --out " + tmp("ctrl"));
    EXPECT_EQ(refused.code, 1);
    EXPECT_NE(refused.out.find("certified with Ipopt, which cannot be exported as dependency-free code"),
              std::string::npos)
        << refused.out;
    EXPECT_NE(refused.out.find("mpctuner recertify " + project + " --study 1 --candidate 0 --solver fast"),
              std::string::npos)
        << refused.out;

    // Phase 2 of the best Ipopt setting again, with the fast solver, as study 2 of the project.
    const Outcome again = run("recertify " + project + " --study 1");
    ASSERT_EQ(again.code, 0) << again.out;
    {
        const auto store = ProjectStore::open(project, ProjectStore::Mode::ReadOnly);
        const StudyRecord first = loadStudy(*store, 1), second = loadStudy(*store, 2);
        // every setting that entered the first study's phase 2 (the front gives several per sigma)
        EXPECT_NE(again.out.find("with the fast solver, on the same scenarios; N_trials stays " +
                                 std::to_string(std::max<size_t>(6, first.candidates.size()))),
                  std::string::npos)
            << again.out;
        EXPECT_EQ(second.batches, first.batches); // the same scenarios
        ASSERT_EQ(second.candidates.size(), 1u);
        const Candidate& was = *admissibleByCost(first.candidates).front();
        EXPECT_EQ(second.candidates.front().index, was.index);
        EXPECT_EQ(second.candidates.front().pi, was.pi);
        EXPECT_EQ(second.candidates.front().solver, SolverKind::Fast);
        ASSERT_EQ(second.candidates.front().status, Candidate::Status::Admissible) << again.out;
    }
    // ... and it exports, builds and replays the re-certification's closed loops bit for bit.
    replayStudy(project, 2);
    EXPECT_FALSE(std::filesystem::exists(tmp("ctrl") + "/mpct_controller.c"));
    const Outcome noDir = run("export " + project + " --candidate 0 --format controller");
    EXPECT_EQ(noDir.code, 1);
    EXPECT_NE(noDir.out.find("give it with --out DIR"), std::string::npos) << noDir.out;
}

TEST(ControllerExport, SimulateTakesTheSettingFromAProjectOrAnExportedJson)
{
    const std::string project = tmp("study.mpcproj");
    std::filesystem::remove(project);
    ASSERT_EQ(run("study " + example("pvtol.toml") +
                  " --trials 6 --batches 3 --batch-size 2 --dev-acc 0.005 --clock model --solver fast --seed 3 "
                  "--project " +
                  project)
                  .code,
              0);
    const auto store = ProjectStore::open(project, ProjectStore::Mode::ReadOnly);
    const StudyRecord record = loadStudy(*store, store->studies().back().id);
    const auto best = admissibleByCost(record.candidates);
    ASSERT_FALSE(best.empty());
    const Candidate& c = *best.front();
    const std::vector<StoredTrajectory> stored = loadTrajectories(*store, record, c.index);
    ASSERT_FALSE(stored.empty());
    const Scenario& sc = record.batches[0][static_cast<size_t>(stored.front().scenario)];
    const std::string scenario = " --x0 " + values(sc.x0) + " --p " + values(sc.p) + " --q " + values(sc.q);

    // From the project: the best setting, run with the study's solver, clock and T; the problem
    // is the stored one. Its J_ol(k) are the stored closed loop's.
    const Outcome fromProject = run("simulate --from " + project + scenario + " --out " + tmp("loop.csv"));
    ASSERT_EQ(fromProject.code, 0) << fromProject.out;
    EXPECT_NE(fromProject.out.find("candidate " + std::to_string(c.index) + " (admissible)"), std::string::npos)
        << fromProject.out;
    EXPECT_NE(fromProject.out.find("clock model, solver fast"), std::string::npos) << fromProject.out;
    std::string csv;
    shell("cat " + tmp("loop.csv"), &csv);
    std::vector<double> jol;
    for (const auto& row : readCsv(csv))
        if (!row.at("J_ol").empty())
            jol.push_back(std::strtod(row.at("J_ol").c_str(), nullptr));
    const std::vector<double>& want = stored.front().result.Jol;
    ASSERT_EQ(jol.size(), want.size());
    for (size_t k = 0; k < jol.size(); ++k)
        EXPECT_NEAR(jol[k], want[k], 1e-9 * std::fabs(want[k])) << "update " << k; // the CSV has 10 digits

    // From an exported JSON: the same setting, with the document given.
    ASSERT_EQ(run("export " + project + " --format json --out " + tmp("setting.json")).code, 0);
    const Outcome fromJson = run("simulate " + example("pvtol.toml") + " --from " + tmp("setting.json") + scenario);
    ASSERT_EQ(fromJson.code, 0) << fromJson.out;
    EXPECT_NE(fromJson.out.find("setting: " + c.pi.str()), std::string::npos) << fromJson.out;
    EXPECT_EQ(fromJson.out.find("is not the problem text"), std::string::npos) << fromJson.out;

    // A partial setting is refused with what is missing, not completed with defaults.
    const Outcome partial = run("simulate " + example("pvtol.toml") + " --setting kappa=2,N_pred=10");
    EXPECT_EQ(partial.code, 2);
    EXPECT_NE(partial.out.find("setting: missing mu_d, n_ctr, rho_f, rho_cstr, max_iter"), std::string::npos)
        << partial.out;
    const Outcome twice =
        run("simulate " + example("pvtol.toml") +
            " --setting kappa=2,kappa=3,mu_d=0.5,N_pred=10,n_ctr=4,rho_f=10,rho_cstr=1e6,max_iter=10");
    EXPECT_NE(twice.out.find("kappa is given twice"), std::string::npos) << twice.out;
}

namespace {
/// A copy of `from` with every line starting with `key = ` replaced by `key = value`.
void copyWith(const std::string& from, const std::string& to, const std::string& key, const std::string& value)
{
    std::ifstream in(from);
    std::ofstream out(to);
    std::string line;
    while (std::getline(in, line))
        out << (line.rfind(key + " = ", 0) == 0 ? key + " = " + value : line) << "\n";
}
std::string slurp(const std::string& path)
{
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}
} // namespace

TEST(ControllerExport, HostileNamesReachTheGeneratedCodeOnlyEscaped)
{
    // A problem name and a device profile name that close the comment they are pasted into, add
    // code and a directive, and carry quotes, backslashes, a trigraph, control characters,
    // bidirectional controls (an override and an isolate, unpaired: GCC refuses those in source
    // under -Werror, and they reorder code for a reader) and non-ASCII text (TOML's escapes: the
    // document itself is valid).
    const std::string hostile =
        R"("x */ int injected(void) { return 1; } /* \n#include <stdio.h>\n\"quoted\" back\\slash ??/ ` `` \u0000 \u0007 \u202e \u2066 \u200f caf\u00e9 =cmd")";
    const std::string doc = tmp("hostile.toml"), device = tmp("hostile.device.toml"), project = tmp("hostile.mpcproj");
    copyWith(example("pvtol.toml"), doc, "name", hostile);
    copyWith(std::string(MPCT_SOURCE_DIR) + "/resources/devices/pvtol.fast.device.toml", device, "name", hostile);
    std::filesystem::remove(project);
    const Outcome study = run("study " + doc + " --trials 4 --batches 2 --batch-size 4 --seed 3 --device " + device +
                              " --project " + project);
    ASSERT_EQ(study.code, 0) << study.out;

    const std::string dir = tmp("hostile-controller"), header = tmp("hostile-setting.h");
    std::filesystem::remove_all(dir);
    ASSERT_EQ(run("export " + project + " --best --format controller --out " + dir).code, 0);
    ASSERT_EQ(run("export " + project + " --best --format header --out " + header).code, 0);
    std::string log;
    ASSERT_EQ(shell("cc -std=c99 -pedantic -Wall -Wextra -Werror -O1 -ffp-contract=off -c -o " + dir + "/c.o " + dir +
                        "/mpct_controller.c",
                    &log),
              0)
        << log;
    ASSERT_EQ(shell("make -C " + dir + " CC=cc", &log), 0) << log;
    {
        std::ofstream(dir + "/use.c") << "#include \"" << header << "\"\nint main(void) { return 0; }\n";
    }
    ASSERT_EQ(shell("cc -std=c99 -pedantic -Wall -Wextra -Werror -o " + dir + "/use " + dir + "/use.c", &log), 0)
        << log;
    // Nothing of the name became code: no function of that name (the header's identifiers keep its
    // letters and digits only), and no unescaped piece of it in any file.
    std::string symbols;
    ASSERT_EQ(shell("nm " + dir + "/c.o " + dir + "/replay " + dir + "/use", &symbols), 0);
    EXPECT_EQ(symbols.find(" injected\n"), std::string::npos) << symbols;
    for (const std::string& f : {dir + "/mpct_controller.h", dir + "/mpct_controller.c", header}) {
        const std::string text = slurp(f);
        EXPECT_EQ(text.find("*/ int injected"), std::string::npos) << f;
        EXPECT_EQ(text.find("#include <stdio.h>\n\""), std::string::npos) << f;
        EXPECT_EQ(text.find("?\?/"), std::string::npos) << f;
        EXPECT_EQ(text.find('\0'), std::string::npos) << f;
    }
    EXPECT_NE(slurp(dir + "/mpct_controller.h").find("x \\x2a\\x2f int injected"), std::string::npos);
    // The generated C is ASCII: the name's code points beyond it are escapes a reader sees.
    for (const std::string& f : {dir + "/mpct_controller.h", dir + "/mpct_controller.c", dir + "/replay.c", header})
        for (const char c : slurp(f))
            ASSERT_TRUE(static_cast<unsigned char>(c) < 0x80) << f << " holds a byte beyond ASCII";
    EXPECT_NE(slurp(dir + "/mpct_controller.h").find("\\u202e \\u2066 \\u200f caf\\u00e9"), std::string::npos);
    // In the README the name is an inline code span: shown, never markup.
    const std::string readme = slurp(dir + "/README.md");
    EXPECT_NE(readme.find("# The certified NMPC controller of ```x */ int injected"), std::string::npos) << readme;
    EXPECT_EQ(readme.find(std::string(1, '\0')), std::string::npos);
    EXPECT_EQ(readme.find("\xe2\x80\xae"), std::string::npos) << "no bidirectional control in the README either";
    // Built at every level with both compilers, warnings as errors (GCC 12 refused it before).
    expectWarningFree(dir);
}

TEST(ControllerExport, ReplayRefusesWhatItCannotRun)
{
    exportAndReplay("cstr.toml", "--trials 4 --batches 2 --batch-size 2 --dev-acc 0.05 --clock model --solver fast "
                                 "--seed 3 --T 2 --gamma 2 --nominal-model");
    const std::string dir = tmp("controller"), replay = dir + "/replay";
    auto file = [&](const std::string& name, const std::string& text) {
        std::ofstream(dir + "/" + name) << text;
        return dir + "/" + name;
    };
    std::string out;
    // A first line of numbers is data, whatever it starts with: a space; nan is data that is not finite.
    ASSERT_EQ(shell(replay + " --states " + file("space.csv", " 0.5,0.5\n0.6,0.4\n") + " 2>/dev/null", &out), 0) << out;
    EXPECT_EQ(readCsv(out).size(), 2u);
    ASSERT_EQ(shell(replay + " --states " + file("header.csv", "ca,T\n0.5,0.5\n") + " 2>/dev/null", &out), 0) << out;
    EXPECT_EQ(readCsv(out).size(), 1u) << "a header line is skipped";
    // A first line that starts with a number is data: a malformed one is refused, not skipped.
    EXPECT_EQ(shell(replay + " --states " + file("malformed.csv", "0.5,x\n0.6,0.4\n"), &out), 1) << out;
    EXPECT_NE(out.find("needs 2 comma-separated numbers"), std::string::npos) << out;
    EXPECT_EQ(shell(replay + " --states " + file("nan.csv", "nan,0.5\n"), &out), 1);
    EXPECT_NE(out.find("a state that is not finite"), std::string::npos) << out;
    EXPECT_EQ(shell(replay + " --states " + dir, &out), 1) << "a directory";
    EXPECT_NE(out.find("cannot read"), std::string::npos) << out;
    EXPECT_EQ(shell(replay + " --states " + file("empty.csv", ""), &out), 1);
    EXPECT_NE(out.find("holds no state"), std::string::npos) << out;
    for (const char* T : {"inf", "1e10", "1e300", "-1", "0"}) {
        EXPECT_EQ(shell(replay + " --x0 0.5,0.5 --T " + T, &out), 1) << T << ": " << out;
        EXPECT_NE(out.find("--T must be a duration in (0, "), std::string::npos) << T << ": " << out;
    }
    // --help says how to use it (it was taken for an option missing its value)
    EXPECT_EQ(shell(replay + " --help", &out), 0) << out;
    EXPECT_NE(out.find("replay [--x0 V,...]"), std::string::npos) << out;
    EXPECT_NE(out.find("--format times"), std::string::npos) << out;
}

TEST(ControllerExport, EveryShippedKindOfProblemBuildsWithoutWarnings)
{
    // The cart-pole is where GCC 12 at -O3 took a row of the sweeps for uninitialised.
    {
        const std::string project = tmp("cartpole.mpcproj"), dir = tmp("cartpole-controller");
        std::filesystem::remove(project);
        std::filesystem::remove_all(dir);
        ASSERT_EQ(run("study " + example("cartpole.toml") +
                      " --trials 4 --batches 2 --batch-size 3 --clock model "
                      "--project " +
                      project)
                      .code,
                  0);
        ASSERT_EQ(run("export " + project + " --best --format controller --out " + dir).code, 0);
        expectWarningFree(dir);
    }
    // A problem without soft constraints (the constraint sweeps have nothing to use), its times in
    // minutes.
    const std::string doc = tmp("stiff.toml"), project = tmp("stiff.mpcproj"), dir = tmp("stiff-controller");
    std::ofstream(doc)
        << "name = \"stiff\"\ntime_unit = \"min\"\ntau = 0.005\n[variables]\nx = [\"x\"]\nu = [\"u\"]\n[controls]\n"
           "min = [-1]\nmax = [1]\n[ode]\nx = \"-100*x^3 + u\"\n[cost]\nstage = \"x^2 + 0.1*u^2\"\n"
           "terminal = \"x^2\"\n[scenario.x0]\nx = \"uniform(0.5, 1)\"\n";
    std::filesystem::remove(project);
    std::filesystem::remove_all(dir);
    ASSERT_EQ(run("study " + doc + " --trials 4 --batches 2 --batch-size 3 --clock model --project " + project).code,
              0);
    ASSERT_EQ(run("export " + project + " --best --format controller --out " + dir).code, 0);
    expectWarningFree(dir);
    std::ifstream header(dir + "/mpct_controller.h"), readme(dir + "/README.md");
    std::stringstream h, r;
    h << header.rdbuf();
    r << readme.rdbuf();
    EXPECT_NE(h.str().find("#define MPCT_TIME_UNIT \"min\""), std::string::npos);
    EXPECT_NE(h.str().find("plant sampling period [min]"), std::string::npos);
    EXPECT_NE(r.str().find(" s of computation"), std::string::npos); // the budget, in seconds
}
