// The window's menus and toolbar: what each entry starts (a MainWindow slot or the project
// controller's), apart from the window's own state and its jobs (MainWindow.cpp).
#include "MainWindow.h"

#include "JobRunner.h"
#include "ProblemEditor.h"
#include "ProjectController.h"
#include "ResultsPanel.h"
#include "StudiesPanel.h"
#include "StudyPanel.h"

#include <QAction>
#include <QApplication>
#include <QFileDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QToolBar>

namespace mpct::gui {

void MainWindow::buildMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* newAct = file->addAction(tr("&New project"), this, [this] {
        if (runner()->isRunning())
            return;
        m_project->close();
        m_studies->setProject(nullptr, 0);
        loadExample("pvtol");
        m_results->clear(*m_editor->problem());
        updateExportState();
        updateTitle();
    });
    newAct->setShortcut(QKeySequence::New);
    QAction* openAct = file->addAction(tr("&Open project..."), this, [this] {
        const QString p =
            QFileDialog::getOpenFileName(this, tr("Open project"), QString(), tr("MPC Tuner projects (*.mpcproj)"));
        if (!p.isEmpty())
            openProject(p);
    });
    openAct->setShortcut(QKeySequence::Open);
    file->addAction(tr("Open problem &document..."), this, [this] {
        const QString p =
            QFileDialog::getOpenFileName(this, tr("Open problem"), QString(), tr("Problem documents (*.toml)"));
        if (p.isEmpty())
            return;
        if (const QString why = loadProblemFile(p); !why.isEmpty())
            error(tr("Open problem"), why);
    });
    m_recent = file->addMenu(tr("Open &recent"));
    QAction* saveAct = file->addAction(tr("&Save"), this, [this] {
        if (!m_project->hasProject() || projectPath().contains("/untitled-")) {
            const QString p = QFileDialog::getSaveFileName(this, tr("Save project"), "study.mpcproj",
                                                           tr("MPC Tuner projects (*.mpcproj)"));
            if (!p.isEmpty())
                saveProjectAs(p);
            return;
        }
        saveProblemText();
    });
    saveAct->setShortcut(QKeySequence::Save);
    QAction* saveAs = file->addAction(tr("Save project &as..."), this, [this] {
        const QString p = QFileDialog::getSaveFileName(this, tr("Save project as"), "study.mpcproj",
                                                       tr("MPC Tuner projects (*.mpcproj)"));
        if (!p.isEmpty())
            saveProjectAs(p);
    });
    saveAs->setShortcut(QKeySequence::SaveAs);
    m_export = file->addAction(tr("&Export..."), this, &MainWindow::exportStudy);
    m_export->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    m_export->setObjectName("exportAction");
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
    buildExamplesMenu();
    buildStudyMenu();
    buildLanguageAndHelpMenus();

    QToolBar* tb = addToolBar(tr("Study"));
    tb->setObjectName("studyToolbar");
    tb->addAction(newAct);
    tb->addAction(openAct);
    tb->addAction(saveAct);
    tb->addSeparator();
    tb->addAction(m_run);
    tb->addAction(m_pause);
    tb->addAction(m_cancel);
    tb->addSeparator();
    tb->addAction(m_export);
}

void MainWindow::buildExamplesMenu()
{
    QMenu* examples = menuBar()->addMenu(tr("E&xamples"));
    const QList<QPair<QString, QString>> shipped{
        {tr("PVTOL aircraft (paper Sec. V)"), "pvtol"},
        {tr("CSTR reactor"), "cstr"},
        {tr("CSTR in hours (control moves, temperature bounds)"), "cstr_hours"},
        {tr("PVTOL as deployed (noise, an unknown force, a set-point step)"), "pvtol_deployed"},
        {tr("Cart-pole (an unstable open loop)"), "cartpole"},
        {tr("Kinematic car (driven to a point)"), "car"},
        {tr("Furnace (slow, in minutes)"), "thermal"}};
    for (const auto& [title, name] : shipped)
        examples->addAction(title, this, [this, name = name] { loadExample(name); });
}

void MainWindow::buildStudyMenu()
{
    QMenu* study = menuBar()->addMenu(tr("&Study"));
    m_run = study->addAction(tr("&Run"), this, &MainWindow::runStudy);
    m_run->setShortcut(QKeySequence(Qt::Key_F5));
    m_pause = study->addAction(tr("&Pause"), this, &MainWindow::togglePause);
    m_pause->setShortcut(QKeySequence(Qt::Key_F6));
    m_cancel = study->addAction(tr("&Cancel"), this, &MainWindow::cancelStudy);
    m_cancel->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F5));
    m_resume = study->addAction(tr("Resume &interrupted study"), this, &MainWindow::resumeStudy);
    m_resume->setObjectName("resumeAction");
    m_pause->setEnabled(false);
    m_cancel->setEnabled(false);
}

void MainWindow::buildLanguageAndHelpMenus()
{
    QMenu* lang = menuBar()->addMenu(tr("&Language"));
    const QList<QPair<QString, QString>> langs{
        {tr("System default"), ""}, {"English", "en"}, {QString::fromUtf8("Français"), "fr"}};
    for (const auto& [name, code] : langs)
        lang->addAction(name, this, [this, code = code] {
            QSettings().setValue("language", code);
            QMessageBox::information(this, tr("Language"),
                                     tr("The language changes the next time the workbench starts."));
        });

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About"), this, [this] {
        QMessageBox::about(
            this, tr("About MPC Tuner Workbench"),
            tr("<b>MPC Tuner Workbench</b> %1<p>Chooses the implementation parameters of a nonlinear MPC "
               "controller (updating period, prediction precision, horizon, control parameterization, "
               "penalties, iteration limit) so that it is real-time feasible on a target device, keeps "
               "its constraints and contracts, certified over random scenarios.<p>Method: M. Alamir, "
               "<i>A real-time NMPC tuning package</i> (the tractable sigma/alpha algorithm, Sec. III).")
                .arg(QApplication::applicationVersion()));
    });
}

void MainWindow::refreshRecentMenu()
{
    m_recent->clear();
    for (const QString& p : ProjectController::recentProjects())
        m_recent->addAction(p, this, [this, p] { openProject(p); });
    m_recent->setEnabled(!m_recent->isEmpty());
}

} // namespace mpct::gui
