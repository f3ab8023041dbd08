#include "cluster/MpiCluster.h"

#include <mpi.h>

#include <chrono>
#include <deque>
#include <limits>
#include <map>
#include <stdexcept>
#include <thread>

namespace mpct {

namespace {

// Message tags. From rank 0: a study's set-up, a request, the end of a study, the end of the
// job. From an evaluator rank: its answer to a set-up ("" or why it failed), an outcome line.
enum Tag : int { kSetup = 1, kRequest, kEndStudy, kQuit, kReady, kOutcome };

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

void send(const std::string& text, int to, Tag tag)
{
    if (text.size() > static_cast<size_t>(std::numeric_limits<int>::max()))
        throw std::runtime_error("a message of " + std::to_string(text.size()) +
                                 " bytes is more than one MPI message carries (2^31 - 1)");
    MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

std::string receive(const MPI_Status& probed)
{
    int n = 0;
    MPI_Get_count(&probed, MPI_CHAR, &n);
    std::string text(static_cast<size_t>(n), '\0');
    MPI_Recv(text.data(), n, MPI_CHAR, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    return text;
}

// Waits for a message without spinning: a blocking receive polls the network at full speed,
// which on an oversubscribed node (mpirun --oversubscribe) takes the core an evaluator needs.
// The sleep grows to 1 ms, small against a request's tens of milliseconds.
MPI_Status waitForMessage(int source, int tag)
{
    MPI_Status st;
    int flag = 0;
    auto nap = std::chrono::microseconds(20);
    for (;;) {
        MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &st);
        if (flag)
            return st;
        std::this_thread::sleep_for(nap);
        nap = std::min(nap * 2, std::chrono::microseconds(1000));
    }
}

class MpiExecutor final : public Executor {
public:
    MpiExecutor(int ranks, MpiTraffic& traffic) : m_inFlight(static_cast<size_t>(ranks)), m_traffic(traffic) {}

    int workers() const override { return static_cast<int>(m_inFlight.size()) - 1; } // rank 0 hands out

    ~MpiExecutor() override
    {
        // Outcomes still owed (a cancelled or failed round) are received and dropped, so that
        // no rank is left blocked in a send; then every rank forgets the study.
        while (owed() > 0) {
            try {
                takeOutcome();
            } catch (const std::exception&) {
                // a rank's error for a request nobody waits for: it answered, which is all that matters
            }
        }
        for (size_t r = 1; r < m_inFlight.size(); ++r)
            send(std::string(), static_cast<int>(r), kEndStudy);
    }

    void run(const std::vector<EvalRequest>& requests, const std::function<void(size_t, const BatchEvaluation&)>& done,
             const std::function<bool()>& cancelled) override
    {
        m_round.clear();
        m_traffic.rounds.emplace_back();
        size_t next = 0, finished = 0;
        auto dispatch = [&](size_t r) {
            while (m_inFlight[r].size() < static_cast<size_t>(MpiCluster::kInFlight) && next < requests.size() &&
                   !(cancelled && cancelled())) {
                const long wire = m_nextWire++;
                const std::string line = protocol::encodeRequest(wire, requests[next]);
                send(line, static_cast<int>(r), kRequest);
                m_traffic.requestBytes += static_cast<double>(line.size());
                ++m_traffic.requests;
                m_inFlight[r].push_back(wire);
                m_round[wire] = next++;
            }
        };
        const auto t0 = Clock::now();
        for (size_t r = 1; r < m_inFlight.size(); ++r)
            dispatch(r);
        m_traffic.coordinatorSeconds += since(t0);
        while (finished < next) {
            if (cancelled && cancelled())
                break; // what is still owed is dropped by the destructor; a resumed study redoes it
            const auto [rank, wire, outcome, t1] = takeOutcome();
            const auto it = m_round.find(wire);
            if (it != m_round.end()) { // not an outcome of an earlier, cancelled round
                m_traffic.rounds.back().push_back(outcome.seconds);
                ++finished;
                done(it->second, outcome);
                m_round.erase(it);
            }
            dispatch(rank);
            m_traffic.coordinatorSeconds += since(t1);
        }
    }

private:
    struct Outcome {
        size_t rank;
        long wire;
        BatchEvaluation outcome;
        Clock::time_point received;
    };

    size_t owed() const
    {
        size_t n = 0;
        for (const auto& q : m_inFlight)
            n += q.size();
        return n;
    }

    // The next outcome from any rank (each rank answers its requests in the order it got them).
    Outcome takeOutcome()
    {
        const MPI_Status st = waitForMessage(MPI_ANY_SOURCE, kOutcome);
        const auto t1 = Clock::now();
        const std::string line = receive(st);
        m_traffic.outcomeBytes += static_cast<double>(line.size());
        const size_t r = static_cast<size_t>(st.MPI_SOURCE);
        const std::string who = "MPI rank " + std::to_string(r);
        if (r >= m_inFlight.size() || m_inFlight[r].empty())
            throw std::runtime_error(who + " sent an outcome nobody asked for");
        const long expected = m_inFlight[r].front();
        m_inFlight[r].pop_front();
        long wire = -1;
        BatchEvaluation e;
        try {
            e = protocol::decodeResult(line, wire);
        } catch (const codec::DecodeError& bad) {
            throw std::runtime_error(who + " answered something that is not a result (" + bad.what() + ")");
        } catch (const std::runtime_error& failed) {
            throw std::runtime_error(who + ": " + failed.what());
        }
        if (wire != expected)
            throw std::runtime_error(who + " answered request " + std::to_string(wire) + ", expected " +
                                     std::to_string(expected));
        return Outcome{r, wire, std::move(e), t1};
    }

    std::vector<std::deque<long>> m_inFlight; ///< per rank (index 0, rank 0, stays empty)
    std::map<long, size_t> m_round;           ///< request sent -> its index in the current round
    long m_nextWire = 0;
    MpiTraffic& m_traffic;
};

} // namespace

std::string mpiLibraryVersion()
{
    char text[MPI_MAX_LIBRARY_VERSION_STRING];
    int n = 0;
    MPI_Get_library_version(text, &n);
    std::string s(text, static_cast<size_t>(n));
    const size_t end = s.find_first_of(",\n");
    return end == std::string::npos ? s : s.substr(0, end);
}

MpiCluster::MpiCluster(int* argc, char*** argv, int launcherRanks)
{
    // Only the main thread talks to MPI (the study's observers run on it).
    int provided = 0;
    if (MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
        throw std::runtime_error("MPI_Init failed");
    MPI_Comm_rank(MPI_COMM_WORLD, &m_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &m_size);
    // Another library's MPI stand-ins (sequential MUMPS has some) answering instead of MPI's
    // would make every rank rank 0 of 1: all of them would run the study. Refuse instead.
    if (const int launched = launcherRanks; launched > 0 && launched != m_size)
        throw std::runtime_error("the launcher started " + std::to_string(launched) + " ranks but MPI counts " +
                                 std::to_string(m_size) +
                                 ": the binary calls another library's MPI functions (see app/CMakeLists.txt)");
}

MpiCluster::~MpiCluster()
{
    if (m_rank == 0)
        for (int r = 1; r < m_size; ++r)
            send(std::string(), r, kQuit);
    MPI_Finalize();
}

int MpiCluster::serve(const RemoteEvaluatorFactory& make)
{
    std::unique_ptr<RemoteEvaluator> eval;
    for (;;) {
        const MPI_Status st = waitForMessage(0, MPI_ANY_TAG);
        const std::string text = receive(st);
        switch (st.MPI_TAG) {
        case kSetup: {
            std::string why;
            eval = make(text, why);
            send(eval ? std::string() : why, 0, kReady);
            break;
        }
        case kRequest:
            send(eval ? eval->answer(text) : protocol::encodeError(-1, "request before any set-up"), 0, kOutcome);
            break;
        case kEndStudy: eval.reset(); break;
        case kQuit: return 0;
        default: break; // not ours: ignored
        }
    }
}

std::unique_ptr<Executor> MpiCluster::executor(const WorkerSetup& setup)
{
    if (m_rank != 0 || m_size < 2)
        throw std::logic_error("MpiCluster::executor: only rank 0 of a job of two ranks or more hands out work");
    const std::string line = protocol::encodeSetup(setup);
    for (int r = 1; r < m_size; ++r)
        send(line, r, kSetup);
    // Every rank answers; the first failure is the one reported (they all read the same text).
    std::string firstFailure;
    int failures = 0, failedRank = 0;
    for (int r = 1; r < m_size; ++r) {
        const MPI_Status st = waitForMessage(r, kReady);
        const std::string why = receive(st);
        if (!why.empty() && failures++ == 0) {
            firstFailure = why;
            failedRank = r;
        }
    }
    if (failures > 0) {
        for (int r = 1; r < m_size; ++r)
            send(std::string(), r, kEndStudy);
        throw std::runtime_error("the problem could not be set up on " + std::to_string(failures) + " of " +
                                 std::to_string(m_size - 1) + " evaluator ranks (rank " + std::to_string(failedRank) +
                                 ": " + firstFailure + ")");
    }
    return std::make_unique<MpiExecutor>(m_size, m_traffic);
}

} // namespace mpct
