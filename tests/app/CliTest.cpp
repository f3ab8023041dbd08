// The command line as a user runs it: check, certify, simulate and study, through the real
// binary in a subprocess.
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <string>
#include <sys/wait.h>

namespace {

struct Outcome {
    int code = -1;
    std::string out; ///< stdout and stderr together
};

Outcome run(const std::string& args)
{
    const std::string cmd = std::string(MPCT_BINARY_DIR) + "/app/mpctuner " + args + " 2>&1";
    Outcome r;
    FILE* p = ::popen(cmd.c_str(), "r");
    if (!p)
        return r;
    std::array<char, 4096> buf{};
    size_t n;
    while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0)
        r.out.append(buf.data(), n);
    const int status = ::pclose(p);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

std::string example(const char* name) { return std::string(MPCT_SOURCE_DIR) + "/resources/examples/" + name; }

std::string tmp(const std::string& name) { return std::string(MPCT_BINARY_DIR) + "/tests/" + name; }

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
                " --x0 1,-1,0.3,0,0,0 --q 0,0,1,3.14159 --T 3 --clock model --out " + csv);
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
    const std::string common = "study " + example("pvtol.toml") +
                               " --trials 6 --batches 3 --batch-size 2 --dev-acc 0.3 --clock model --seed 3 --json ";
    Outcome a = run(common + tmp("study_a.json") + " --jobs 1");
    ASSERT_EQ(a.code, 0) << a.out;
    Outcome b = run(common + tmp("study_b.json") + " --jobs 1");
    ASSERT_EQ(b.code, 0) << b.out;
    Outcome c = run(common + tmp("study_c.json") + " --jobs 2");
    ASSERT_EQ(c.code, 0) << c.out;
    const auto ja = readJson(tmp("study_a.json")), jb = readJson(tmp("study_b.json")), jc = readJson(tmp("study_c.json"));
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
}
