#include "exec/ThreadExecutor.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

namespace mpct {

ThreadExecutor::ThreadExecutor(int threads, const std::function<std::unique_ptr<Evaluator>()>& make)
{
    for (int i = 0; i < std::max(1, threads); ++i)
        m_evaluators.push_back(make());
}

void ThreadExecutor::run(const std::vector<EvalRequest>& requests,
                         const std::function<void(size_t, const BatchEvaluation&)>& done,
                         const std::function<bool()>& cancelled)
{
    std::atomic<size_t> next{0};
    std::atomic<bool> stop{false};
    std::mutex mu;
    std::condition_variable cv;
    std::deque<std::pair<size_t, BatchEvaluation>> finished;
    std::exception_ptr failure;
    int running = static_cast<int>(m_evaluators.size());

    std::vector<std::thread> pool;
    for (auto& ev : m_evaluators)
        pool.emplace_back([&, e = ev.get()] {
            while (!stop) {
                const size_t i = next++;
                if (i >= requests.size())
                    break;
                try {
                    BatchEvaluation r =
                        e->evaluate(requests[i], [&] { return stop.load() || (cancelled && cancelled()); });
                    std::lock_guard<std::mutex> lock(mu);
                    finished.emplace_back(i, std::move(r));
                } catch (const EvaluationCancelled&) {
                    break;
                } catch (...) {
                    std::lock_guard<std::mutex> lock(mu);
                    if (!failure)
                        failure = std::current_exception();
                    stop = true;
                }
                cv.notify_one();
            }
            std::lock_guard<std::mutex> lock(mu);
            --running;
            cv.notify_one();
        });
    while (true) {
        std::unique_lock<std::mutex> lock(mu);
        // Wake up regularly to notice a cancel while the threads compute.
        cv.wait_for(lock, std::chrono::milliseconds(100), [&] { return !finished.empty() || running == 0; });
        if (cancelled && !stop) {
            lock.unlock();
            if (cancelled())
                stop = true;
            lock.lock();
        }
        while (!finished.empty()) {
            auto item = std::move(finished.front());
            finished.pop_front();
            lock.unlock();
            done(item.first, item.second);
            if (cancelled && cancelled())
                stop = true;
            lock.lock();
        }
        if (running == 0)
            break;
    }
    for (auto& t : pool)
        t.join();
    if (failure)
        std::rethrow_exception(failure);
}

} // namespace mpct
