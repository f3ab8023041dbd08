// The time a project file records for a study: work time, written as the study runs (a kill
// keeps the time of every committed round), with the time it was held paused left out.
#include "SessionFixtures.h"
#include "session/StudySession.h"
#include "store/StudyRecord.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

using namespace mpct;
using namespace mpct::test;

namespace {

/// Reads the recorded time after each batch, holds the study "paused" for a while after batch
/// 1 (inside cancelRequested, as the workbench pauses), stops it after batch 2.
struct PauseThenStop final : StudyObserver {
    ProjectStore* store = nullptr;
    long id = 0;
    std::vector<double> recordedAfterBatch;
    int lastBatch = -1;
    bool pausedOnce = false;
    std::atomic<double> paused{0.0};
    void batchFinished(int batch, int) override
    {
        lastBatch = batch;
        recordedAfterBatch.push_back(store->study(id).wallSeconds);
    }
    bool cancelRequested() override
    {
        if (lastBatch >= 1 && !pausedOnce) {
            pausedOnce = true;
            const auto t0 = std::chrono::steady_clock::now();
            std::this_thread::sleep_for(std::chrono::milliseconds(400));
            paused = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }
        return lastBatch >= 2;
    }
    double pausedSeconds() const override { return paused.load(); }
};

} // namespace

TEST(StudyTime, TheRecordedTimeGrowsAsTheStudyRunsAndLeavesPausesOut)
{
    auto store = ProjectStore::open(freshProjectPath("study-time.mpcproj"), ProjectStore::Mode::Create);
    const auto t0 = std::chrono::steady_clock::now();
    auto session = StudySession::create(store.get(), exampleText("pvtol.toml"), "pvtol.toml", smallStudy(8, 5, 2, 4));
    PauseThenStop observer;
    observer.store = store.get();
    observer.id = session->studyId();
    const StudyResult stopped = session->run(SessionOptions{}, &observer);
    const double outside = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_TRUE(stopped.cancelled);
    ASSERT_TRUE(observer.pausedOnce);
    // Each committed batch is in the record with its time: a kill after batch 0 would keep it.
    ASSERT_GE(observer.recordedAfterBatch.size(), 2u);
    EXPECT_GT(observer.recordedAfterBatch.front(), 0.0);
    for (size_t b = 1; b < observer.recordedAfterBatch.size(); ++b)
        EXPECT_GE(observer.recordedAfterBatch[b], observer.recordedAfterBatch[b - 1]);
    const double recorded = store->study(observer.id).wallSeconds;
    EXPECT_GE(recorded, observer.recordedAfterBatch.back());
    // Work only: the pause is not in it (what the run took, seen from outside, holds both).
    EXPECT_LE(recorded + observer.paused.load(), outside + 1e-6)
        << "recorded " << recorded << " s, paused " << observer.paused.load() << " s, run " << outside << " s";
}
