#pragma once
/// \file JobRunner.h
/// Everything long the workbench does runs here: a study (run, resume, re-certify one setting),
/// the closed loops of a candidate, a calibration of this machine. One worker thread, one job at
/// a time: a second start is refused (the caller says so), so that two solvers never run at once
/// (Ipopt must not share the process with another Ipopt) and one busy state drives the window's
/// actions. A study's observer callbacks become queued signals; Pause holds a study between two
/// evaluations; Cancel stops any job at its next check (between evaluations, closed loops or
/// calibration loops: well under a second on PVTOL). While a study runs, a closed loop it just
/// simulated is sampled at most four times a second (ClosedLoopTap) for a live view.

#include "MetaTypes.h"
#include "design/Evaluation.h"

#include <QObject>
#include <QThread>
#include <QTimer>

#include <atomic>
#include <functional>
#include <memory>

namespace mpct {
class ProjectStore;
class LaunchObserver;
class StudySession;
struct RecertifyLaunch;
struct StudyLaunch;
} // namespace mpct

namespace mpct::gui {

enum class JobKind { Study, Recertify, Simulate, SimulateLonger, Calibrate };

class JobRunner : public QObject {
    Q_OBJECT
public:
    /// A task's work, on the job thread: it reports `progress(done, total)` and polls
    /// `cancelled()`; an exception is its failure (a cancelled task may throw or return).
    using Work =
        std::function<void(const std::function<void(int, int)>& progress, const std::function<bool()>& cancelled)>;

    explicit JobRunner(QObject* parent = nullptr);
    ~JobRunner() override;

    bool isRunning() const { return m_thread != nullptr; }
    bool isPaused() const { return m_paused.load(); }
    /// Seconds the current job has been held paused so far (not work: the project file's
    /// recorded time and the elapsed time shown leave it out).
    double pausedSeconds() const;
    /// The running job's kind (meaningful while isRunning()).
    JobKind kind() const { return m_kind; }
    /// What the running job does, for the status bar ("Study 3", "Calibrating ...").
    const QString& title() const { return m_title; }

    /// Starts `session` (a study, or a re-certification). False, and nothing started, if a job
    /// is running.
    bool start(std::unique_ptr<StudySession> session, int jobs, const QString& workerExe,
               JobKind kind = JobKind::Study);
    /// Starts the study `launch` asks for (session/StudyLaunch.h): this machine calibrated first
    /// where the policy needs it (calibrating, taskProgress, profileCalibrated), the study
    /// recorded through `connection` (studyStarted), then run. A cancel while calibrating ends
    /// the job as a cancelled calibration (taskFinished), with nothing stored. False, and nothing
    /// started, if a job is running.
    bool startStudy(const StudyLaunch& launch, std::unique_ptr<ProjectStore> connection, int jobs,
                    const QString& workerExe);
    /// Starts the re-certification `launch` asks for (session/StudyLaunch.h), with the same
    /// device policy and signals as startStudy.
    bool startRecertification(const RecertifyLaunch& launch, std::unique_ptr<ProjectStore> connection, int jobs,
                              const QString& workerExe);
    /// Starts a task. False, and nothing started, if a job is running.
    bool startTask(JobKind kind, const QString& title, Work work);

public slots:
    void pause();
    void resume();
    void cancel();
    /// Blocks until the worker thread has ended, then announces its end (used on close).
    void wait();

signals:
    void busyChanged(bool busy);
    // a study's
    void progress(const mpct::StudyProgress& p);
    void batchFinished(int batch, int excluded);
    void candidatesUpdated(const std::vector<mpct::Candidate>& candidates);
    void finished(const mpct::StudyResult& result, long studyId);
    void failed(const QString& message);
    /// startStudy's (startRecertification's) study is recorded as `studyId` and runs now.
    void studyStarted(long studyId);
    /// startStudy calibrates this machine for `solver` first.
    void calibrating(mpct::SolverKind solver);
    /// This machine's profile, just calibrated by startStudy.
    void profileCalibrated(const mpct::CachedProfile& made);
    // a task's
    void taskProgress(int done, int total);
    /// `error` is empty on success; `cancelled` when Cancel stopped it.
    void taskFinished(mpct::gui::JobKind kind, const QString& error, bool cancelled);
    /// A closed loop the running study just simulated (in this process: the fast solver's
    /// threads, or jobs = 1), at most every 250 ms.
    void liveClosedLoop(mpct::ClosedLoopTap::Snapshot sample);

private:
    class Observer;
    /// A study job's kind, title and live-view tap (which the job offers its closed loops to).
    ClosedLoopTap* beginStudyJob(JobKind kind, const QString& title);
    /// A study job whose session `start` makes on the job thread (the device policy may calibrate
    /// first), recorded through `store`.
    bool startWithPolicy(JobKind kind, const QString& title,
                         std::function<std::unique_ptr<StudySession>(LaunchObserver&)> start,
                         std::shared_ptr<ProjectStore> store, int jobs, const QString& workerExe);
    /// The study's run, on the job thread, once its session exists.
    void runSession(StudySession& session, int jobs, const std::string& workerExe, ClosedLoopTap* tap);
    void launch(std::function<void()> body);
    void finish();
    void pollTap();
    QThread* m_thread = nullptr;
    std::unique_ptr<ClosedLoopTap> m_tap; ///< the running study's (replaced per study)
    long m_tapSerial = 0;
    QTimer m_tapTimer;
    JobKind m_kind = JobKind::Study;
    QString m_title;
    bool m_isTask = false;
    bool m_startCancelled = false; ///< startStudy's calibration was cancelled: no study
    std::atomic<bool> m_paused{false};
    std::atomic<bool> m_cancel{false};
    // The job's paused time, in steady-clock milliseconds: what has ended, and when the pause
    // under way began (-1: none). Written by the GUI thread, read by the job's.
    std::atomic<long long> m_pausedMs{0};
    std::atomic<long long> m_pauseStartMs{-1};
    // Written by the worker thread before it ends, read after QThread::finished.
    StudyResult m_result;
    long m_resultStudy = 0;
    QString m_error;
};

} // namespace mpct::gui
