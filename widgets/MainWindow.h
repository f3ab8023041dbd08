#pragma once
/// \file MainWindow.h
/// The workbench: Problem -> Search space -> Study -> Results, with menus, toolbar, recent
/// projects and window state remembered, and the project file (.mpcproj) behind it all.

#include "design/Study.h"

#include <QMainWindow>

#include <memory>

class QAction;
class QLabel;
class QMenu;
class QTabWidget;

namespace mpct {
class ProjectStore;
}

namespace mpct::gui {

class ProblemEditor;
class ResultsPanel;
class SearchSpacePanel;
class StudyPanel;
class StudyRunner;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    ProblemEditor* editor() const { return m_editor; }
    SearchSpacePanel* searchSpace() const { return m_space; }
    StudyPanel* studyPanel() const { return m_studyPanel; }
    ResultsPanel* results() const { return m_results; }
    StudyRunner* runner() const { return m_runner; }
    QTabWidget* flow() const { return m_flow; }
    ProjectStore* store() const { return m_store.get(); }
    long studyId() const { return m_studyId; }
    QString projectPath() const { return m_projectPath; }
    QAction* runAction() const { return m_run; }

    /// Shows `text` in the editor as the current problem.
    void loadProblemText(const QString& text, const QString& fileName);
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

    /// Closed loops of `candidate` on A0, on a background thread, stored into the project.
    void simulateCandidate(int candidate);

signals:
    void studyFinished(long studyId);
    void candidateSimulated(int candidate);

protected:
    void closeEvent(QCloseEvent* e) override;

private:
    void buildMenus();
    void setRunning(bool running);
    void updateTitle();
    void addRecent(const QString& path);
    void refreshRecentMenu();
    void showStoredStudy(long studyId);
    bool ensureProject();
    void error(const QString& title, const QString& message);
    /// Asks before a study that may run more than kConfirmClosedLoops closed loops.
    bool confirmSize(const StudyOptions& options, const QString& title);
    static constexpr double kConfirmClosedLoops = 2e6;

    ProblemEditor* m_editor;
    SearchSpacePanel* m_space;
    StudyPanel* m_studyPanel;
    ResultsPanel* m_results;
    QTabWidget* m_flow;
    StudyRunner* m_runner;
    QLabel* m_statusLabel;
    std::unique_ptr<ProjectStore> m_store;
    QString m_projectPath;
    long m_studyId = 0;
    QAction *m_run, *m_pause, *m_cancel, *m_resume, *m_export;
    QMenu* m_recent;
};

} // namespace mpct::gui
