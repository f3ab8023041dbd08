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

namespace {

nlohmann::json readJson(const std::string& path)
{
    std::ifstream f(path);
    return nlohmann::json::parse(f);
}

} // namespace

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
    EXPECT_NE(source.out.find("sincos(x[2], "), std::string::npos) << source.out;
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
                    " --x0 1,-1,0.3,0,0,0 --q 0,0,1,3.14159 --T 3 --clock model --out " +
                    csv);
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("verdicts: real time ok, constraints ok"), std::string::npos) << r.out;
    std::ifstream f(csv);
    std::string header;
    std::getline(f, header);
    EXPECT_EQ(header, "t,y,z,theta,ydot,zdot,thetadot,u1,u2,violation,t_solver,J_ol,iterations");
    int rows = 0;
    std::string line, last;
    while (std::getline(f, line)) {
        ++rows;
        last = line;
    }
    EXPECT_EQ(rows, 151);
    EXPECT_EQ(last.rfind("3,", 0), 0u) << last;

    Outcome bad = run("simulate " + example("pvtol.toml") + " --setting kappa=0");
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
    EXPECT_EQ(ja["candidates"].size(), 6u);
    // The table and the statistics a user reads.
    EXPECT_NE(a.out.find("admissible settings:"), std::string::npos);
    EXPECT_NE(a.out.find("excluded after each batch:"), std::string::npos);
    EXPECT_NE(a.out.find("certificate:"), std::string::npos);
    // Something was decided by the dichotomy, not only by the shortcuts.
    bool interior = false;
    for (const auto& cand : ja["candidates"])
        interior = interior || (cand["alpha_hat"].get<double>() > 0 && cand["alpha_hat"].get<double>() < 1);
    EXPECT_TRUE(interior) << ja.dump(1);

    // Ipopt: --jobs 2 runs worker processes, with the same answer (a small study: Ipopt is
    // slow under the sanitizers).
    const std::string ipopt = "study " + example("pvtol.toml") +
                              " --trials 2 --batches 2 --batch-size 1 --dev-acc 0.3 --clock model --seed 3 --json ";
    ASSERT_EQ(run(ipopt + tmp("ipopt_1.json") + " --jobs 1").code, 0);
    const Outcome i2 = run(ipopt + tmp("ipopt_2.json") + " --jobs 2");
    ASSERT_EQ(i2.code, 0) << i2.out;
    EXPECT_EQ(readJson(tmp("ipopt_1.json"))["candidates"], readJson(tmp("ipopt_2.json"))["candidates"]);
    EXPECT_EQ(readJson(tmp("ipopt_1.json"))["options"]["evaluation"]["solver"], "ipopt");
}

namespace {
/// Evaluations in `project` so far, read while a study may be writing it (WAL allows that).
int storedEvaluations(const std::string& project)
{
    sqlite3* db = nullptr;
    int n = 0;
    if (sqlite3_open_v2(project.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
        sqlite3_stmt* q = nullptr;
        if (sqlite3_prepare_v2(db, "SELECT COUNT(*) FROM evaluations", -1, &q, nullptr) == SQLITE_OK &&
            sqlite3_step(q) == SQLITE_ROW)
            n = sqlite3_column_int(q, 0);
        sqlite3_finalize(q);
    }
    sqlite3_close(db);
    return n;
}

void removeProject(const std::string& p)
{
    for (const char* ext : {"", "-wal", "-shm"})
        std::filesystem::remove(p + ext);
}
} // namespace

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
    Outcome paper = run("study " + example("pvtol.toml") + common);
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
