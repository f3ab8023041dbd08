// A study that did not finish, as its project file holds it: storedProgress replays the
// algorithm over the stored evaluations alone and must land exactly where the run stopped.
#include "SessionFixtures.h"
#include "session/StudySession.h"
#include "store/StudyRecord.h"

#include <gtest/gtest.h>

using namespace mpct;
using namespace mpct::test;

namespace {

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
    auto store = ProjectStore::open(freshProjectPath("interrupted.mpcproj"), ProjectStore::Mode::Create);
    auto session = StudySession::create(store.get(), exampleText("pvtol.toml"), "pvtol.toml", smallStudy(8, 5, 2, 4));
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
