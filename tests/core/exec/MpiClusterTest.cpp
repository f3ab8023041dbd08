// The MPI executor on real ranks: run under `mpirun -n 3` (tests/CMakeLists.txt). Rank 0 runs
// these tests; ranks 1 and 2 only serve, as in a study.
#include "cluster/MpiCluster.h"
#include "../TestProblems.h"

#include <cstdlib>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace mpct;

namespace {

MpiCluster* g_cluster = nullptr; // the job's, made in main below

WorkerSetup setup()
{
    return test::pvtolSetup({{Scenario{{1, -1, 0.3, 0, 0, 0}, {0.04, 1.0}, {0, 0, 1, M_PI}}},
                             {Scenario{{-1, 1, -0.2, 0, 0, 0}, {0.04, 1.0}, {0, 0, 1, M_PI}}}});
}

/// Requests whose work differs (horizons from 4 to 4 + 2n), on both batches.
std::vector<EvalRequest> requests(int n)
{
    std::vector<EvalRequest> r;
    for (int i = 0; i < n; ++i)
        r.push_back(EvalRequest{DesignVector::parse("kappa=2,mu_d=0.5,N_pred=" + std::to_string(4 + 2 * i) +
                                                    ",n_ctr=3,rho_f=10,rho_cstr=1e6,max_iter=8"),
                                i % 2, EvalMode::All, SolverKind::Fast});
    return r;
}

ClosedLoopEvaluator localEvaluator(const WorkerSetup& s)
{
    return ClosedLoopEvaluator(OcpModel::compile(*readProblem(s.problemText, s.problemFile).problem), s.batches,
                               s.options);
}

} // namespace

TEST(MpiCluster, RanksGiveTheInProcessOutcomesForMoreRequestsThanTheyHoldAtOnce)
{
    ASSERT_EQ(g_cluster->size(), 3) << "run under mpirun -n 3";
    const WorkerSetup s = setup();
    ClosedLoopEvaluator local = localEvaluator(s);
    const auto reqs = requests(9); // more than 2 ranks x kInFlight
    const long before = g_cluster->traffic().requests;
    std::vector<int> seen(reqs.size(), 0);
    {
        auto ex = g_cluster->executor(s);
        ex->run(reqs,
                [&](size_t i, const BatchEvaluation& e) {
                    ASSERT_LT(i, reqs.size());
                    ++seen[i];
                    EXPECT_EQ(e, local.evaluate(reqs[i])) << i;
                    EXPECT_GT(e.seconds, 0.0); // the rank's own measurement came back
                },
                {});
    }
    EXPECT_EQ(seen, std::vector<int>(reqs.size(), 1));
    const MpiTraffic& t = g_cluster->traffic();
    EXPECT_EQ(t.requests - before, 9);
    ASSERT_FALSE(t.rounds.empty());
    EXPECT_EQ(t.rounds.back().size(), 9u);
    EXPECT_GT(t.requestBytes, 0.0);
    EXPECT_GT(t.outcomeBytes, t.requestBytes); // an outcome carries scenarios, a request one setting
}

TEST(MpiCluster, ASetUpThatFailsOnTheRanksIsReportedOnceAndTheRanksServeOn)
{
    WorkerSetup bad = setup();
    bad.problemText = "[problem]\nname = \"broken\"\nstates = [\"x\"\n"; // unterminated array
    try {
        g_cluster->executor(bad);
        FAIL() << "a problem no rank can compile gave an executor";
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("on 2 of 2 evaluator ranks (rank 1: "), std::string::npos) << what;
        EXPECT_EQ(what.find("rank 2"), std::string::npos) << "reported once: " << what;
        EXPECT_NE(what.find("pvtol.toml:"), std::string::npos) << "names the place: " << what;
    }
    // The ranks are still there and take the next study.
    const WorkerSetup s = setup();
    ClosedLoopEvaluator local = localEvaluator(s);
    const auto reqs = requests(3);
    int done = 0;
    g_cluster->executor(s)->run(reqs,
                                [&](size_t i, const BatchEvaluation& e) {
                                    ++done;
                                    EXPECT_EQ(e, local.evaluate(reqs[i]));
                                },
                                {});
    EXPECT_EQ(done, 3);
}

TEST(MpiCluster, OutcomesOfACancelledRoundNeverReachTheNextOne)
{
    const WorkerSetup s = setup();
    ClosedLoopEvaluator local = localEvaluator(s);
    auto ex = g_cluster->executor(s);
    const auto first = requests(8);
    int done = 0;
    ex->run(
        first, [&](size_t, const BatchEvaluation&) { ++done; }, [&] { return done >= 1; });
    EXPECT_GE(done, 1);
    EXPECT_LT(done, 8);
    // Outcomes of the first round still arrive; they must not be taken for the second's.
    auto second = requests(5);
    std::reverse(second.begin(), second.end());
    std::vector<int> seen(second.size(), 0);
    ex->run(second,
            [&](size_t i, const BatchEvaluation& e) {
                ++seen[i];
                EXPECT_EQ(e, local.evaluate(second[i])) << i;
            },
            {});
    EXPECT_EQ(seen, std::vector<int>(second.size(), 1));
}

TEST(MpiCluster, ARequestARankCannotEvaluateNamesTheRankAndTheRanksServeOn)
{
    const WorkerSetup s = setup();
    auto reqs = requests(4);
    reqs[2].batch = 7; // the set-up has two batches
    {
        auto ex = g_cluster->executor(s);
        try {
            ex->run(reqs, [](size_t, const BatchEvaluation&) {}, {});
            FAIL() << "an impossible request was answered";
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find("MPI rank "), std::string::npos) << e.what();
        }
    } // the executor collects what is still owed before the ranks forget the study
    int done = 0;
    g_cluster->executor(s)->run(requests(2), [&](size_t, const BatchEvaluation&) { ++done; }, {});
    EXPECT_EQ(done, 2);
}

int main(int argc, char** argv)
{
    // mpirun -n N (how this program runs) announces N; MPI must count the same.
    const char* announced = std::getenv("OMPI_COMM_WORLD_SIZE");
    MpiCluster cluster(&argc, &argv, announced ? std::atoi(announced) : 0);
    if (cluster.rank() > 0)
        return cluster.serve();
    g_cluster = &cluster;
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
