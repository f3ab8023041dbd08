#pragma once
/// \file EvaluationWriter.h
/// A study's evaluations written into its project file on a thread and a connection of their
/// own (ProjectStore::anotherConnection), so that the thread that hands out requests (rank 0 of
/// an MPI job above all) spends a copy per outcome instead of its encoding and insertion, which
/// were half of rank 0's time per request (README, "Studies on a cluster"). Whatever is queued
/// when the writer gets to it goes in one transaction: under load the groups grow, idle each
/// outcome is committed at once. A crash loses only what was still queued; `resume` evaluates it
/// again.

#include "store/ProjectStore.h"

#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace mpct {

class EvaluationWriter {
public:
    /// Writes study `studyId`'s evaluations into `store`'s file. Throws StoreError for a
    /// read-only store.
    EvaluationWriter(ProjectStore& store, long studyId);
    /// Writes what is still queued (a failure then is dropped: resume redoes those), then stops.
    ~EvaluationWriter();
    EvaluationWriter(const EvaluationWriter&) = delete;
    EvaluationWriter& operator=(const EvaluationWriter&) = delete;

    /// Queues one evaluation. Throws the StoreError of an earlier write that failed.
    void add(const EvalRequest& request, const BatchEvaluation& outcome);
    /// Returns once every evaluation added so far is committed (readers of the file see them);
    /// throws the StoreError of a write that failed.
    void flush();

private:
    void loop();
    void rethrow();

    std::unique_ptr<ProjectStore> m_connection;
    long m_study;
    std::mutex m_mu;
    std::condition_variable m_wake;      ///< for the writer: work, or stop
    std::condition_variable m_committed; ///< for flush
    std::vector<ProjectStore::EvaluationRow> m_queue;
    long m_added = 0, m_written = 0;
    bool m_stop = false;
    std::exception_ptr m_failure;
    std::thread m_thread; ///< last: starts once the rest is ready
};

} // namespace mpct
