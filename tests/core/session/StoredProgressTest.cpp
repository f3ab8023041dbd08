// A study that did not finish, as its project file holds it: storedProgress replays the
// algorithm over the stored evaluations alone and must land exactly where the run stopped.
#include "session/StudySession.h"
#include "store/StudyRecord.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace mpct;

namespace {

std::string pvtolText()
{
    std::ifstream f(std::string(MPCT_SOURCE_DIR) + "/resources/examples/pvtol.toml");
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

StudyOptions smallStudy()
{
    StudyOptions o = recommendedStudyOptions();
    o.nTrials = 8;
    o.nBatches = 5;
    o.batchSize = 2;
    o.seed = 4;
    o.eval.clock = ClockKind::Model;
    o.eval.sim.horizon = Horizon::Window;
    return o;
}

/// Cancels the study once `batches` batches of phase 2 are done.
struct StopAfter final : StudyObserver {
    int batches;
    bool stop = false;
    explicit StopAfter(int b) : batches(b) {}
    void batchFinished(int batch, int) override { stop = stop || batch >= batches; }
    bool cancelRequested() override { return stop; }
};

} // namespace

TEST(StoredProgress, AnInterruptedStudyIsWhereItsRunStopped)
{
    const std::string dir = std::string(MPCT_BINARY_DIR) + "/tests/session_tmp";
    std::filesystem::create_directories(dir);
    const std::string path = dir + "/interrupted.mpcproj";
    for (const char* ext : {"", "-wal", "-shm"})
        std::filesystem::remove(path + ext);
    auto store = ProjectStore::open(path, ProjectStore::Mode::Create);
    auto session = StudySession::create(store.get(), pvtolText(), "pvtol.toml", smallStudy());
    StopAfter observer(2);
    const StudyResult stopped = session->run(SessionOptions{}, &observer);
    ASSERT_TRUE(stopped.cancelled);
    const long id = session->studyId();
    session.reset();

    const StudyRecord record = loadStudy(*store, id);
    EXPECT_EQ(record.study.status, StudyStatus::Interrupted);
    EXPECT_TRUE(record.candidates.empty()) << "candidates are stored when a study ends";
    const StudyResult now = storedProgress(record, loadEvaluations(*store, record));
    EXPECT_TRUE(now.cancelled);
    ASSERT_EQ(now.candidates.size(), stopped.candidates.size());
    for (size_t i = 0; i < now.candidates.size(); ++i)
        EXPECT_TRUE(now.candidates[i] == stopped.candidates[i]) << "candidate " << i;
    EXPECT_EQ(now.evaluationsRun, 0) << "nothing is run";
    // Phase 1 and batches 1 and 2 are done: their exclusions are stored and the survivors carry
    // their partial costs.
    ASSERT_GE(record.excludedAfterBatch.size(), 3u);
    for (size_t b = 0; b < record.excludedAfterBatch.size(); ++b)
        EXPECT_EQ(record.excludedAfterBatch[b], now.excludedAfterBatch[b]) << b;
    int survivors = 0;
    for (const Candidate& c : now.candidates)
        if (c.status == Candidate::Status::Admissible) {
            ++survivors;
            EXPECT_GE(c.batchesPassed, 3) << c.index;
            EXPECT_GT(c.cumulatedCost, 0.0) << c.index;
        }
    EXPECT_GT(survivors, 0);
    // The replay writes nothing: the file still says the study is interrupted, with its evaluations.
    EXPECT_EQ(store->evaluationCount(id), record.study.evaluations);
    EXPECT_EQ(store->study(id).status, StudyStatus::Interrupted);
}
