// The executors: threads of this process and worker processes, each against a fake and
// against trouble (an evaluator that throws, a worker that dies, one that answers garbage).
#include "../TestProblems.h"
#include "exec/ThreadExecutor.h"
#include "exec/WorkerPool.h"
#include "session/StudySession.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>

using namespace mpct;

namespace {

std::vector<EvalRequest> requests(int n)
{
    std::vector<EvalRequest> r;
    for (int i = 0; i < n; ++i)
        r.push_back(EvalRequest{DesignVector{}, i, EvalMode::All, SolverKind::Fast});
    return r;
}

/// Answers request i with one scenario of cost i. The first call of each evaluator waits until
/// `started` evaluators have begun: proof that they run at the same time.
struct Echo final : Evaluator {
    std::mutex& mu;
    std::condition_variable& cv;
    int& started;
    int needed;
    bool first = true;
    std::set<std::thread::id>& threads;
    Echo(std::mutex& m, std::condition_variable& c, int& s, int n, std::set<std::thread::id>& t)
        : mu(m), cv(c), started(s), needed(n), threads(t)
    {
    }
    BatchEvaluation evaluate(const EvalRequest& r, const std::function<bool()>& = {}) override
    {
        {
            std::unique_lock<std::mutex> lock(mu);
            threads.insert(std::this_thread::get_id());
            if (first) {
                first = false;
                ++started;
                cv.notify_all();
                cv.wait_for(lock, std::chrono::seconds(10), [&] { return started >= needed; });
            }
        }
        BatchEvaluation e;
        ScenarioOutcome o;
        o.cost = r.batch;
        e.scenarios.push_back(o);
        return e;
    }
};

std::string script(const std::string& name, const std::string& body)
{
    const std::string dir = std::string(MPCT_BINARY_DIR) + "/tests/exec_tmp";
    std::filesystem::create_directories(dir);
    const std::string path = dir + "/" + name;
    std::ofstream(path) << "#!/bin/sh\n" << body;
    ::chmod(path.c_str(), 0755);
    return path;
}

WorkerSetup setup() { return test::pvtolSetup({{Scenario{{1, -1, 0.3, 0, 0, 0}, {0.04, 1.0}, {0, 0, 1, M_PI}}}}); }

/// True if this process has no child left (nothing to reap, nothing running).
bool noChildren() { return ::waitpid(-1, nullptr, WNOHANG) < 0 && errno == ECHILD; }

} // namespace

TEST(ThreadExecutor, TwoThreadsShareTheRequestsAndReportOnTheCallingThread)
{
    std::mutex mu;
    std::condition_variable cv;
    int started = 0;
    std::set<std::thread::id> threads;
    ThreadExecutor ex(2, [&] { return std::make_unique<Echo>(mu, cv, started, 2, threads); });
    const auto reqs = requests(40);
    std::vector<int> seen(reqs.size(), 0);
    const auto caller = std::this_thread::get_id();
    bool onCaller = true;
    ex.run(reqs,
           [&](size_t i, const BatchEvaluation& e) {
               ++seen[i];
               onCaller = onCaller && std::this_thread::get_id() == caller;
               EXPECT_EQ(e.scenarios.at(0).cost, static_cast<double>(reqs[i].batch));
           },
           {});
    EXPECT_EQ(started, 2); // both evaluators were running at once
    EXPECT_EQ(threads.size(), 2u);
    EXPECT_TRUE(onCaller);
    for (int n : seen)
        EXPECT_EQ(n, 1);
}

TEST(ThreadExecutor, AnEvaluatorErrorReachesTheCaller)
{
    struct Throws final : Evaluator {
        BatchEvaluation evaluate(const EvalRequest& r, const std::function<bool()>& = {}) override
        {
            if (r.batch == 7)
                throw std::runtime_error("evaluator broke on 7");
            return BatchEvaluation{{ScenarioOutcome{}}};
        }
    };
    ThreadExecutor ex(2, [] { return std::make_unique<Throws>(); });
    EXPECT_THROW(
        {
            try {
                ex.run(requests(20), [](size_t, const BatchEvaluation&) {}, {});
            } catch (const std::runtime_error& e) {
                EXPECT_STREQ(e.what(), "evaluator broke on 7");
                throw;
            }
        },
        std::runtime_error);
}

TEST(ThreadExecutor, ACancelStopsHandingOutRequests)
{
    struct Slow final : Evaluator {
        BatchEvaluation evaluate(const EvalRequest&, const std::function<bool()>& = {}) override
        {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            return BatchEvaluation{{ScenarioOutcome{}}};
        }
    };
    ThreadExecutor ex(2, [] { return std::make_unique<Slow>(); });
    int done = 0;
    ex.run(
        requests(200), [&](size_t, const BatchEvaluation&) { ++done; }, [&] { return done >= 10; });
    EXPECT_GE(done, 10);
    EXPECT_LT(done, 200);
}

// The study's own threaded path (StudySession with jobs 2: ThreadExecutor, one ClosedLoopEvaluator
// per thread sharing the immutable model, the tap) against the serial one, while a reader polls the
// tap as the workbench's live view does. The ThreadSanitizer build runs this to look for races.
TEST(ThreadExecutor, AStudyOnTwoThreadsIsTheSerialStudyWhileALiveViewPolls)
{
    StudyOptions o = recommendedStudyOptions();
    o.nTrials = 6;
    o.nBatches = 2;
    o.batchSize = 3;
    o.eval.clock = ClockKind::Model;
    o.eval.solverKind = SolverKind::Fast;
    o.eval.sim.horizon = Horizon::Window; // short loops: the test is about threads
    const std::string text = setup().problemText;
    auto runWith = [&](int jobs, ClosedLoopTap* tap) {
        auto session = StudySession::create(nullptr, text, "pvtol.toml", o);
        SessionOptions so;
        so.jobs = jobs;
        so.tap = tap;
        return session->run(so, nullptr).candidates;
    };
    const auto serial = runWith(1, nullptr);
    ClosedLoopTap tap(0.0);
    std::atomic<bool> stop{false};
    int seen = 0;
    std::thread reader([&] {
        long serialSeen = 0;
        while (!stop.load())
            if (auto s = tap.newerThan(serialSeen)) {
                serialSeen = s->serial;
                seen += s->result.t.empty() ? 0 : 1;
            }
    });
    const auto threaded = runWith(2, &tap);
    stop = true;
    reader.join();
    EXPECT_GT(seen, 0) << "the live view saw closed loops of the threads";
    ASSERT_EQ(threaded.size(), serial.size());
    for (size_t i = 0; i < serial.size(); ++i)
        EXPECT_TRUE(threaded[i] == serial[i])
            << "candidate " << i << ": " << threaded[i].pi.str() << " vs " << serial[i].pi.str();
}

TEST(WorkerPool, RealWorkersGiveTheInProcessOutcomes)
{
    const WorkerSetup s = setup();
    ClosedLoopEvaluator local(OcpModel::compile(*readProblem(s.problemText, s.problemFile).problem), s.batches,
                              s.options);
    std::vector<EvalRequest> reqs;
    for (int N : {6, 9, 12})
        reqs.push_back(EvalRequest{DesignVector::parse("kappa=2,mu_d=0.5,N_pred=" + std::to_string(N) +
                                                       ",n_ctr=3,rho_f=10,rho_cstr=1e6,max_iter=8"),
                                   0, EvalMode::All, SolverKind::Fast});
    {
        WorkerPool pool(std::string(MPCT_BINARY_DIR) + "/app/mpctuner", 2, s);
        int done = 0;
        pool.run(reqs,
                 [&](size_t i, const BatchEvaluation& e) {
                     ++done;
                     EXPECT_EQ(e, local.evaluate(reqs[i])) << i;
                 },
                 {});
        EXPECT_EQ(done, 3);
    }
    EXPECT_TRUE(noChildren());
}

TEST(WorkerPool, AWorkerThatDiesEndsTheRunWithAMessage)
{
    const std::string dies = script("dies.sh", "read setup\nread request\nexit 3\n");
    {
        WorkerPool pool(dies, 2, setup());
        try {
            pool.run(requests(4), [](size_t, const BatchEvaluation&) { ADD_FAILURE() << "no result expected"; }, {});
            ADD_FAILURE() << "expected an error";
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find("ended unexpectedly while evaluating request"), std::string::npos)
                << e.what();
        }
    }
    EXPECT_TRUE(noChildren());
}

TEST(WorkerPool, AWorkerThatAnswersGarbageEndsTheRunWithAMessage)
{
    const std::string garbage = script("garbage.sh", "read setup\nread request\necho 'this is not json'\nread more\n");
    {
        WorkerPool pool(garbage, 1, setup());
        try {
            pool.run(requests(2), [](size_t, const BatchEvaluation&) {}, {});
            ADD_FAILURE() << "expected an error";
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find("answered something that is not a result (not valid JSON"),
                      std::string::npos)
                << e.what();
        }
    }
    EXPECT_TRUE(noChildren());
}

TEST(WorkerPool, AWorkerThatCannotStartLeavesNoProcessBehind)
{
    try {
        WorkerPool missing("/nonexistent/mpctuner", 2, setup());
        ADD_FAILURE() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("cannot start the worker /nonexistent/mpctuner"), std::string::npos)
            << e.what();
    }
    EXPECT_TRUE(noChildren());
    // The first worker starts and waits; the second ends before reading its set-up (larger
    // than a pipe holds, so writing it fails): the constructor fails, and the first worker must
    // not be left behind.
    const std::string lock = std::string(MPCT_BINARY_DIR) + "/tests/exec_tmp/first";
    std::filesystem::remove_all(lock);
    const std::string once =
        script("once.sh", "if mkdir '" + lock +
                              "' 2>/dev/null; then\n  read setup\n  while read r; do :; done\nelse\n  exit 1\nfi\n");
    WorkerSetup big = setup();
    big.batches.assign(1, std::vector<Scenario>(5000, big.batches[0][0]));
    try {
        WorkerPool pool(once, 2, big);
        ADD_FAILURE() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("ended before it took its set-up"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(noChildren());
}
