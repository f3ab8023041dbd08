#include "store/EvaluationWriter.h"

namespace mpct {

EvaluationWriter::EvaluationWriter(ProjectStore& store, long studyId)
    : m_connection(store.anotherConnection()), m_study(studyId), m_thread([this] { loop(); })
{
}

EvaluationWriter::~EvaluationWriter()
{
    {
        std::lock_guard<std::mutex> lock(m_mu);
        m_stop = true;
    }
    m_wake.notify_one();
    m_thread.join(); // the loop writes what is queued before it ends
}

void EvaluationWriter::add(const EvalRequest& request, const BatchEvaluation& outcome)
{
    {
        std::lock_guard<std::mutex> lock(m_mu);
        rethrow();
        m_queue.push_back(ProjectStore::EvaluationRow{request, outcome});
        ++m_added;
    }
    m_wake.notify_one();
}

void EvaluationWriter::flush()
{
    std::unique_lock<std::mutex> lock(m_mu);
    m_committed.wait(lock, [&] { return m_written == m_added || m_failure; });
    rethrow();
}

void EvaluationWriter::rethrow()
{
    if (m_failure)
        std::rethrow_exception(m_failure);
}

void EvaluationWriter::loop()
{
    std::unique_lock<std::mutex> lock(m_mu);
    for (;;) {
        m_wake.wait(lock, [&] { return m_stop || !m_queue.empty(); });
        if (m_queue.empty())
            return; // stopping, and nothing left
        std::vector<ProjectStore::EvaluationRow> group;
        group.swap(m_queue);
        lock.unlock();
        std::exception_ptr failure;
        try {
            m_connection->addEvaluations(m_study, group);
        } catch (...) {
            failure = std::current_exception();
        }
        lock.lock();
        if (failure && !m_failure)
            m_failure = failure;
        m_written += static_cast<long>(group.size());
        m_committed.notify_all();
        if (m_failure)
            return; // what follows is not written: the study stops at its next add or flush
    }
}

} // namespace mpct
