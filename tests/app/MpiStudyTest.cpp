// Studies under mpirun as a cluster user runs them: the same answers as one job, and a rank that
// dies ends the job at once, leaves no process behind and loses nothing `resume` needs.
#include "CliSupport.h"

#include <sqlite3.h>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>

using namespace mpct::test;

namespace {

const std::string kStudy =
    " --trials 40 --batches 4 --batch-size 3 --dev-acc 0.005 --clock model --solver fast --seed 3";

/// `mpctuner ARGS` on `ranks` ranks; every rank carries MPCT_TEST_TAG=`tag` (to find them).
std::string mpirunCommand(int ranks, const std::string& tag, const std::string& args)
{
    return std::string(MPCT_MPIEXEC) + " --allow-run-as-root --oversubscribe -n " + std::to_string(ranks) +
           " -x MPCT_TEST_TAG=" + tag + " " + MPCT_BINARY_DIR + "/app/mpctuner " + args;
}

/// The pids of the processes whose environment holds MPCT_TEST_TAG=`tag` (and, if `rank` >= 0,
/// OMPI_COMM_WORLD_RANK=`rank`).
std::vector<pid_t> tagged(const std::string& tag, int rank = -1)
{
    std::vector<pid_t> pids;
    for (const auto& e : std::filesystem::directory_iterator("/proc")) {
        const std::string name = e.path().filename();
        if (name.find_first_not_of("0123456789") != std::string::npos)
            continue;
        std::ifstream f(e.path() / "environ", std::ios::binary);
        std::string env((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
        env.insert(env.begin(), '\0');
        if (env.find(std::string("\0MPCT_TEST_TAG=", 15) + tag + '\0') == std::string::npos)
            continue;
        if (rank >= 0 &&
            env.find(std::string("\0OMPI_COMM_WORLD_RANK=", 22) + std::to_string(rank) + '\0') == std::string::npos)
            continue;
        pids.push_back(static_cast<pid_t>(std::stol(name)));
    }
    return pids;
}

/// "" when no process carries `tag` (waiting up to 10 s: on a loaded machine a rank may still be
/// exiting when its launcher has returned), else the pids and command lines left.
std::string leftBehind(const std::string& tag)
{
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    std::vector<pid_t> left = tagged(tag);
    while (!left.empty() && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        left = tagged(tag);
    }
    std::string what;
    for (pid_t pid : left) {
        std::ifstream f("/proc/" + std::to_string(pid) + "/cmdline", std::ios::binary);
        std::string cmd((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
        std::replace(cmd.begin(), cmd.end(), '\0', ' ');
        what += std::to_string(pid) + ": " + cmd + "\n";
    }
    return what;
}

void expectSameAnswer(const nlohmann::json& a, const nlohmann::json& b, const std::string& what)
{
    EXPECT_EQ(a["candidates"], b["candidates"]) << what;
    EXPECT_EQ(a["admissible"], b["admissible"]) << what;
    EXPECT_EQ(a["excluded_after_batch"], b["excluded_after_batch"]) << what;
}

} // namespace

TEST(MpiStudy, ThreeRanksGiveTheAnswerOfOneJobWithEitherSolver)
{
    removeProject(tmp("one.mpcproj"));
    removeProject(tmp("mpi.mpcproj"));
    const Outcome one = run("study " + example("pvtol.toml") + kStudy + " --jobs 1 --project " + tmp("one.mpcproj") +
                            " --json " + tmp("one.json"));
    ASSERT_EQ(one.code, 0) << one.out;
    const Outcome mpi = shell(mpirunCommand(3, "same",
                                            "study " + example("pvtol.toml") + kStudy + " --project " +
                                                tmp("mpi.mpcproj") + " --json " + tmp("mpi.json")));
    ASSERT_EQ(mpi.code, 0) << mpi.out;
    EXPECT_NE(mpi.out.find("evaluating on 2 MPI ranks"), std::string::npos) << mpi.out;
    EXPECT_NE(mpi.out.find("with 2 MPI evaluator ranks"), std::string::npos) << mpi.out;
    const auto j1 = readJson(tmp("one.json")), jm = readJson(tmp("mpi.json"));
    expectSameAnswer(j1, jm, "fast solver");
    EXPECT_EQ(j1["evaluations_run"], jm["evaluations_run"]);
    // What the scaling model reads: every request counted, in rounds, with its traffic.
    const auto& ex = jm["execution"];
    EXPECT_EQ(ex["ranks"], 3);
    EXPECT_EQ(ex["requests"], jm["evaluations_run"]);
    long inRounds = 0;
    for (const auto& r : ex["rounds"])
        inRounds += static_cast<long>(r.size());
    EXPECT_EQ(inRounds, jm["evaluations_run"].get<long>());
    EXPECT_GT(ex["bytes_per_outcome"].get<double>(), ex["bytes_per_request"].get<double>());
    // Rank 0 wrote the project file, as one job does.
    EXPECT_EQ(run("export " + tmp("mpi.mpcproj") + " --format csv").out,
              run("export " + tmp("one.mpcproj") + " --format csv").out);
    EXPECT_EQ(leftBehind("same"), "") << "processes left behind";

    // Ipopt (one process per rank, as its solver needs), a small study.
    const std::string ipopt = "study " + example("pvtol.toml") +
                              " --trials 3 --batches 2 --batch-size 1 --dev-acc 0.3 --clock model --solver ipopt "
                              "--seed 3 --json ";
    ASSERT_EQ(run(ipopt + tmp("ipopt1.json")).code, 0);
    const Outcome im = shell(mpirunCommand(3, "ipopt", ipopt + tmp("ipoptm.json")));
    ASSERT_EQ(im.code, 0) << im.out;
    expectSameAnswer(readJson(tmp("ipopt1.json")), readJson(tmp("ipoptm.json")), "ipopt");

    // One rank: nothing changes (no evaluator ranks, so the study runs as one job).
    const Outcome single =
        shell(mpirunCommand(1, "single", "study " + example("pvtol.toml") + kStudy + " --json " + tmp("single.json")));
    ASSERT_EQ(single.code, 0) << single.out;
    EXPECT_EQ(single.out.find("MPI"), std::string::npos) << single.out;
    expectSameAnswer(j1, readJson(tmp("single.json")), "one rank");
}

TEST(MpiStudy, AKilledEvaluatorRankEndsTheJobAndResumeReachesTheUninterruptedAnswer)
{
    removeProject(tmp("full.mpcproj"));
    const Outcome ref = run("study " + example("pvtol.toml") + kStudy + " --project " + tmp("full.mpcproj") +
                            " --json " + tmp("full.json"));
    ASSERT_EQ(ref.code, 0) << ref.out;
    const auto jref = readJson(tmp("full.json"));
    const int total = jref["evaluations_run"].get<int>();

    // Killed twice at different points; resumed under MPI the first time, alone the second.
    for (const bool resumeWithMpi : {true, false}) {
        const std::string proj = tmp("killed.mpcproj");
        removeProject(proj);
        const std::string tag = resumeWithMpi ? "kill1" : "kill2";
        const int killAt = resumeWithMpi ? 8 : 30;
        const std::string log = tmp(tag + ".log");
        const std::string cmd =
            mpirunCommand(3, tag, "study " + example("pvtol.toml") + kStudy + " --project " + proj) + " > " + log +
            " 2>&1";
        pid_t launcher = 0;
        const char* argv[] = {"/bin/sh", "-c", cmd.c_str(), nullptr};
        ASSERT_EQ(posix_spawn(&launcher, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ), 0);
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
        while ((std::filesystem::exists(proj) ? storedEvaluations(proj) : 0) < killAt &&
               std::chrono::steady_clock::now() < deadline)
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        const auto rank1 = tagged(tag, 1);
        ASSERT_EQ(rank1.size(), 1u) << "evaluator rank 1 not found (study finished before the kill?)";
        ::kill(rank1.front(), SIGKILL);
        const auto killed = std::chrono::steady_clock::now();

        // The launcher notices and ends the job: within seconds, non-zero, nothing left running.
        int status = 0;
        pid_t ended = 0;
        while ((ended = ::waitpid(launcher, &status, WNOHANG)) == 0 &&
               std::chrono::steady_clock::now() - killed < std::chrono::seconds(30))
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        ASSERT_EQ(ended, launcher) << "mpirun still running 30 s after an evaluator rank was killed";
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
        EXPECT_LT(seconds, 10.0);
        EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) != 0) << "status " << status;
        EXPECT_EQ(leftBehind(tag), "") << "processes of the killed job are left";

        const int stored = storedEvaluations(proj);
        ASSERT_GE(stored, killAt);
        ASSERT_LT(stored, total);
        const std::string resume = "resume " + proj + " --json " + tmp(tag + ".json");
        const Outcome res = resumeWithMpi ? shell(mpirunCommand(3, tag + "r", resume)) : run(resume);
        ASSERT_EQ(res.code, 0) << res.out;
        EXPECT_NE(res.out.find("resuming: " + std::to_string(stored) + " evaluations already stored"),
                  std::string::npos)
            << res.out;
        const auto jres = readJson(tmp(tag + ".json"));
        expectSameAnswer(jres, jref, tag);
        EXPECT_EQ(jres["evaluations_run"].get<int>() + stored, total) << "nothing finished is redone";
        EXPECT_EQ(leftBehind(tag + "r"), "");
    }
}
