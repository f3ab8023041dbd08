#pragma once
/// \file StudyRunner.h
/// Runs a StudySession on a worker thread and turns the core's observer callbacks into queued
/// signals, so the window never blocks. Pause holds the study between two evaluations; cancel
/// stops it there (both answer within one evaluation, well under a second on PVTOL).

#include "MetaTypes.h"

#include <QObject>
#include <QThread>

#include <atomic>
#include <memory>

namespace mpct {
class ProjectStore;
class StudySession;
} // namespace mpct

namespace mpct::gui {

class StudyRunner : public QObject {
    Q_OBJECT
public:
    explicit StudyRunner(QObject* parent = nullptr);
    ~StudyRunner() override;

    bool isRunning() const { return m_thread != nullptr; }
    bool isPaused() const { return m_paused.load(); }

    /// Starts `session` (created or resumed on `store`). Both must live until finished().
    void start(std::unique_ptr<StudySession> session, ProjectStore* store, int jobs, const QString& workerExe);

public slots:
    void pause();
    void resume();
    void cancel();
    /// Blocks until the worker thread has ended (used on close).
    void wait();

signals:
    void progress(const mpct::StudyProgress& p);
    void batchFinished(int batch, int excluded);
    void candidatesUpdated(const std::vector<mpct::Candidate>& candidates);
    void finished(const mpct::StudyResult& result, long studyId);
    void failed(const QString& message);

private:
    class Observer;
    QThread* m_thread = nullptr;
    std::atomic<bool> m_paused{false};
    std::atomic<bool> m_cancel{false};
    // Written by the worker thread before it ends, read after QThread::finished.
    StudyResult m_result;
    long m_resultStudy = 0;
    QString m_error;
};

} // namespace mpct::gui
