#include "StudyRunner.h"

#include "session/StudySession.h"

#include <chrono>
#include <thread>

namespace mpct::gui {

/// Lives on the worker thread; only emits (queued) signals and reads the two flags.
class StudyRunner::Observer final : public StudyObserver {
public:
    explicit Observer(StudyRunner* r) : m_r(r) {}
    void progress(const StudyProgress& p) override { emit m_r->progress(p); }
    void batchFinished(int b, int e) override { emit m_r->batchFinished(b, e); }
    void candidatesUpdated(const std::vector<Candidate>& c) override { emit m_r->candidatesUpdated(c); }
    bool cancelRequested() override
    {
        while (m_r->m_paused.load() && !m_r->m_cancel.load())
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        return m_r->m_cancel.load();
    }

private:
    StudyRunner* m_r;
};

StudyRunner::StudyRunner(QObject* parent) : QObject(parent)
{
    qRegisterMetaType<mpct::StudyProgress>();
    qRegisterMetaType<mpct::StudyResult>();
    qRegisterMetaType<std::vector<mpct::Candidate>>();
}

StudyRunner::~StudyRunner()
{
    cancel();
    wait();
}

void StudyRunner::start(std::unique_ptr<StudySession> session, ProjectStore*, int jobs, const QString& workerExe)
{
    if (m_thread)
        return;
    m_paused = false;
    m_cancel = false;
    m_error.clear();
    m_result = StudyResult{};
    StudySession* s = session.release();
    const std::string exe = workerExe.toStdString();
    m_thread = QThread::create([this, s, jobs, exe] {
        std::unique_ptr<StudySession> owned(s);
        Observer obs(this);
        try {
            m_result = owned->run(SessionOptions{jobs, exe}, &obs);
            m_resultStudy = owned->studyId();
        } catch (const std::exception& e) {
            m_error = QString::fromStdString(e.what());
        } catch (...) {
            m_error = QStringLiteral("the study stopped on an unexpected error");
        }
    });
    // Announced from the thread's own end, so that the runner is idle when listeners hear it.
    connect(m_thread, &QThread::finished, this, [this] {
        m_thread->deleteLater();
        m_thread = nullptr;
        if (m_error.isEmpty())
            emit finished(m_result, m_resultStudy);
        else
            emit failed(m_error);
    });
    m_thread->start();
}

void StudyRunner::pause() { m_paused = true; }
void StudyRunner::resume() { m_paused = false; }
void StudyRunner::cancel()
{
    m_cancel = true;
    m_paused = false;
}

void StudyRunner::wait()
{
    if (m_thread)
        m_thread->wait();
}

} // namespace mpct::gui
