#include "JobRunner.h"
#include "Shown.h"

#include "session/StudyLaunch.h"
#include "session/StudySession.h"
#include "store/ProjectStore.h"

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <thread>

namespace mpct::gui {

/// Lives on the worker thread; only emits (queued) signals and reads the two flags.
class JobRunner::Observer final : public StudyObserver, public LaunchObserver {
public:
    void calibrating(SolverKind k) override { emit m_r->calibrating(k); }
    void calibrationProgress(int done, int total) override { emit m_r->taskProgress(done, total); }
    void calibrated(const CachedProfile& made, double) override { emit m_r->profileCalibrated(made); }
    bool cancelled() override { return m_r->m_cancel.load(); }
    explicit Observer(JobRunner* r) : m_r(r) {}
    void progress(const StudyProgress& p) override { emit m_r->progress(p); }
    void batchFinished(int b, int e) override { emit m_r->batchFinished(b, e); }
    void candidatesUpdated(const std::vector<Candidate>& c) override { emit m_r->candidatesUpdated(c); }
    bool cancelRequested() override
    {
        while (m_r->m_paused.load() && !m_r->m_cancel.load())
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        return m_r->m_cancel.load();
    }
    double pausedSeconds() const override { return m_r->pausedSeconds(); }

private:
    JobRunner* m_r;
};

JobRunner::JobRunner(QObject* parent) : QObject(parent)
{
    m_tapTimer.setInterval(250);
    connect(&m_tapTimer, &QTimer::timeout, this, &JobRunner::pollTap);
    qRegisterMetaType<mpct::StudyProgress>();
    qRegisterMetaType<mpct::StudyResult>();
    qRegisterMetaType<std::vector<mpct::Candidate>>();
    qRegisterMetaType<mpct::CachedProfile>();
    qRegisterMetaType<mpct::SolverKind>();
    connect(this, &JobRunner::studyStarted, this, [this](long id) { m_title = tr("Study %1").arg(id); });
}

JobRunner::~JobRunner()
{
    cancel();
    wait();
}

void JobRunner::launch(std::function<void()> body)
{
    m_paused = false;
    m_cancel = false;
    m_pausedMs = 0;
    m_pauseStartMs = -1;
    m_error.clear();
    m_result = StudyResult{};
    m_resultStudy = 0;
    m_startCancelled = false;
    m_thread = QThread::create([this, body = std::move(body)] {
        // Below the window's priority: a laptop is never idle, and the window must answer while
        // the job and whatever else runs share the cores. Linux's nice value is per thread and
        // inherited: the executor's threads and worker processes started from here have it too.
        // (Qt's thread priorities do nothing under the default scheduling policy.) Nice 5, not
        // more: beside two busy processes it halves the window's p99 latency (36 to 19 ms) and
        // the job still gets a share (90 s for a 24 s study; nice 10 took 230 s): bench/RESULTS.md.
        setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 5);
        try {
            body();
        } catch (const std::exception& e) {
            m_error = shown(e.what());
        } catch (...) {
            m_error = QStringLiteral("the job stopped on an unexpected error");
        }
    });
    // Announced from the thread's own end, so that the runner is idle when listeners hear it.
    connect(m_thread, &QThread::finished, this, &JobRunner::finish);
    m_thread->start();
    emit busyChanged(true);
}

void JobRunner::finish()
{
    if (!m_thread) // already announced by wait()
        return;
    m_thread->deleteLater();
    m_thread = nullptr;
    m_tapTimer.stop();
    pollTap(); // a study shorter than the timer's period still shows one of its closed loops
    m_tap.reset();
    emit busyChanged(false);
    if (m_startCancelled)
        emit taskFinished(JobKind::Calibrate, QString(), true);
    else if (m_isTask)
        emit taskFinished(m_kind, m_error, m_cancel.load());
    else if (m_error.isEmpty())
        emit finished(m_result, m_resultStudy);
    else
        emit failed(m_error);
}

ClosedLoopTap* JobRunner::beginStudyJob(JobKind kind, const QString& title)
{
    m_kind = kind;
    m_isTask = false;
    m_title = title;
    m_tap = std::make_unique<ClosedLoopTap>(0.25);
    m_tapSerial = 0;
    return m_tap.get();
}

bool JobRunner::start(std::unique_ptr<StudySession> session, int jobs, const QString& workerExe, JobKind kind)
{
    if (m_thread)
        return false;
    ClosedLoopTap* tap = beginStudyJob(kind, tr("Study %1").arg(session->studyId()));
    StudySession* s = session.release();
    launch([this, s, jobs, exe = workerExe.toStdString(), tap] {
        std::unique_ptr<StudySession> owned(s);
        runSession(*owned, jobs, exe, tap);
    });
    m_tapTimer.start();
    return true;
}

bool JobRunner::startStudy(const StudyLaunch& launch, std::unique_ptr<ProjectStore> connection, int jobs,
                           const QString& workerExe)
{
    auto store = std::shared_ptr<ProjectStore>(std::move(connection));
    return startWithPolicy(
        JobKind::Study, tr("Study"),
        [launch, store](LaunchObserver& obs) { return mpct::startStudy(launch, obs, [&] { return store.get(); }); },
        store, jobs, workerExe);
}

bool JobRunner::startRecertification(const RecertifyLaunch& launch, std::unique_ptr<ProjectStore> connection, int jobs,
                                     const QString& workerExe)
{
    auto store = std::shared_ptr<ProjectStore>(std::move(connection));
    return startWithPolicy(
        JobKind::Recertify, tr("Re-certification"),
        [launch, store](LaunchObserver& obs) { return mpct::startRecertification(*store, launch, obs); }, store, jobs,
        workerExe);
}

bool JobRunner::startWithPolicy(JobKind kind, const QString& title,
                                std::function<std::unique_ptr<StudySession>(LaunchObserver&)> start,
                                std::shared_ptr<ProjectStore> store, int jobs, const QString& workerExe)
{
    if (m_thread)
        return false;
    ClosedLoopTap* tap = beginStudyJob(kind, title);
    // The connection moves to the job thread with the job (a std::function must be copyable).
    this->launch([this, start = std::move(start), store, jobs, exe = workerExe.toStdString(), tap]() mutable {
        Observer obs(this);
        std::unique_ptr<StudySession> session;
        try {
            session = start(obs);
        } catch (const CalibrationCancelled&) {
            m_startCancelled = true;
            return;
        }
        emit studyStarted(session->studyId());
        runSession(*session, jobs, exe, tap);
        session.reset(); // then its connection, both on this thread
        store.reset();
    });
    m_tapTimer.start();
    return true;
}

void JobRunner::runSession(StudySession& session, int jobs, const std::string& exe, ClosedLoopTap* tap)
{
    Observer obs(this);
    SessionOptions so;
    so.jobs = jobs;
    so.workerExe = exe;
    so.tap = tap;
    m_result = session.run(so, &obs);
    m_resultStudy = session.studyId();
}

void JobRunner::pollTap()
{
    if (!m_tap)
        return;
    if (auto sample = m_tap->newerThan(m_tapSerial)) {
        m_tapSerial = sample->serial;
        emit liveClosedLoop(std::move(sample));
    }
}

bool JobRunner::startTask(JobKind kind, const QString& title, Work work)
{
    if (m_thread)
        return false;
    m_kind = kind;
    m_isTask = true;
    m_title = title;
    launch([this, work = std::move(work)] {
        work([this](int done, int total) { emit taskProgress(done, total); }, [this] { return m_cancel.load(); });
    });
    return true;
}

namespace {
long long steadyMs()
{
    return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}
} // namespace

void JobRunner::pause()
{
    if (!m_paused.exchange(true))
        m_pauseStartMs = steadyMs();
}

void JobRunner::resume()
{
    if (m_paused.exchange(false))
        m_pausedMs += steadyMs() - m_pauseStartMs.exchange(-1);
}

double JobRunner::pausedSeconds() const
{
    const long long start = m_pauseStartMs.load();
    return 1e-3 * static_cast<double>(m_pausedMs.load() + (start >= 0 ? steadyMs() - start : 0));
}

void JobRunner::cancel()
{
    m_cancel = true;
    resume();
}

void JobRunner::wait()
{
    if (!m_thread)
        return;
    m_thread->wait();
    finish(); // idle when wait returns, whatever the event loop does next
}

} // namespace mpct::gui
