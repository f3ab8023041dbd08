#pragma once
/// \file ProjectController.h
/// The workbench's project and its jobs, over core/session: which project file is open and which
/// study is shown, the recent projects, and every long job (run, resume, re-certify, simulate,
/// calibrate) started on the JobRunner. MainWindow is the window and its menus over it: it gathers
/// what the user chose, calls one method, and shows what the signals tell.

#include "MetaTypes.h"
#include "WorkbenchOptions.h"

#include <QObject>
#include <QStringList>

#include <memory>
#include <optional>
#include <vector>

namespace mpct {
class Project;
class ProjectStore;
struct StoredTrajectory;
struct StudyLaunch;
struct StudyRecord;
} // namespace mpct

namespace mpct::gui {

class JobRunner;
enum class JobKind;

/// A problem document as the project stores it (text empty: nothing to store).
struct ProblemText {
    std::string text, file, name;
};

class ProjectController : public QObject {
    Q_OBJECT
public:
    ProjectController(const WorkbenchOptions& options, QObject* parent = nullptr);
    ~ProjectController() override;

    JobRunner* runner() const { return m_runner; }
    /// The open project's store (null without a project).
    ProjectStore* store() const;
    bool hasProject() const { return m_project != nullptr; }
    QString path() const;
    /// The study the views show (0: none).
    long studyId() const { return m_studyId; }
    void setStudyId(long id) { m_studyId = id; }

    // ---- the project file ----
    /// Opens `path` (read-write, else read-only: `readOnly` says why). Everything it holds is
    /// read and checked first; on failure the current project stays and the reason is returned.
    QString open(const QString& path, QString* readOnly = nullptr);
    /// Copies the project (or creates one) at `path` and stores `problem` in it (if any). The
    /// reason it could not, else "".
    QString saveAs(const QString& path, const ProblemText& problem);
    /// Stores `problem` as the one the project reopens with. The reason it could not, else "".
    QString saveProblem(const ProblemText& problem);
    /// An untitled project in the data directory when none is open (results land in a file as
    /// they are produced; Save As names it). The reason it could not, else "".
    QString ensureProject(const ProblemText& problem);
    /// Forgets the project (New project).
    void close();
    /// The problem text the open project reopens with, and the latest study as it stands.
    std::optional<std::pair<std::string, std::string>> problemToEdit() const;
    const std::optional<StudyRecord>& latestStudy() const;
    /// Study `id` as it stands; throws naming what is damaged.
    StudyRecord study(long id) const;

    /// The recent projects, newest first; untitled projects of earlier sessions holding studies
    /// are added to them (returns their names).
    static QStringList recentProjects();
    static void addRecent(const QString& path);
    static QStringList offerUntitledProjects();
    /// Where untitled projects are kept.
    static QString untitledDirectory();

    // ---- the jobs (false, and nothing started, while one runs) ----
    bool runStudy(const StudyLaunch& launch, int jobs);
    bool resume(int jobs, QString* error);
    /// Re-certifies `candidate` of the shown study with the fast solver, this machine's profile
    /// calibrated first when the study modelled its device (startRecertification's policy).
    bool recertify(int candidate, int jobs);
    bool simulateCandidate(int candidate);
    bool simulateLonger(const QList<int>& candidates, int batch, int scenario, double duration);
    /// This machine's profile for `solver` on `problem`, measured as a job (cached).
    bool calibrate(const Problem& problem, const std::string& file, const StudyOptions& options, SolverKind solver);

signals:
    /// A study's job (run, resume, re-certify) recorded `studyId` and runs it.
    void studyStarted(long studyId);
    void simulated(int candidate, const QString& error, bool cancelled);
    void longerSimulated(std::shared_ptr<std::vector<mpct::StoredTrajectory>> loops, const QString& error,
                         bool cancelled);
    /// A calibration ended: `made` is set when it made a profile.
    void calibrationFinished(const std::optional<mpct::CachedProfile>& made, const QString& error, bool cancelled);
    /// This machine's profile, just made (by a calibration, or by a study's start).
    void profileMade(const mpct::CachedProfile& made);

private:
    void onTaskFinished(JobKind kind, const QString& error, bool cancelled);
    std::unique_ptr<ProjectStore> jobConnection();
    QString workerExe() const;

    const WorkbenchOptions m_options;
    JobRunner* m_runner;
    std::unique_ptr<Project> m_project;
    long m_studyId = 0;
    std::vector<DeviceProfile> m_machineProfiles;            ///< calibrated in this session
    std::shared_ptr<CachedProfile> m_calibrated;             ///< the running calibration's result
    int m_simulated = -1;                                    ///< the candidate of the running simulation
    std::shared_ptr<std::vector<StoredTrajectory>> m_longer; ///< the running longer simulation's loops
};

} // namespace mpct::gui
