#include "MainWindow.h"
#include "ConditionStyle.h"
#include "Shown.h"

#include "CandidateModel.h"
#include "ExportDialog.h"
#include "JobRunner.h"
#include "ProblemEditor.h"
#include "ProjectController.h"
#include "ResultsPanel.h"
#include "SearchSpacePanel.h"
#include "StudiesPanel.h"
#include "StudyPanel.h"
#include "TrajectoriesView.h"
#include "session/Documents.h"
#include "session/Project.h"
#include "session/StudyLaunch.h"
#include "session/StudySession.h"

#include <QAction>
#include <QCloseEvent>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QProgressBar>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>

#include <utility>

namespace mpct::gui {

MainWindow::MainWindow(const WorkbenchOptions& options, QWidget* parent) : QMainWindow(parent), m_options(options)
{
    setObjectName("MainWindow");
    m_editor = new ProblemEditor(this);
    m_space = new SearchSpacePanel(this);
    m_studyPanel = new StudyPanel(options.dialogs, this);
    m_results = new ResultsPanel(this);
    m_studies = new StudiesPanel(this);
    m_results->tabs()->addTab(m_studies, tr("Studies"));
    m_flow = new QTabWidget(this);
    m_flow->setObjectName("flow");
    m_flow->addTab(m_editor, tr("1 Problem"));
    // The two forms scroll rather than widen the window: it fits a 1280x800 screen, in French too.
    for (auto [page, title] : {std::pair<QWidget*, QString>{m_space, tr("2 Search space")},
                               std::pair<QWidget*, QString>{m_studyPanel, tr("3 Study")}}) {
        auto* scroll = new QScrollArea(this);
        scroll->setWidget(page);
        scroll->setWidgetResizable(true);
        scroll->setFrameShape(QFrame::NoFrame);
        m_flow->addTab(scroll, title);
    }
    m_flow->addTab(m_results, tr("4 Results"));
    setCentralWidget(m_flow);
    m_statusLabel = new QLabel(this);
    statusBar()->addPermanentWidget(m_statusLabel);
    m_taskProgress = new QProgressBar(this);
    m_taskProgress->setObjectName("taskProgress");
    m_taskProgress->setMaximumWidth(220);
    m_taskProgress->setVisible(false);
    statusBar()->addPermanentWidget(m_taskProgress);
    m_project = new ProjectController(options, this);
    connectJobs();
    connectViews();
    buildMenus();
    QSettings s;
    restoreGeometry(s.value("window/geometry").toByteArray());
    restoreState(s.value("window/state").toByteArray());
    if (!loadExample("pvtol"))
        loadProblemText(QString(), QString());
    updateTitle();
    updateExportState();
    const QStringList untitled = ProjectController::offerUntitledProjects();
    refreshRecentMenu();
    if (!untitled.isEmpty())
        statusBar()->showMessage(tr("Untitled projects with studies from earlier sessions: %1 (File > Open recent)")
                                     .arg(untitled.join(", ")),
                                 30000);
}

MainWindow::~MainWindow()
{
    // The job's end is not announced to a window being destroyed.
    disconnect(runner(), nullptr, this, nullptr);
    disconnect(runner(), nullptr, m_results, nullptr);
    disconnect(m_project, nullptr, this, nullptr);
    runner()->cancel();
    runner()->wait();
}

JobRunner* MainWindow::runner() const { return m_project->runner(); }
ProjectStore* MainWindow::store() const { return m_project->store(); }
long MainWindow::studyId() const { return m_project->studyId(); }
QString MainWindow::projectPath() const { return m_project->path(); }

void MainWindow::connectJobs()
{
    JobRunner* r = runner();
    connect(r, &JobRunner::busyChanged, this, &MainWindow::setRunning);
    connect(r, &JobRunner::progress, m_results, &ResultsPanel::onProgress);
    connect(r, &JobRunner::batchFinished, m_results, &ResultsPanel::onBatchFinished);
    connect(r, &JobRunner::candidatesUpdated, m_results, &ResultsPanel::onCandidates);
    connect(r, &JobRunner::liveClosedLoop, m_results, &ResultsPanel::showLive);
    connect(r, &JobRunner::taskProgress, this, [this](int done, int total) {
        m_taskProgress->setRange(0, total);
        m_taskProgress->setValue(done);
    });
    connect(r, &JobRunner::finished, this, [this](const StudyResult& result, long id) {
        m_starting = false;
        m_project->setStudyId(id);
        showStoredStudy(id);
        m_studies->setProject(store(), id);
        statusBar()->showMessage(result.cancelled ? tr("Study %1 interrupted; Study > Resume continues it").arg(id)
                                                  : tr("Study %1 finished").arg(id),
                                 10000);
        emit studyFinished(id);
    });
    connect(r, &JobRunner::failed, this, [this](const QString& msg) {
        if (std::exchange(m_starting, false)) // refused before anything was recorded
            return error(runner()->kind() == JobKind::Recertify ? tr("Re-certify") : tr("Run study"), msg);
        error(tr("Study failed"),
              msg + tr("\n\nEverything evaluated so far is in the project file; Study > Resume continues."));
    });
    connect(r, &JobRunner::calibrating, this, [this](SolverKind k) {
        statusBar()->showMessage(tr("This machine has no %1 profile for this problem yet: calibrating it first (once; "
                                    "it is cached), then the study runs")
                                     .arg(shown(toString(k))),
                                 15000);
        m_taskProgress->setRange(0, 0);
        m_taskProgress->setVisible(true);
    });
    connect(m_project, &ProjectController::profileMade, this, &MainWindow::profileCalibrated);
    connect(m_project, &ProjectController::studyStarted, this, [this](long id) {
        try { // its live loops are then drawn with their set-points
            m_results->trajectories()->setScenarios(store()->scenarios(id));
        } catch (const std::exception&) {
            // drawn without them
        }
        m_starting = false;
        m_editor->markSaved(); // the study recorded the text
        m_taskProgress->setVisible(false);
        m_statusLabel->setText(runner()->title());
    });
    connect(m_project, &ProjectController::simulated, this, [this](int candidate, const QString& e, bool cancelled) {
        m_results->reloadTrajectories();
        if (cancelled)
            statusBar()->showMessage(tr("Simulation cancelled"), 10000);
        else if (!e.isEmpty())
            error(tr("Simulate"), e);
        else
            statusBar()->showMessage(tr("Candidate %1 simulated").arg(candidate), 5000);
        emit candidateSimulated(candidate);
    });
    connect(m_project, &ProjectController::longerSimulated, this,
            [this](std::shared_ptr<std::vector<StoredTrajectory>> loops, const QString& e, bool cancelled) {
                const bool ok = loops && e.isEmpty() && !cancelled;
                if (ok) {
                    m_results->trajectories()->showLonger(std::move(*loops));
                    statusBar()->showMessage(tr("The longer closed loops are drawn over the stored ones"), 5000);
                } else {
                    statusBar()->showMessage(
                        cancelled ? tr("Simulation cancelled") : tr("Simulation failed: %1").arg(e), 10000);
                }
                emit longerSimulated(ok);
            });
    connect(m_project, &ProjectController::calibrationFinished, this,
            [this](const std::optional<CachedProfile>& made, const QString& e, bool cancelled) {
                m_starting = false; // a Run whose calibration was cancelled started no study
                if (!made) {
                    statusBar()->showMessage(cancelled ? tr("Calibration cancelled; nothing was stored")
                                                       : tr("Calibration failed: %1").arg(e),
                                             10000);
                    emit calibrated(false);
                    return;
                }
                profileCalibrated(*made);
                m_studyPanel->selectProfile(made->profile);
            });
}

void MainWindow::connectViews()
{
    connect(m_results, &ResultsPanel::simulateRequested, this, &MainWindow::simulateCandidate);
    connect(m_results->trajectories(), &TrajectoriesView::simulateLongerRequested, this, &MainWindow::simulateLonger);
    connect(m_studyPanel, &StudyPanel::calibrateRequested, this,
            [this] { calibrateDevice(m_studyPanel->options().eval.solverKind); });
    connect(m_studies, &StudiesPanel::studyChosen, this, [this](long id) {
        if (runner()->isRunning() || id == studyId())
            return; // the running study stays in view
        m_project->setStudyId(id);
        showStoredStudy(id);
    });
    connect(m_editor, &ProblemEditor::validated, this, [this](bool ok) {
        if (ok && m_editor->problem())
            m_studyPanel->setDefaultWindow(defaultWindow(*m_editor->problem(), m_space->bounds()));
        updateRunState();
        m_statusLabel->setText(ok ? tr("problem valid") : tr("problem has errors"));
    });
    connect(m_space, &SearchSpacePanel::boundsChanged, this, &MainWindow::updateRunState);
    // A preset is a whole configuration: its bounds too, not the ones edited before.
    connect(m_studyPanel, &StudyPanel::presetApplied, this,
            [this](const StudyOptions& o) { m_space->setBounds(o.bounds); });
}

void MainWindow::error(const QString& title, const QString& message)
{
    statusBar()->showMessage(message, 15000);
    if (!m_options.dialogs) { // tests and screenshots: no modal boxes, but said
        qWarning("%s: %s", qPrintable(title), qPrintable(message));
        return;
    }
    QMessageBox::critical(this, title, message);
}

bool MainWindow::loadExample(const QString& name)
{
    QFile f(":/examples/" + name + ".toml");
    if (!f.open(QIODevice::ReadOnly))
        return false;
    loadProblemText(QString::fromUtf8(f.readAll()), name + ".toml");
    m_space->resetBounds(); // an example starts from the defaults, not from another problem's edits
    return true;
}

void MainWindow::updateRunState()
{
    const QString why = !m_editor->problem() ? tr("the problem has errors") : m_space->invalidReason();
    m_run->setEnabled(!runner()->isRunning() && why.isEmpty());
    m_run->setToolTip(why.isEmpty() ? tr("Run the study (F5)") : tr("Run is disabled: %1").arg(why));
    if (!why.isEmpty() && m_editor->problem())
        statusBar()->showMessage(tr("Run is disabled: %1").arg(why));
    else if (m_runBlocked && why.isEmpty())
        statusBar()->clearMessage();
    m_runBlocked = !why.isEmpty();
}

QString MainWindow::loadProblemFile(const QString& path)
{
    const Document d = readDocumentFile(path.toStdString());
    if (!d.readable)
        return shown(d.errors.front().str());
    loadProblemText(QString::fromStdString(d.text), path); // its errors, if any, show under the editor
    return {};
}

void MainWindow::loadProblemText(const QString& text, const QString& fileName)
{
    m_editor->setText(text, fileName);
    m_flow->setCurrentWidget(m_editor);
}

void MainWindow::updateTitle()
{
    const QString path = projectPath();
    const QString name = path.isEmpty() ? tr("(no project)") : QFileInfo(path).fileName();
    setWindowTitle(tr("%1 - MPC Tuner Workbench").arg(name));
}

bool MainWindow::openProject(const QString& path)
{
    QString readOnly;
    if (const QString why = m_project->open(path, &readOnly); !why.isEmpty()) {
        error(tr("Open project"), why); // the project shown so far stays
        return false;
    }
    if (!readOnly.isEmpty())
        statusBar()->showMessage(tr("Opened read-only: %1").arg(readOnly), 15000);
    // The problem saved last (by Save, or by the study that ran it) is what the editor shows.
    if (const auto text = m_project->problemToEdit())
        m_editor->setText(QString::fromStdString(text->first), QString::fromStdString(text->second));
    if (const std::optional<StudyRecord>& latest = m_project->latestStudy()) {
        m_space->setBounds(latest->study.options.bounds);
        m_studyPanel->setOptions(latest->study.options);
        m_results->showStudy(*latest, store());
        updateExportState();
        m_resume->setEnabled(latest->study.status != StudyStatus::Finished);
        m_flow->setCurrentWidget(m_results);
    }
    m_studies->setProject(store(), studyId());
    refreshRecentMenu();
    updateTitle();
    return true;
}

void MainWindow::showStoredStudy(long id)
{
    if (!store())
        return;
    try {
        const StudyRecord record = m_project->study(id);
        m_results->showStudy(record, store());
        updateExportState();
        m_resume->setEnabled(record.study.status != StudyStatus::Finished);
    } catch (const std::exception& e) {
        error(tr("Show study"), shown(e.what()));
    }
}

ProblemText MainWindow::editorProblem() const
{
    const std::optional<Problem>& problem = m_editor->problem();
    if (!problem) // a text with errors is not stored
        return {};
    return {m_editor->text().toStdString(), m_editor->fileName().toStdString(), problem->name};
}

bool MainWindow::saved(const QString& why)
{
    if (!why.isEmpty()) {
        error(tr("Save project"), why);
        return false;
    }
    if (m_editor->problem())
        m_editor->markSaved();
    // The views read through the project's connection, which may be another file's now.
    if (studyId())
        showStoredStudy(studyId());
    m_studies->setProject(store(), studyId());
    refreshRecentMenu();
    updateTitle();
    return true;
}

bool MainWindow::saveProjectAs(const QString& path)
{
    if (!saved(m_project->saveAs(path, editorProblem())))
        return false;
    statusBar()->showMessage(tr("Saved %1").arg(path), 4000);
    return true;
}

bool MainWindow::saveProblemText()
{
    if (!m_project->hasProject())
        return false;
    if (!saved(m_project->saveProblem(editorProblem())))
        return false;
    statusBar()->showMessage(tr("Saved %1").arg(projectPath()), 4000);
    return true;
}

bool MainWindow::ensureProject() { return m_project->hasProject() || saved(m_project->ensureProject(editorProblem())); }

void MainWindow::setRunning(bool running)
{
    // One busy state for every job: nothing else long starts while one runs.
    const bool study = running && (runner()->kind() == JobKind::Study || runner()->kind() == JobKind::Recertify);
    m_results->setSimulationAllowed(!running);
    updateRunState();
    m_resume->setEnabled(!running);
    updateExportState();
    m_pause->setEnabled(study);
    m_cancel->setEnabled(running);
    m_pause->setText(tr("&Pause"));
    m_taskProgress->setVisible(running && !study);
    m_taskProgress->setRange(0, 0); // busy until the first report
    m_statusLabel->setText(running ? runner()->title() : tr("idle"));
}

bool MainWindow::refuseWhileBusy(const QString& what)
{
    if (!runner()->isRunning())
        return false;
    statusBar()->showMessage(
        tr("%1: wait for the running job (%2) to finish, or cancel it").arg(what, runner()->title()), 8000);
    return true;
}

void MainWindow::runStudy()
{
    if (refuseWhileBusy(tr("Run study")))
        return;
    m_editor->validate();
    if (!m_editor->problem()) {
        m_flow->setCurrentWidget(m_editor);
        return error(tr("Run study"), tr("The problem has errors; they are listed under the editor."));
    }
    if (!ensureProject())
        return;
    StudyLaunch launch;
    launch.text = m_editor->text().toStdString();
    launch.file = m_editor->fileName().toStdString();
    launch.options = m_studyPanel->options();
    launch.options.bounds = m_space->bounds();
    // As the command line does: this machine's profile of each solver, calibrated first where
    // there is none (part of the study's job).
    launch.thisMachine = m_studyPanel->usesThisMachineProfile();
    try {
        launch.options.validate();
        checkStudyForProblem(*m_editor->problem(), launch.options);
    } catch (const std::exception& e) {
        return error(tr("Run study"), shown(e.what()));
    }
    if (!confirmSize(launch.options, tr("Run study")))
        return;
    m_results->beginStudy(*m_editor->problem(), launch.options);
    updateExportState();
    m_flow->setCurrentWidget(m_results);
    m_starting = m_project->runStudy(launch, m_studyPanel->jobs());
}

void MainWindow::calibrateDevice(SolverKind solver)
{
    if (refuseWhileBusy(tr("Calibrate")))
        return;
    m_editor->validate();
    if (!m_editor->problem())
        return error(tr("Calibrate"), tr("The problem has errors; they are listed under the editor."));
    StudyOptions o = m_studyPanel->options();
    o.bounds = m_space->bounds();
    if (m_project->calibrate(*m_editor->problem(), m_editor->fileName().toStdString(), o, solver))
        statusBar()->showMessage(tr("Calibrating this machine..."), 15000);
}

void MainWindow::profileCalibrated(const CachedProfile& made)
{
    const ProfileValidation& v = made.profile.validation;
    statusBar()->showMessage(tr("This machine's %1 profile: worst solve predicted within %2 % (p95), margin %3; %4")
                                 .arg(solverName(made.profile.solver))
                                 .arg(QLocale().toString(100 * v.worstP95Error, 'f', 1))
                                 .arg(QLocale().toString(made.profile.margin, 'f', 2))
                                 .arg(made.path.empty() ? tr("not cached") : tr("cached in %1").arg(shown(made.path))),
                             15000);
    emit calibrated(true);
}

void MainWindow::resumeStudy()
{
    if (refuseWhileBusy(tr("Resume study")) || !m_project->hasProject())
        return;
    // The size is asked about from the stored options before anything starts.
    long id = studyId();
    try {
        if (!id)
            id = latestStudyId(*store());
        const StudyRecord record = m_project->study(id);
        if (!confirmSize(record.study.options, tr("Resume study")))
            return;
        m_project->setStudyId(id);
        m_results->beginStudy(record.problem, record.study.options, record.study.wallSeconds);
        updateExportState();
    } catch (const std::exception& e) {
        return error(tr("Resume study"), shown(e.what()));
    }
    QString why;
    if (!m_project->resume(m_studyPanel->jobs(), &why)) {
        if (!why.isEmpty())
            error(tr("Resume study"), why);
        return;
    }
    m_flow->setCurrentWidget(m_results);
}

bool MainWindow::recertifyCandidate(int candidate)
{
    if (refuseWhileBusy(tr("Re-certify")) || !m_project->hasProject() || !studyId())
        return false;
    try {
        const StudyRecord record = m_project->study(studyId());
        m_results->beginStudy(record.problem, record.study.options);
        updateExportState();
    } catch (const std::exception& e) {
        error(tr("Re-certify"), shown(e.what()));
        return false;
    }
    m_flow->setCurrentWidget(m_results);
    // This machine is calibrated first, as part of the job, when the study modelled its device.
    m_starting = m_project->recertify(candidate, m_studyPanel->jobs());
    return m_starting;
}

bool MainWindow::confirmSize(const StudyOptions& o, const QString& title)
{
    const double loops = o.maxClosedLoops();
    if (loops <= kConfirmClosedLoops)
        return true;
    const QString question = tr("This study may run up to %1 closed loops (%2 candidates, %3 x %4 scenarios), "
                                "hours to days of computing. Run it?")
                                 .arg(QLocale().toString(loops, 'g', 3))
                                 .arg(o.nTrials)
                                 .arg(o.nBatches)
                                 .arg(o.batchSize);
    if (!m_options.dialogs) { // tests and screenshots: the answer is no
        statusBar()->showMessage(question + tr(" (not run)"), 15000);
        return false;
    }
    return QMessageBox::question(this, title, question) == QMessageBox::Yes;
}

void MainWindow::togglePause()
{
    if (!runner()->isRunning())
        return;
    const bool pause = !runner()->isPaused();
    if (pause)
        runner()->pause();
    else
        runner()->resume();
    m_pause->setText(pause ? tr("Res&ume") : tr("&Pause"));
    m_statusLabel->setText(pause ? tr("paused") : tr("running"));
    m_results->setPaused(pause);
}

void MainWindow::cancelStudy() { runner()->cancel(); }

void MainWindow::updateExportState()
{
    const bool finished = m_results->showsFinishedStudy();
    m_export->setEnabled(!runner()->isRunning() && finished);
    m_export->setToolTip(finished ? tr("Export the certified controller, a setting or the results")
                                  : tr("Export needs a finished study: what an unfinished one holds is not "
                                       "certified (Study > Resume finishes it)"));
}

void MainWindow::exportStudy()
{
    if (!store() || !studyId())
        return error(tr("Export"), tr("Run or open a finished study first."));
    ExportDialog d(*store(), studyId(), m_results->selectedCandidate(), m_options.dialogs, this);
    d.exec();
    if (!d.writtenTo().isEmpty())
        statusBar()->showMessage(d.writtenMessage(), 15000);
    if (d.recertifyRequested() >= 0)
        recertifyCandidate(d.recertifyRequested());
}

bool MainWindow::simulateCandidate(int candidate)
{
    if (refuseWhileBusy(tr("Simulate")) || !m_project->hasProject() || !studyId())
        return false;
    statusBar()->showMessage(tr("Simulating candidate %1...").arg(candidate));
    return m_project->simulateCandidate(candidate);
}

bool MainWindow::simulateLonger(const QList<int>& candidates, int batch, int scenario, double duration)
{
    if (refuseWhileBusy(tr("Simulate for longer")))
        return false;
    const QString unit = m_results->trajectories()->timeUnit();
    statusBar()->showMessage(
        candidates.size() == 1
            ? tr("Simulating candidate %1 for %2 %3...").arg(candidates.front()).arg(duration).arg(unit)
            : tr("Simulating %1 candidates for %2 %3...").arg(candidates.size()).arg(duration).arg(unit));
    return m_project->simulateLonger(candidates, batch, scenario, duration);
}

void MainWindow::closeEvent(QCloseEvent* e)
{
    if (m_editor->isModified() && m_editor->problem()) {
        // Edits not in the project yet: saved, dropped, or the window stays.
        const auto answer =
            !m_options.dialogs
                ? QMessageBox::Discard
                : QMessageBox::question(
                      this, tr("Quit"), tr("The problem has changes that are not in the project. Save them first?"),
                      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
        if (answer == QMessageBox::Cancel) {
            e->ignore();
            return;
        }
        if (answer == QMessageBox::Save && (!ensureProject() || !saveProblemText())) {
            e->ignore();
            return;
        }
    }
    if (runner()->isRunning()) {
        // Asked, then cancelled and joined: what is finished is in the project file.
        if (!!m_options.dialogs &&
            QMessageBox::question(this, tr("Quit"),
                                  tr("%1 is running. Cancel it and quit? (Everything finished is in the project "
                                     "file; a study resumes.)")
                                      .arg(runner()->title())) != QMessageBox::Yes) {
            e->ignore();
            return;
        }
        runner()->cancel();
        runner()->wait();
    }
    QSettings s;
    s.setValue("window/geometry", saveGeometry());
    s.setValue("window/state", saveState());
    e->accept();
}

} // namespace mpct::gui
