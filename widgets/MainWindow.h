#pragma once
/// \file MainWindow.h
/// The workbench: Problem -> Search space -> Study -> Results, with menus, toolbar, recent
/// projects and window state remembered, and the project file (.mpcproj) behind it all.

#include "ProjectController.h"
#include "WorkbenchOptions.h"
#include "design/Study.h"

#include <QMainWindow>

#include <memory>
#include <optional>
#include <string>
#include <vector>

class QAction;
class QLabel;
class QMenu;
class QProgressBar;
class QTabWidget;

namespace mpct {
class ProjectStore;
struct CachedProfile;
} // namespace mpct

namespace mpct::gui {

class ProblemEditor;
class ResultsPanel;
class SearchSpacePanel;
class StudyPanel;
class StudiesPanel;
class JobRunner;
class ProjectController;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(const WorkbenchOptions& options = {}, QWidget* parent = nullptr);
    ~MainWindow() override;

    ProblemEditor* editor() const { return m_editor; }
    SearchSpacePanel* searchSpace() const { return m_space; }
    StudyPanel* studyPanel() const { return m_studyPanel; }
    ResultsPanel* results() const { return m_results; }
    StudiesPanel* studies() const { return m_studies; }
    JobRunner* runner() const;
    ProjectController* project() const { return m_project; }
    QTabWidget* flow() const { return m_flow; }
    ProjectStore* store() const;
    long studyId() const;
    QString projectPath() const;
    QAction* runAction() const { return m_run; }

    /// Shows `text` in the editor as the current problem.
    void loadProblemText(const QString& text, const QString& fileName);
    /// Loads the document at `path` (a regular file of at most 16 MiB); the reason it could not, else "".
    QString loadProblemFile(const QString& path);
    /// Loads an example shipped with the workbench ("pvtol", "cstr").
    bool loadExample(const QString& name);

public slots:
    bool openProject(const QString& path);
    /// Creates (or replaces the current project by) a project file at `path`.
    bool saveProjectAs(const QString& path);
    void runStudy();
    void resumeStudy();
    void togglePause();
    void cancelStudy();

    /// Closed loops of `candidate` on A0, as a job, stored into the project. False (and said in
    /// the status bar) while another job runs.
    bool simulateCandidate(int candidate);
    /// Certifies candidate `candidate` of the shown study again with the fast solver, as a job (a
    /// new study of the project, StudySession::recertify), so that it can be exported as code.
    bool recertifyCandidate(int candidate);
    /// The closed loops of `candidates` on scenario `scenario` of batch `batch` over `duration`
    /// s, as a job; drawn over the stored ones (TrajectoriesView::showLonger), not stored.
    bool simulateLonger(const QList<int>& candidates, int batch, int scenario, double duration);
    /// This machine's profile for `solver` on the current problem, measured as a job (cached),
    /// then selected. (Run calibrates what it lacks itself, as part of the study's job.)
    void calibrateDevice(SolverKind solver);

signals:
    void studyFinished(long studyId);
    void candidateSimulated(int candidate);
    void calibrated(bool ok);
    void longerSimulated(bool ok);

protected:
    void closeEvent(QCloseEvent* e) override;

private:
    void connectJobs();
    void connectViews();
    void buildMenus();
    void buildExamplesMenu();
    void buildStudyMenu();
    void buildLanguageAndHelpMenus();
    void setRunning(bool running);
    /// Run is enabled when nothing runs and the problem and the bounds can be studied; otherwise
    /// its tooltip and the status bar say why.
    void updateRunState();
    /// Export is enabled for a finished study while nothing runs; otherwise its tooltip says why.
    void updateExportState();
    /// True, and said in the status bar, while a job runs.
    bool refuseWhileBusy(const QString& what);
    void updateTitle();
    void refreshRecentMenu();
    void showStoredStudy(long studyId);
    bool ensureProject();
    /// Stores the editor's problem text in the project (the project reopens with it).
    bool saveProblemText();
    /// The editor's text as the project stores it (empty while it has errors).
    ProblemText editorProblem() const;
    /// After a save: `why` it failed said, or the views pointed at the project as it is now.
    bool saved(const QString& why);
    void exportStudy();
    void error(const QString& title, const QString& message);
    /// Asks before a study that may run more than kConfirmClosedLoops closed loops.
    bool confirmSize(const StudyOptions& options, const QString& title);
    static constexpr double kConfirmClosedLoops = 2e6;
    /// This machine's profile just made (by a calibration or a study's start): told.
    void profileCalibrated(const CachedProfile& made);

    ProblemEditor* m_editor;
    SearchSpacePanel* m_space;
    StudyPanel* m_studyPanel;
    ResultsPanel* m_results;
    StudiesPanel* m_studies;
    QTabWidget* m_flow;
    QProgressBar* m_taskProgress;
    QLabel* m_statusLabel;
    ProjectController* m_project;
    QAction *m_run, *m_pause, *m_cancel, *m_resume, *m_export;
    QMenu* m_recent;
    const WorkbenchOptions m_options;
    bool m_starting = false;   ///< Run's job has not recorded its study yet
    bool m_runBlocked = false; ///< the status bar says why Run is disabled
};

} // namespace mpct::gui
