// The command line as a user runs it: check, certify, simulate and study, through the real
// binary in a subprocess.
#include "CliSupport.h"

#include <sqlite3.h>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <spawn.h>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>

using namespace mpct::test;

TEST(Cli, CheckSummarisesPvtol)
{
    Outcome r = run("check " + example("pvtol.toml"));
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("nx=6 nu=2 np=2 nq=4 nc=4"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("f, df/dx, df/du"), std::string::npos);
    // 6 values, and 5 + 5 non-zeros in df/dx and df/du out of 36 + 12.
    EXPECT_NE(r.out.find("(54 outputs, 16 not structurally zero)"), std::string::npos) << r.out;
    Outcome listed = run("check --listing " + example("pvtol.toml"));
    EXPECT_EQ(listed.code, 0);
    EXPECT_NE(listed.out.find("= sincos r2"), std::string::npos) << listed.out; // sin and cos of theta, in one call
    // Which path the OCP's sweeps take, and the generated code on request.
    EXPECT_NE(r.out.find("OCP sweeps: native ("), std::string::npos) << r.out;
    Outcome source = run("check --native-source " + example("pvtol.toml"));
    EXPECT_EQ(source.code, 0);
    EXPECT_NE(source.out.find("double mpct_evaluate("), std::string::npos);
    EXPECT_NE(source.out.find("mpct_sincos(x[2], "), std::string::npos) << source.out;
}

TEST(Cli, CheckReportsLineAndColumn)
{
    const std::string bad = tmp("broken.toml");
    {
        std::ifstream in(example("pvtol.toml"));
        std::ofstream out(bad);
        std::string line;
        while (std::getline(in, line)) {
            if (line.rfind("thetadot = \"gain*u2\"", 0) == 0)
                line = "thetadot = \"gain*u3\"";
            out << line << "\n";
        }
    }
    Outcome r = run("check " + bad);
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.out.find("broken.toml:28:18: ode.thetadot: unknown name 'u3'"), std::string::npos) << r.out;
}

TEST(Cli, CertifyPrintsScenarioCounts)
{
    Outcome a = run("certify --trials 1 --eta 0.1 --delta 1e-3 --failures 1");
    EXPECT_EQ(a.code, 0);
    EXPECT_EQ(a.out.substr(0, 4), "132\n") << a.out;
    Outcome b = run("certify --trials 1 --eta 0.1 --delta 1e-3 --failures 1 --exact");
    EXPECT_EQ(b.out.substr(0, 3), "89\n") << b.out;
    Outcome c = run("certify --trials 1 --eta 0.001 --delta 1e-3 --failures 1 --paper");
    EXPECT_EQ(c.out.substr(0, 6), "13164\n") << c.out;
    Outcome d = run("certify --trials 1 --eta 1.5");
    EXPECT_NE(d.code, 0);
    EXPECT_NE(d.out.find("eta must be in (0, 1)"), std::string::npos);
}

TEST(Cli, SimulateRegulatesAndWritesCsv)
{
    const std::string csv = tmp("trajectory.csv");
    Outcome r = run("simulate " + example("pvtol.toml") +
                    " --setting kappa=2,mu_d=0.5,N_pred=10,n_ctr=4,rho_f=10,rho_cstr=1e6,max_iter=10"
                    " --x0 1,-1,0.3,0,0,0 --q 0,0,1,3.14159 --T 3 --horizon window --clock model --out " +
                    csv);
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("verdicts: real time ok, constraints ok"), std::string::npos) << r.out;
    std::ifstream f(csv);
    std::string header;
    std::getline(f, header);
    EXPECT_EQ(header, "t,y,z,theta,ydot,zdot,thetadot,u1,u2,violation,t_solver,J_ol,iterations,eps,gain,y_ref,z_ref,"
                      "thetadot_max,theta_max,violation thetadot_upper,violation thetadot_lower,violation "
                      "theta_upper,violation theta_lower");
    int rows = 0;
    std::string line, last;
    while (std::getline(f, line)) {
        ++rows;
        last = line;
        // every row says its scenario's q, at full precision
        EXPECT_NE(line.find(",0,0,1,3.1415899999999999,"), std::string::npos) << line;
    }
    EXPECT_EQ(rows, 151);
    // 17 digits, and t counted (150 tau), not summed step by step (that gave 3.0000000000000022)
    EXPECT_EQ(last.rfind("3,", 0), 0u) << last;

    Outcome bad = run("simulate " + example("pvtol.toml") +
                      " --setting kappa=0,mu_d=0.5,N_pred=10,n_ctr=4,rho_f=10,rho_cstr=1e6,max_iter=10");
    EXPECT_NE(bad.code, 0);
    EXPECT_NE(bad.out.find("kappa must be >= 1"), std::string::npos) << bad.out;
}

TEST(Cli, SmallStudyIsReproducibleAndIndependentOfJobs)
{
    // The fast solver: --jobs 2 runs on threads.
    const std::string common = "study " + example("pvtol.toml") +
                               " --trials 6 --batches 3 --batch-size 2 --dev-acc 0.005 --clock model --solver fast "
                               "--seed 3 --json ";
    Outcome a = run(common + tmp("study_a.json") + " --jobs 1");
    ASSERT_EQ(a.code, 0) << a.out;
    Outcome b = run(common + tmp("study_b.json") + " --jobs 1");
    ASSERT_EQ(b.code, 0) << b.out;
    Outcome c = run(common + tmp("study_c.json") + " --jobs 2");
    ASSERT_EQ(c.code, 0) << c.out;
    const auto ja = readJson(tmp("study_a.json")), jb = readJson(tmp("study_b.json")),
               jc = readJson(tmp("study_c.json"));
    EXPECT_EQ(ja["candidates"], jb["candidates"]);
    EXPECT_EQ(ja["candidates"], jc["candidates"]);
    EXPECT_EQ(ja["excluded_after_batch"], jc["excluded_after_batch"]);
    EXPECT_EQ(ja["admissible"], jc["admissible"]);
    EXPECT_GE(ja["candidates"].size(), 6u); // the front may certify several settings of a sigma
    // The table and the statistics a user reads.
    EXPECT_NE(a.out.find("admissible settings:"), std::string::npos);
    EXPECT_NE(a.out.find("excluded after each batch:"), std::string::npos);
    EXPECT_NE(a.out.find("certificate:"), std::string::npos);
    // Something was decided by the dichotomy, not only by the shortcuts.
    bool interior = false;
    for (const auto& cand : ja["candidates"])
        interior = interior || (cand["alpha_hat"].get<double>() > 0 && cand["alpha_hat"].get<double>() < 1);
    EXPECT_TRUE(interior) << ja.dump(1);
    // The learned phase-2 order, chosen on the command line, certifies the same settings.
    Outcome d = run(common + tmp("study_d.json") + " --jobs 2 --work-order learned");
    ASSERT_EQ(d.code, 0) << d.out;
    const auto jd = readJson(tmp("study_d.json"));
    EXPECT_EQ(jd["options"]["work_order"], "learned");
    EXPECT_EQ(ja["options"]["work_order"], "batches");
    EXPECT_EQ(jd["admissible"], ja["admissible"]);
    EXPECT_GT(jd["closed_loops_run"].get<long>(), 0);
    EXPECT_NE(d.out.find("phase 2 in the learned order"), std::string::npos) << d.out;
    EXPECT_NE(run(common + tmp("study_e.json") + " --work-order guessed").code, 0);

    // Ipopt: --jobs 2 runs worker processes, with the same answer (a small study: Ipopt is
    // slow under the sanitizers).
    const std::string ipopt =
        "study " + example("pvtol.toml") +
        " --trials 2 --batches 2 --batch-size 1 --dev-acc 0.3 --clock model --solver ipopt --seed 3 --json ";
    ASSERT_EQ(run(ipopt + tmp("ipopt_1.json") + " --jobs 1").code, 0);
    const Outcome i2 = run(ipopt + tmp("ipopt_2.json") + " --jobs 2");
    ASSERT_EQ(i2.code, 0) << i2.out;
    EXPECT_EQ(readJson(tmp("ipopt_1.json"))["candidates"], readJson(tmp("ipopt_2.json"))["candidates"]);
    EXPECT_EQ(readJson(tmp("ipopt_1.json"))["options"]["evaluation"]["solver"], "ipopt");
}

TEST(Cli, MpctNativeZeroIsReadAtTheEdgeAndGivesTheSameStudy)
{
    // The one environment switch of the command line: read by main() and passed down (to worker
    // processes in their set-up line: CodecTest), with the same answer. The fast solver on two
    // threads: the interpreted sweeps are slow under the sanitizers, Ipopt more so.
    const std::string study =
        "study " + example("pvtol.toml") +
        " --trials 3 --batches 2 --batch-size 2 --dev-acc 0.005 --clock model --solver fast --seed 3 --jobs 2 --json ";
    ASSERT_EQ(run(study + tmp("native_1.json")).code, 0);
    setenv("MPCT_NATIVE", "0", 1);
    const Outcome check = run("check " + example("pvtol.toml"));
    const Outcome interpreted = run(study + tmp("native_0.json"));
    unsetenv("MPCT_NATIVE");
    EXPECT_NE(check.out.find("OCP sweeps: interpreted"), std::string::npos) << check.out;
    EXPECT_NE(run("check " + example("pvtol.toml")).out.find("OCP sweeps: native"), std::string::npos);
    ASSERT_EQ(interpreted.code, 0) << interpreted.out;
    EXPECT_EQ(readJson(tmp("native_1.json"))["candidates"], readJson(tmp("native_0.json"))["candidates"]);
}

TEST(Cli, StudySurvivesKillMinus9AndResumesToTheSameAnswer)
{
    const std::string args =
        " " + example("pvtol.toml") +
        " --trials 40 --batches 4 --batch-size 3 --dev-acc 0.005 --clock model --solver fast --seed 3";
    const std::string full = tmp("full.mpcproj");
    removeProject(full);
    Outcome ref = run("study" + args + " --project " + full + " --json " + tmp("full.json"));
    ASSERT_EQ(ref.code, 0) << ref.out;
    const auto jref = readJson(tmp("full.json"));
    const int total = jref["evaluations_run"].get<int>();
    ASSERT_GT(total, 20);

    for (int killAt : {1, 8, 20}) {
        const std::string proj = tmp("killed.mpcproj");
        removeProject(proj);
        // Start the study as a separate process and SIGKILL it once `killAt` evaluations are in.
        const std::string exe = std::string(MPCT_BINARY_DIR) + "/app/mpctuner";
        std::vector<std::string> argv{exe, "study", example("pvtol.toml")};
        for (const char* arg : {"--trials", "40", "--batches", "4", "--batch-size", "3", "--dev-acc", "0.005",
                                "--clock", "model", "--solver", "fast", "--seed", "3", "--project"})
            argv.push_back(arg);
        argv.push_back(proj);
        std::vector<char*> cargv;
        for (auto& a : argv)
            cargv.push_back(a.data());
        cargv.push_back(nullptr);
        posix_spawn_file_actions_t fa;
        posix_spawn_file_actions_init(&fa);
        posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
        posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
        pid_t pid = 0;
        ASSERT_EQ(posix_spawn(&pid, exe.c_str(), &fa, nullptr, cargv.data(), environ), 0);
        posix_spawn_file_actions_destroy(&fa);
        int stored = 0;
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
        while ((stored = std::filesystem::exists(proj) ? storedEvaluations(proj) : 0) < killAt &&
               std::chrono::steady_clock::now() < deadline)
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        ::kill(pid, SIGKILL);
        int status = 0;
        ::waitpid(pid, &status, 0);
        ASSERT_TRUE(WIFSIGNALED(status)) << "the study finished before it could be killed at " << killAt;
        stored = storedEvaluations(proj);
        ASSERT_GE(stored, killAt);
        ASSERT_LT(stored, total);
        Outcome listed = run("list " + proj);
        EXPECT_NE(listed.out.find("interrupted"), std::string::npos) << listed.out;

        Outcome res = run("resume " + proj + " --json " + tmp("resumed.json"));
        ASSERT_EQ(res.code, 0) << res.out;
        EXPECT_NE(res.out.find("resuming: " + std::to_string(stored) + " evaluations already stored"),
                  std::string::npos)
            << res.out;
        const auto jres = readJson(tmp("resumed.json"));
        EXPECT_EQ(jres["candidates"], jref["candidates"]) << "killed at " << killAt;
        EXPECT_EQ(jres["excluded_after_batch"], jref["excluded_after_batch"]);
        EXPECT_EQ(jres["admissible"], jref["admissible"]);
        // Nothing finished was recomputed.
        EXPECT_EQ(jres["evaluations_run"].get<int>() + stored, total) << "killed at " << killAt;
        // The exports of both projects agree.
        EXPECT_EQ(run("export " + proj + " --format csv").out, run("export " + full + " --format csv").out);
    }
}

TEST(Cli, AdmissibleAlphaSearchKeepsCandidatesThePaperSearchLoses)
{
    // A device fast enough that alpha = 1 is real-time feasible for every candidate: the paper's
    // search freezes them all at the same setting; the admissible search backs off.
    const std::string common =
        " --trials 8 --batches 2 --batch-size 3 --dev-acc 50 --clock model --solver fast --seed 4";
    // --paper: the paper's search (the solver given wins); the admissible search backs off.
    Outcome paper = run("study " + example("pvtol.toml") + common + " --paper");
    Outcome adm = run("study " + example("pvtol.toml") + common + " --alpha-search admissible");
    ASSERT_EQ(paper.code, 0) << paper.out;
    ASSERT_EQ(adm.code, 0) << adm.out;
    auto admissibleCount = [](const std::string& out) {
        const auto at = out.find("admissible settings: ");
        return at == std::string::npos ? -1 : std::stoi(out.substr(at + 21));
    };
    EXPECT_EQ(admissibleCount(paper.out), 0) << paper.out;
    EXPECT_NE(paper.out.find("hint: the candidates reached alpha = 1"), std::string::npos) << paper.out;
    EXPECT_EQ(adm.out.find("hint:"), std::string::npos);
    EXPECT_GT(admissibleCount(adm.out), 0) << adm.out;
    EXPECT_NE(adm.out.find("alpha search: largest admissible alpha"), std::string::npos);
    Outcome wrong = run("study " + example("pvtol.toml") + common + " --alpha-search widest");
    EXPECT_NE(wrong.code, 0);
    EXPECT_NE(wrong.out.find("unknown alpha search 'widest'"), std::string::npos) << wrong.out;
}

// The default search is the front; a study whose admissible candidates are one setting says so,
// and says what gives a choice.
TEST(Cli, TheDefaultIsTheFrontAndOneSettingForManyCandidatesIsSaid)
{
    const std::string common = " --trials 8 --batches 2 --batch-size 3 --clock model --solver fast --seed 4";
    Outcome def = run("study " + example("cartpole.toml") + common);
    ASSERT_EQ(def.code, 0) << def.out;
    EXPECT_NE(def.out.find("alpha search: the cost / load front on A0"), std::string::npos) << def.out;
    Outcome adm = run("study " + example("cartpole.toml") + common + " --alpha-search admissible");
    ASSERT_EQ(adm.code, 0) << adm.out;
    // The cart-pole's admissible search takes every candidate to alpha = 1, one setting.
    EXPECT_NE(adm.out.find("8 of 8 (100%), 1 distinct"), std::string::npos) << adm.out;
    EXPECT_NE(adm.out.find("note: the 8 admissible candidates are one and the same setting; --alpha-search front"),
              std::string::npos)
        << adm.out;
    EXPECT_EQ(def.out.find("one and the same setting; --alpha-search front"), std::string::npos) << def.out;
}

TEST(Cli, FrontSearchCertifiesSeveralSettingsPerSigmaAndItsCertificateCountsThem)
{
    const std::string project = tmp("front.mpcproj"), json = tmp("front.json");
    std::filesystem::remove(project);
    Outcome front = run("study " + example("pvtol.toml") +
                        " --trials 8 --batches 2 --batch-size 3 --clock model --solver fast --seed 6 "
                        "--alpha-search front --json " +
                        json + " --project " + project);
    ASSERT_EQ(front.code, 0) << front.out;
    EXPECT_NE(front.out.find("alpha search: the cost / load front on A0"), std::string::npos) << front.out;
    EXPECT_NE(front.out.find("certified front ("), std::string::npos) << front.out;
    std::ifstream in(json);
    const nlohmann::json j = nlohmann::json::parse(in);
    const int n = static_cast<int>(j.at("candidates").size());
    ASSERT_GT(n, 8) << "the front search gave no sigma a second setting: " << front.out;
    EXPECT_EQ(j.at("certificate").at("trials").get<int>(), n);
    EXPECT_NE(front.out.find("N_trials = " + std::to_string(n) + ": every setting that entered phase 2"),
              std::string::npos)
        << front.out;
    // A setting numbered after the sigma re-certifies, and its certificate keeps the front's N.
    int extra = -1;
    for (const auto& c : j.at("candidates"))
        if (c.at("index").get<int>() >= 8 && c.at("status").get<std::string>() == "admissible")
            extra = c.at("index").get<int>();
    ASSERT_GE(extra, 8);
    Outcome again = run("recertify " + project + " --candidate " + std::to_string(extra));
    ASSERT_EQ(again.code, 0) << again.out;
    EXPECT_NE(again.out.find("N_trials stays " + std::to_string(n)), std::string::npos) << again.out;
}

TEST(Cli, ProjectCommandsOnAFinishedStudy)
{
    const std::string proj = tmp("full.mpcproj");
    removeProject(proj);
    Outcome r =
        run("study " + example("pvtol.toml") +
            " --trials 6 --batches 3 --batch-size 2 --dev-acc 0.005 --clock model --solver fast --seed 3 --project " +
            proj);
    ASSERT_EQ(r.code, 0) << r.out;
    Outcome l = run("list " + proj);
    EXPECT_EQ(l.code, 0);
    EXPECT_NE(l.out.find("PVTOL"), std::string::npos);
    EXPECT_NE(l.out.find("finished"), std::string::npos) << l.out;
    Outcome j = run("export " + proj + " --study 1 --best --format json");
    ASSERT_EQ(j.code, 0) << j.out;
    const auto setting = nlohmann::json::parse(j.out);
    EXPECT_EQ(setting["problem"], "PVTOL");
    EXPECT_TRUE(setting["setting"].contains("rho_cstr"));
    EXPECT_EQ(setting["problem_hash"].get<std::string>().size(), 16u);
    Outcome h = run("export " + proj + " --format header");
    EXPECT_NE(h.out.find("#define PVTOL_NMPC_KAPPA"), std::string::npos);
    // Per-scenario indicators: every admissible setting passed all 3 x 2 scenarios, one row each.
    auto rows = [](const std::string& csv) { return static_cast<int>(std::count(csv.begin(), csv.end(), '\n')) - 1; };
    const int admissible = rows(run("export " + proj + " --format csv").out);
    ASSERT_GE(admissible, 1);
    Outcome ind = run("export " + proj + " --format csv --indicators");
    EXPECT_EQ(ind.code, 0);
    EXPECT_EQ(rows(ind.out), 6 * admissible) << ind.out;
    // With a candidate, its rows only: an admissible one's every scenario.
    const std::string first =
        ind.out.substr(ind.out.find('\n') + 1, ind.out.find(',', ind.out.find('\n')) - ind.out.find('\n') - 1);
    Outcome one = run("export " + proj + " --format csv --indicators --candidate " + first);
    ASSERT_EQ(one.code, 0) << one.out;
    EXPECT_EQ(rows(one.out), 6) << one.out;
    std::istringstream lines(one.out);
    std::string line;
    std::getline(lines, line); // the header
    while (std::getline(lines, line))
        EXPECT_EQ(line.substr(0, line.find(',')), first) << one.out;
    Outcome bad = run("export " + proj + " --candidate 99 --format json");
    EXPECT_NE(bad.code, 0);
    EXPECT_NE(bad.out.find("no candidate 99"), std::string::npos) << bad.out;
    Outcome notProject = run("list " + example("pvtol.toml"));
    EXPECT_NE(notProject.code, 0);
    EXPECT_NE(notProject.out.find("not an SQLite database"), std::string::npos) << notProject.out;
}

namespace {
/// The PVTOL example with one line replaced (`key = ...` at the start of a line) or text
/// inserted, written to the test's directory.
std::string hostile(const std::string& name, const std::function<std::string(std::string)>& edit)
{
    std::ifstream in(example("pvtol.toml"));
    std::stringstream text;
    text << in.rdbuf();
    const std::string path = tmp(name);
    std::ofstream(path) << edit(text.str());
    return path;
}
std::string replaceLine(std::string doc, const std::string& key, const std::string& line)
{
    const auto at = doc.find("\n" + key + " = ");
    const auto end = doc.find('\n', at + 1);
    return doc.replace(at + 1, end - at - 1, line);
}
} // namespace

TEST(Cli, HostileDocumentsGetAPositionedMessageAndStatusOne)
{
    const std::string deep = std::string(100000, '(') + "y" + std::string(100000, ')');
    std::string sum = "y";
    for (int i = 0; i < 5000000; ++i)
        sum += "+y"; // 10 MB
    std::string calls;
    for (int i = 0; i < 5000; ++i)
        calls += "sin(";
    calls += "y" + std::string(5000, ')');
    std::string tower = "u2";
    for (int i = 0; i < 1000; ++i)
        tower += "^u2";
    struct Case {
        std::string name;
        std::function<std::string(std::string)> edit;
        std::string where, message;
    } cases[] = {
        {"deep.toml", [&](std::string d) { return replaceLine(d, "stage", "stage = \"" + deep + "\""); },
         ":37:", "nested more than 100 levels deep"},
        {"calls.toml", [&](std::string d) { return replaceLine(d, "stage", "stage = \"" + calls + "\""); },
         ":37:", "nested more than 100 levels deep"},
        {"tower.toml", [&](std::string d) { return replaceLine(d, "stage", "stage = \"" + tower + "\""); },
         ":37:", "nested more than 100 levels deep"},
        {"sum.toml", [&](std::string d) { return replaceLine(d, "stage", "stage = \"" + sum + "\""); },
         ":37:", "more than 100000 operands and operators"},
        {"name.toml",
         [](std::string d) {
             return replaceLine(d, "x",
                                "x = [\"" + std::string(100000, 'a') +
                                    "\", \"z\", \"theta\", \"ydot\", \"zdot\", \"thetadot\"]");
         },
         ":8:7:", "is not a valid name (100000 characters; at most 128)"},
        {"integer.toml", [](std::string d) { return replaceLine(d, "max", "max = [99999999999999999999999999, 50]"); },
         ":15:8:", "does not fit in 64 bits"},
        {"tau-small.toml", [](std::string d) { return replaceLine(d, "tau", "tau = 1e-300"); },
         ":5:7:", "must be in [1e-06, 10000] s"},
        {"tau-large.toml", [](std::string d) { return replaceLine(d, "tau", "tau = 1e308"); },
         ":5:7:", "must be in [1e-06, 10000] s"},
        {"distribution.toml",
         [&](std::string d) {
             const std::string from = "y = \"uniform(-2, 2)\"";
             return d.replace(d.find(from), from.size(),
                              "y = \"uniform(-2, " + std::string(20000, '(') + "2" + std::string(20000, ')') + ")\"");
         },
         ":41:", "nested more than 100 levels deep"},
    };
    for (const Case& c : cases) {
        const std::string path = hostile(c.name, c.edit);
        const Outcome r = run("check " + path);
        EXPECT_EQ(r.code, 1) << c.name << ": " << r.out.substr(0, 300);
        EXPECT_NE(r.out.find(path + c.where), std::string::npos) << c.name << ": " << r.out.substr(0, 300);
        EXPECT_NE(r.out.find(c.message), std::string::npos) << c.name << ": " << r.out.substr(0, 300);
    }
}

namespace {
std::string readText(const std::string& path)
{
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

/// A profile with fixed costs for `modelHash`: verdicts that do not depend on this machine.
std::string fixedProfile(const std::string& modelHash, const std::string& solver = "fast")
{
    return "name = \"fixed\"\nprocessor = \"none\"\ndate = \"2026-12-16T00:00:00Z\"\nsource = \"the test\"\n"
           "solver = \"" +
           solver + "\"\nmodel_hash = \"" + modelHash +
           "\"\nmargin = 1.25\n[costs]\nper_solve = 5e-6\nper_iteration = 2e-6\nper_sub_step = 1e-7\n"
           "per_sub_step_gradient = 3e-8\nper_sub_step_hessian = 0\nper_iteration_nz2 = 1e-9\n"
           "per_factorisation_nz3 = 3e-11\nper_hessian_nz2 = 5e-9\nper_hessian_step_nz = 0\n"
           "per_derivative_step = 2e-8\nper_solve_nz2 = 0\n";
}
} // namespace

TEST(Cli, CalibrateWritesAProfileAndAFixedProfileMakesStudiesIdenticalUnderLoad)
{
    const std::string profile = tmp("this.toml"), times = tmp("times.csv");
    const Outcome cal = run("calibrate " + example("pvtol.toml") +
                            " --solver fast --settings 12 --scenarios 1 --max-updates 8 --name bench --out " + profile +
                            " --times-out " + times);
    ASSERT_EQ(cal.code, 0) << cal.out;
    EXPECT_NE(cal.out.find("device profile 'bench' for the fast solver on PVTOL"), std::string::npos) << cal.out;
    EXPECT_NE(cal.out.find("per solve:"), std::string::npos);
    EXPECT_NE(cal.out.find("the reference costs"), std::string::npos);
    const std::string text = readText(profile);
    EXPECT_NE(text.find("solver = \"fast\""), std::string::npos) << text;
    const size_t h = text.find("model_hash = \"");
    ASSERT_NE(h, std::string::npos);
    const std::string hash = text.substr(h + 14, 16);

    // The same fit from the times, as a target's CSV would be read.
    const Outcome from = run("calibrate " + example("pvtol.toml") + " --from-times " + times + " --out " +
                             tmp("target.toml") + " --name rig");
    ASSERT_EQ(from.code, 0) << from.out;
    EXPECT_NE(readText(tmp("target.toml")).find("times measured elsewhere, read from"), std::string::npos);
    writeText(tmp("bad.csv"), readText(times) + "3,4,5,1,5,20,10,12,6,0,fast\n");
    const Outcome badCsv = run("calibrate " + example("pvtol.toml") + " --from-times " + tmp("bad.csv"));
    EXPECT_EQ(badCsv.code, 1);
    EXPECT_NE(badCsv.out.find("bad.csv:"), std::string::npos) << badCsv.out;
    EXPECT_NE(badCsv.out.find(":24: column 'seconds': expected a number, got 'fast'"), std::string::npos) << badCsv.out;

    // A fixed profile: the same answer twice, with one job or two, and beside another study.
    writeText(tmp("fixed.toml"), fixedProfile(hash));
    const std::string common =
        "study " + example("pvtol.toml") +
        " --trials 6 --batches 3 --batch-size 2 --dev-acc 0.005 --solver fast --seed 3 --device " + tmp("fixed.toml") +
        " --json ";
    const Outcome a = run(common + tmp("a.json") + " --jobs 1");
    ASSERT_EQ(a.code, 0) << a.out;
    EXPECT_NE(a.out.find("clock model"), std::string::npos) << a.out;
    EXPECT_NE(a.out.find("device profile 'fixed' (fast solver, margin 1.250"), std::string::npos) << a.out;
    ASSERT_EQ(run(common + tmp("b.json") + " --jobs 2").code, 0);
    Outcome beside;
    std::thread load([&] {
        beside = run("study " + example("pvtol.toml") +
                     " --trials 20 --batches 4 --batch-size 4 --dev-acc 0.005 --clock cpu --solver fast --jobs 2");
    });
    const Outcome c = run(common + tmp("c.json") + " --jobs 1");
    load.join();
    ASSERT_EQ(c.code, 0) << c.out;
    EXPECT_EQ(beside.code, 0) << beside.out;
    const auto ja = readJson(tmp("a.json"));
    EXPECT_EQ(ja["candidates"], readJson(tmp("b.json"))["candidates"]);
    EXPECT_EQ(ja["candidates"], readJson(tmp("c.json"))["candidates"]);
    EXPECT_EQ(ja["options"]["evaluation"]["devices"][0]["name"], "fixed");
    // The profile decides: a device half as fast (costs doubled) excludes at least as much.
    std::string slow = fixedProfile(hash);
    slow.replace(slow.find("margin = 1.25"), 13, "margin = 2.5");
    writeText(tmp("slow.toml"), slow);
    const Outcome s = run("study " + example("pvtol.toml") +
                          " --trials 6 --batches 3 --batch-size 2 --dev-acc 0.005 --solver fast --seed 3 --device " +
                          tmp("slow.toml") + " --json " + tmp("slow.json"));
    ASSERT_EQ(s.code, 0) << s.out;
    const auto js = readJson(tmp("slow.json"));
    double alphaFast = 0, alphaSlow = 0;
    for (size_t i = 0; i < 6; ++i) { // the sigma's own settings (the front numbers its others after them)
        alphaFast += ja["candidates"][i]["alpha_hat"].get<double>();
        alphaSlow += js["candidates"][i]["alpha_hat"].get<double>();
    }
    EXPECT_LT(alphaSlow, alphaFast);

    // simulate shows the modelled times.
    const Outcome sim = run("simulate " + example("pvtol.toml") + " --solver fast --device " + tmp("fixed.toml"));
    ASSERT_EQ(sim.code, 0) << sim.out;
    EXPECT_NE(sim.out.find("device: 'fixed'"), std::string::npos) << sim.out;
    EXPECT_NE(sim.out.find("clock model"), std::string::npos) << sim.out;

    // Refused: a damaged profile (file, line, column, field), another solver's, another model's.
    std::string negative = fixedProfile(hash);
    negative.replace(negative.find("per_solve = 5e-6"), 16, "per_solve = -5e-6");
    writeText(tmp("negative.toml"), negative);
    const Outcome neg = run(common + tmp("n.json") + " --device " + tmp("negative.toml"));
    EXPECT_EQ(neg.code, 1);
    EXPECT_NE(neg.out.find("negative.toml:9:13: costs.per_solve: must be a time in [0, 1000] s"), std::string::npos)
        << neg.out;
    const Outcome ipopt =
        run("study " + example("pvtol.toml") + " --trials 2 --solver ipopt --device " + tmp("fixed.toml"));
    EXPECT_EQ(ipopt.code, 1);
    EXPECT_NE(ipopt.out.find("fixed.toml: solver: the profile is the fast solver's, the study uses ipopt"),
              std::string::npos)
        << ipopt.out;
    const Outcome cstr =
        run("study " + example("cstr.toml") + " --trials 2 --solver fast --device " + tmp("fixed.toml"));
    EXPECT_EQ(cstr.code, 1);
    EXPECT_NE(cstr.out.find("fixed.toml: model_hash: the profile was calibrated for another model"), std::string::npos)
        << cstr.out;
}

TEST(Cli, WithoutDeviceOrClockAStudyUsesThisMachinesCachedProfile)
{
    // The first run calibrates (compiling the model once for that, once for the study) and the
    // second reads the cached profile: the same candidates in every field. The cart-pole is the
    // kind of problem whose first study once differed (its tapes followed what the process had
    // compiled before).
    for (const char* problem : {"cstr.toml", "cartpole.toml"}) {
        const std::string cache = tmp(std::string("cache-") + problem);
        std::filesystem::remove_all(cache);
        ::setenv("MPCT_CACHE_DIR", cache.c_str(), 1);
        const std::string study = "study " + example(problem) +
                                  " --trials 4 --batches 2 --batch-size 3 --solver fast --seed 2 --alpha-search front "
                                  "--json ";
        const Outcome first = run(study + tmp("first.json"));
        const Outcome second = run(study + tmp("second.json"));
        ::unsetenv("MPCT_CACHE_DIR");
        ASSERT_EQ(first.code, 0) << first.out;
        ASSERT_EQ(second.code, 0) << second.out;
        EXPECT_NE(first.out.find("calibrating this machine for the fast solver"), std::string::npos) << first.out;
        EXPECT_NE(first.out.find("device: this machine's profile for the fast solver (calibrated now in"),
                  std::string::npos)
            << first.out;
        EXPECT_EQ(second.out.find("calibrating this machine"), std::string::npos) << second.out;
        EXPECT_NE(second.out.find("cached in " + cache + "/devices/"), std::string::npos) << second.out;
        // The cached profile decides: the same verdicts on the second run, whatever the load.
        const auto a = readJson(tmp("first.json")), b = readJson(tmp("second.json"));
        EXPECT_EQ(a["candidates"], b["candidates"]) << problem;
        EXPECT_EQ(a["options"]["evaluation"]["clock"], "model");
        EXPECT_EQ(a["options"]["evaluation"]["devices"][0]["name"], "this machine");
        EXPECT_EQ(a["options"]["evaluation"]["devices"], b["options"]["evaluation"]["devices"]);
        size_t files = 0;
        for (const auto& e : std::filesystem::directory_iterator(cache + "/devices"))
            files += e.path().string().ends_with(".fast.device.toml");
        EXPECT_EQ(files, 1u);
    }
}

TEST(Cli, ReportSaysWhatFailedAndCountsDistinctSettings)
{
    const std::string common =
        "study " + example("cstr.toml") +
        " --trials 6 --batches 3 --batch-size 2 --dev-acc 0.05 --clock model --solver fast --seed 3 --horizon window";
    // Nothing admissible: no certificate sentence, what failed and what to try instead.
    const Outcome none = run(common + " --T 1 --gamma 0.5");
    ASSERT_EQ(none.code, 0) << none.out;
    EXPECT_NE(none.out.find("certificate: none, no setting passed every scenario; most were excluded for "
                            "contraction (6 of 6)"),
              std::string::npos)
        << none.out;
    EXPECT_NE(none.out.find("to try: a longer --T, a larger --gamma"), std::string::npos) << none.out;
    EXPECT_EQ(none.out.find("with confidence"), std::string::npos) << none.out;
    // A window shorter than 1.5 updating periods of the slowest setting cannot show contraction:
    // refused, with what would do (the problem's default, 25 tau = 1.25 s, is not).
    const Outcome shortWindow = run(common + " --T 0.5");
    EXPECT_EQ(shortWindow.code, 2) << shortWindow.out;
    EXPECT_NE(shortWindow.out.find("T (--T) = 0.5 s is shorter than 1.5 updating periods of the slowest setting "
                                   "(kappa 10: tau_u = 0.5 s)"),
              std::string::npos)
        << shortWindow.out;
    EXPECT_NE(shortWindow.out.find("use --T 0.75 or more, --kappa-max 6, or the long run"), std::string::npos)
        << shortWindow.out;
    // With the admissible search every candidate at alpha = 1 reaches the same setting: listed
    // once, six times.
    const Outcome same = run(common + " --T 2 --gamma 2 --alpha-search admissible");
    ASSERT_EQ(same.code, 0) << same.out;
    EXPECT_NE(same.out.find("admissible settings: 6 of 6 (100%), 1 distinct, best first"), std::string::npos)
        << same.out;
    EXPECT_NE(same.out.find("C_cstr  times"), std::string::npos) << same.out;
}

TEST(Cli, TheDefaultStudyCertifiesTheLongRunAndEveryOutputSaysSo)
{
    const std::string project = tmp("longrun.mpcproj"), json = tmp("longrun.json"),
                      exported = tmp("longrun.setting.json");
    std::filesystem::remove(project);
    const Outcome study =
        run("study " + example("pvtol.toml") + " --trials 4 --batches 2 --batch-size 4 --clock model --seed 3 --json " +
            json + " --project " + project);
    ASSERT_EQ(study.code, 0) << study.out;
    EXPECT_NE(study.out.find("long run: window T = 0.5 s, T_max = 10 s"), std::string::npos) << study.out;
    const std::string conditions =
        "each closed loop settled by T_max = 10 s (y, z and theta within 0.05, 0.05 and 0.05 of their set-points for "
        "0.5 s), its open-loop cost contracting by gamma = 0.98 over every 0.5 s window until then";
    EXPECT_NE(study.out.find("certificate: every admissible setting passed all 8 scenarios (" + conditions),
              std::string::npos)
        << study.out;
    std::ifstream in(json);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("certificate").at("horizon"), "long-run");
    EXPECT_EQ(j.at("certificate").at("conditions").get<std::string>().rfind(conditions, 0), 0u);
    EXPECT_EQ(j.at("options").at("evaluation").at("horizon"), "long-run");

    // The export states the same, and simulate runs the loop as the study did, until it settled.
    ASSERT_EQ(run("export " + project + " --best --format json --out " + exported).code, 0);
    std::ifstream ex(exported);
    const nlohmann::json e = nlohmann::json::parse(ex);
    EXPECT_EQ(e.at("conditions").at("horizon"), "long-run");
    EXPECT_EQ(e.at("conditions").at("T_max"), 10.0);
    EXPECT_EQ(e.at("conditions").at("statement").get<std::string>().rfind(conditions, 0), 0u);
    const Outcome sim = run("simulate --from " + project + " --scenario-seed 7");
    ASSERT_EQ(sim.code, 0) << sim.out;
    EXPECT_NE(sim.out.find("long run (window T = 0.5 s, T_max = 10 s)"), std::string::npos) << sim.out;
    EXPECT_NE(sim.out.find("settles ok (at t = "), std::string::npos) << sim.out;
    const Outcome fromJson = run("simulate " + example("pvtol.toml") + " --from " + exported + " --scenario-seed 7");
    EXPECT_NE(fromJson.out.find("settles ok (at t = "), std::string::npos) << fromJson.out;

    // The paper's configuration keeps the paper's window.
    const Outcome paper = run("study " + example("pvtol.toml") +
                              " --trials 4 --batches 2 --batch-size 2 "
                              "--clock model --seed 2 --paper --solver fast");
    ASSERT_EQ(paper.code, 0) << paper.out;
    EXPECT_NE(paper.out.find(", T = 0.5 s, eps"), std::string::npos) << paper.out;
    EXPECT_EQ(paper.out.find("T_max"), std::string::npos) << paper.out;
    // A dwell that T_max cannot hold is refused before anything runs.
    const Outcome refused = run("study " + example("pvtol.toml") +
                                " --trials 4 --batches 2 --batch-size 2 "
                                "--clock model --T 20");
    EXPECT_EQ(refused.code, 2) << refused.out;
    EXPECT_NE(refused.out.find("the loop could never settle: its dwell (20 s, the window T by default) is longer "
                               "than T_max (10 s)"),
              std::string::npos)
        << refused.out;
}

TEST(Cli, ANumericalFailureAtAlphaZeroDoesNotEndEveryCandidate)
{
    // Stiff: the cheapest setting predicts with RK4 steps of 10 tau, which blow up; every larger
    // alpha works. All sigma share that setting.
    const std::string doc = tmp("stiff.toml");
    std::ofstream(doc) << "name = \"stiff\"\ntau = 0.005\n[variables]\nx = [\"x\"]\nu = [\"u\"]\n[controls]\n"
                          "min = [-1]\nmax = [1]\n[ode]\nx = \"-100*x^3 + u\"\n[cost]\nstage = \"x^2 + 0.1*u^2\"\n"
                          "terminal = \"x^2\"\n[scenario.x0]\nx = \"uniform(0.5, 1)\"\n";
    const std::string json = tmp("stiff.json");
    const Outcome r =
        run("study " + doc + " --trials 6 --batches 2 --batch-size 3 --clock model --alpha-search admissible --json " +
            json);
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("admissible settings: 6 of 6"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("note: the cheapest setting, alpha = 0 (the same for every candidate: kappa 10, n_steps 1"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("RK4 steps of 0.05 s (10 tau: tau_u = 10 tau, from kappa's upper bound, in 1 step, from "
                         "mu_d's lower bound 0; a larger --mu-min or a smaller --kappa-max avoids it)"),
              std::string::npos)
        << r.out;
    // The paper's search excludes them all there, and records the setting that failed.
    const Outcome paper = run("study " + doc +
                              " --trials 6 --batches 2 --batch-size 3 --clock model --alpha-search "
                              "realtime --json " +
                              json);
    ASSERT_EQ(paper.code, 0) << paper.out;
    EXPECT_NE(paper.out.find("6 (1 setting) x numerical failure at alpha = 0"), std::string::npos) << paper.out;
    const auto j = readJson(json);
    for (const auto& c : j.at("candidates")) {
        EXPECT_EQ(c.at("exclusion").at("condition"), "failure");
        EXPECT_EQ(c.at("pi").at("kappa"), 10) << "the setting that failed, alpha = 0";
        EXPECT_EQ(c.at("pi").at("N_pred"), 5);
        EXPECT_EQ(c.at("pi").at("max_iter"), 5);
    }
}

TEST(Cli, TheFrontCountsDistinctSettingsAndListIsTold)
{
    // On the cart-pole several sigma reach the same settings of the front: each is listed once,
    // with how many candidates it is, and `list` counts every candidate of the study.
    const std::string project = tmp("cartpole-front.mpcproj");
    removeProject(project);
    const Outcome r =
        run("study " + example("cartpole.toml") +
            " --trials 8 --batches 2 --batch-size 3 --clock model --alpha-search front --project " + project);
    ASSERT_EQ(r.code, 0) << r.out;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.out, m, std::regex(R"(certified front \((\d+) settings \((\d+) candidates\))")))
        << r.out;
    const int distinct = std::stoi(m[1]), candidates = std::stoi(m[2]);
    EXPECT_LT(distinct, candidates);
    const std::string table = r.out.substr(static_cast<size_t>(m.position(0)));
    int rows = 0, times = 0;
    std::istringstream lines(table.substr(table.find('\n', table.find("alpha  times")) + 1));
    for (std::string line; std::getline(lines, line) && line.rfind("  load from", 0) != 0;) {
        ++rows;
        times += std::stoi(line.substr(line.find_last_of(' ') + 1));
    }
    EXPECT_EQ(rows, distinct);
    EXPECT_EQ(times, candidates);
    std::smatch all;
    ASSERT_TRUE(std::regex_search(r.out, all, std::regex(R"(admissible settings: \d+ of (\d+))")));
    const Outcome l = run("list " + project);
    EXPECT_NE(l.out.find(std::string(all[1]) + " candidates"), std::string::npos) << l.out;
}

TEST(Cli, AConstraintExclusionNamesTheConstraintWhenAndByHowMuch)
{
    const std::string json = tmp("tight.json");
    const Outcome study = run("study " + example("pvtol.toml") +
                              " --trials 4 --batches 2 --batch-size 3 --clock model --c-max 0.001 --json " + json);
    ASSERT_EQ(study.code, 0) << study.out;
    int named = 0;
    const nlohmann::json results = readJson(json);
    for (const auto& c : results["candidates"])
        if (c["exclusion"]["condition"] == "constraints") {
            const std::string d = c["exclusion"]["detail"];
            // "thetadot_lower violated by 6.03 % at t = 0.08 s (c_max = 0.1 %)"
            EXPECT_NE(d.find(" violated by "), std::string::npos) << d;
            EXPECT_NE(d.find(" % at t = "), std::string::npos) << d;
            EXPECT_NE(d.find(" s (c_max = 0.1 %)"), std::string::npos) << d;
            EXPECT_TRUE(d.rfind("thetadot_", 0) == 0 || d.rfind("theta_", 0) == 0) << d;
            ++named;
        }
    EXPECT_GT(named, 0) << study.out;
    // and the report gives one case of it in those words
    const size_t eg = study.out.find("x constraints at alpha_hat\n                  e.g. candidate ");
    ASSERT_NE(eg, std::string::npos) << study.out;
    EXPECT_NE(study.out.find(" violated by ", eg), std::string::npos) << study.out;

    // simulate --out: one column per constraint and rate limit, whose largest is the violation
    const std::string out = tmp("moves.csv");
    const Outcome sim = run("simulate " + example("cstr_hours.toml") +
                            " --clock model --c-max 0.001 --setting kappa=2,mu_d=0.5,N_pred=10,n_ctr=4,rho_f=10,"
                            "rho_cstr=1e6,max_iter=10 --out " +
                            out);
    ASSERT_EQ(sim.code, 0) << sim.out;
    std::ifstream f(out);
    std::string header, line;
    std::getline(f, header);
    EXPECT_NE(header.find(",violation T.min,violation T.max,violation Tc.rate"), std::string::npos) << header;
    int rows = 0;
    double largest = 0;
    while (std::getline(f, line)) {
        std::vector<double> v;
        std::stringstream ss(line);
        std::string cell;
        while (std::getline(ss, cell, ','))
            v.push_back(cell.empty() ? NAN : std::strtod(cell.c_str(), nullptr));
        ASSERT_GE(v.size(), 11u);
        const double each = std::max({v[v.size() - 3], v[v.size() - 2], v[v.size() - 1]}); // the last three
        EXPECT_EQ(v[4], each) << "row " << rows;
        largest = std::max(largest, each);
        ++rows;
    }
    EXPECT_GT(rows, 10);
    EXPECT_GT(largest, 0.0) << "a violation to see";
}

TEST(Cli, UsageErrorsExitTwoAndOptionsSayWhatTheyDo)
{
    // An unknown name of an option is a usage error (status 2), whichever option it is.
    const std::string base = "study " + example("pvtol.toml") + " --trials 2 --batches 1 --batch-size 1 --clock model";
    for (const char* bad : {" --solver quick", " --horizon 10", " --delay later", " --signals maybe"}) {
        const Outcome o = run(base + bad);
        EXPECT_EQ(o.code, 2) << bad << "\n" << o.out;
    }
    // limited-memory is Ipopt's: refused with the fast solver, not run as Gauss-Newton
    const Outcome lm = run(base + " --hessian limited-memory");
    EXPECT_EQ(lm.code, 2) << lm.out;
    EXPECT_NE(lm.out.find("limited-memory is Ipopt's"), std::string::npos) << lm.out;
    EXPECT_EQ(lm.out.find("study: study:"), std::string::npos) << lm.out;
    const Outcome sim = run("simulate " + example("pvtol.toml") + " --clock model --hessian limited-memory");
    EXPECT_EQ(sim.code, 2) << sim.out;
    // check counts one output in the singular
    const Outcome check = run("check " + example("pvtol.toml"));
    EXPECT_NE(check.out.find("(1 output, 1 not structurally zero)"), std::string::npos) << check.out;
    EXPECT_EQ(check.out.find("1 outputs"), std::string::npos) << check.out;
}
