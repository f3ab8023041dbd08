#include "MainWindow.h"
#include "ConditionStyle.h"
#include "Shown.h"

#include "base/Files.h"

#include "CandidateModel.h"
#include "ExportDialog.h"
#include "JobRunner.h"
#include "ProblemEditor.h"
#include "ResultsPanel.h"
#include "SearchSpacePanel.h"
#include "StudiesPanel.h"
#include "StudyPanel.h"
#include "TrajectoriesView.h"
#include "device/ProfileCache.h"
#include "model/Model.h"
#include "ocp/OcpModel.h"
#include "session/Documents.h"
#include "session/StudyLaunch.h"
#include "session/StudySession.h"
#include "store/ProjectStore.h"
#include "store/StudyRecord.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QThread>
#include <QToolBar>

#include <algorithm>
#include <cmath>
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
    m_flow->addTab(m_space, tr("2 Search space"));
    m_flow->addTab(m_studyPanel, tr("3 Study"));
    m_flow->addTab(m_results, tr("4 Results"));
    setCentralWidget(m_flow);
    m_statusLabel = new QLabel(this);
    statusBar()->addPermanentWidget(m_statusLabel);
    m_taskProgress = new QProgressBar(this);
    m_taskProgress->setObjectName("taskProgress");
    m_taskProgress->setMaximumWidth(220);
    m_taskProgress->setVisible(false);
    statusBar()->addPermanentWidget(m_taskProgress);
    m_runner = new JobRunner(this);

    connect(m_runner, &JobRunner::busyChanged, this, &MainWindow::setRunning);
    connect(m_runner, &JobRunner::progress, m_results, &ResultsPanel::onProgress);
    connect(m_runner, &JobRunner::batchFinished, m_results, &ResultsPanel::onBatchFinished);
    connect(m_runner, &JobRunner::candidatesUpdated, m_results, &ResultsPanel::onCandidates);
    connect(m_runner, &JobRunner::liveClosedLoop, m_results, &ResultsPanel::showLive);
    connect(m_runner, &JobRunner::taskProgress, this, [this](int done, int total) {
        m_taskProgress->setRange(0, total);
        m_taskProgress->setValue(done);
    });
    connect(m_runner, &JobRunner::taskFinished, this, &MainWindow::onTaskFinished);
    connect(m_runner, &JobRunner::finished, this, [this](const StudyResult& r, long id) {
        m_starting = false;
        m_studyId = id;
        showStoredStudy(id);
        m_studies->setProject(m_store.get(), id);
        statusBar()->showMessage(r.cancelled ? tr("Study %1 interrupted; Study > Resume continues it").arg(id)
                                             : tr("Study %1 finished").arg(id),
                                 10000);
        emit studyFinished(id);
    });
    connect(m_runner, &JobRunner::failed, this, [this](const QString& msg) {
        if (std::exchange(m_starting, false)) // refused before anything was recorded
            return error(tr("Run study"), msg);
        error(tr("Study failed"),
              msg + tr("\n\nEverything evaluated so far is in the project file; Study > Resume continues."));
    });
    connect(m_runner, &JobRunner::calibrating, this, [this](SolverKind k) {
        statusBar()->showMessage(tr("This machine has no %1 profile for this problem yet: calibrating it first (once; "
                                    "it is cached), then the study runs")
                                     .arg(shown(toString(k))),
                                 15000);
        m_taskProgress->setRange(0, 0);
        m_taskProgress->setVisible(true);
    });
    connect(m_runner, &JobRunner::profileCalibrated, this, &MainWindow::profileCalibrated);
    connect(m_runner, &JobRunner::studyStarted, this, [this](long id) {
        m_starting = false;
        m_studyId = id;
        m_editor->markSaved(); // the study recorded the text
        m_taskProgress->setVisible(false);
        m_statusLabel->setText(m_runner->title());
    });
    connect(m_results, &ResultsPanel::simulateRequested, this, &MainWindow::simulateCandidate);
    connect(m_results->trajectories(), &TrajectoriesView::simulateLongerRequested, this, &MainWindow::simulateLonger);
    connect(m_studyPanel, &StudyPanel::calibrateRequested, this,
            [this] { calibrateDevice(m_studyPanel->options().eval.solverKind); });
    buildMenus();
    connect(m_studies, &StudiesPanel::studyChosen, this, [this](long id) {
        if (m_runner->isRunning() || id == m_studyId)
            return; // the running study stays in view
        m_studyId = id;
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
    QSettings s;
    restoreGeometry(s.value("window/geometry").toByteArray());
    restoreState(s.value("window/state").toByteArray());
    if (!loadExample("pvtol"))
        loadProblemText(QString(), QString());
    updateTitle();
    offerUntitledProjects();
}

MainWindow::~MainWindow()
{
    // The job's end is not announced to a window being destroyed.
    disconnect(m_runner, nullptr, this, nullptr);
    disconnect(m_runner, nullptr, m_results, nullptr);
    m_runner->cancel();
    m_runner->wait();
}

void MainWindow::buildMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* newAct = file->addAction(tr("&New project"), this, [this] {
        if (m_runner->isRunning())
            return;
        m_store.reset();
        m_projectPath.clear();
        m_studyId = 0;
        m_studies->setProject(nullptr, 0);
        loadExample("pvtol");
        m_results->clear(*m_editor->problem());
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
    refreshRecentMenu();
    QAction* saveAct = file->addAction(tr("&Save"), this, [this] {
        if (m_projectPath.isEmpty() || m_projectPath.contains("/untitled-")) {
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
    m_export = file->addAction(tr("&Export..."), this, [this] {
        if (!m_store || !m_studyId)
            return error(tr("Export"), tr("Run or open a finished study first."));
        ExportDialog d(*m_store, m_studyId, m_results->selectedCandidate(), m_options.dialogs, this);
        d.exec();
        if (!d.writtenTo().isEmpty())
            statusBar()->showMessage(d.writtenMessage(), 15000);
        if (d.recertifyRequested() >= 0)
            recertifyCandidate(d.recertifyRequested());
    });
    m_export->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* examples = menuBar()->addMenu(tr("E&xamples"));
    examples->addAction(tr("PVTOL aircraft (paper Sec. V)"), this, [this] { loadExample("pvtol"); });
    examples->addAction(tr("CSTR reactor"), this, [this] { loadExample("cstr"); });
    examples->addAction(tr("CSTR in hours (control moves, temperature bounds)"), this,
                        [this] { loadExample("cstr_hours"); });
    examples->addAction(tr("PVTOL as deployed (noise, an unknown force, a set-point step)"), this,
                        [this] { loadExample("pvtol_deployed"); });
    examples->addAction(tr("Cart-pole (an unstable open loop)"), this, [this] { loadExample("cartpole"); });
    examples->addAction(tr("Kinematic car (driven to a point)"), this, [this] { loadExample("car"); });
    examples->addAction(tr("Furnace (slow, in minutes)"), this, [this] { loadExample("thermal"); });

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
    m_run->setEnabled(!m_runner->isRunning() && why.isEmpty());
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
    const QString name = m_projectPath.isEmpty() ? tr("(no project)") : QFileInfo(m_projectPath).fileName();
    setWindowTitle(tr("%1 - MPC Tuner Workbench").arg(name));
}

void MainWindow::addRecent(const QString& path)
{
    QSettings s;
    QStringList r = s.value("recentProjects").toStringList();
    r.removeAll(path);
    r.prepend(path);
    while (r.size() > 8)
        r.removeLast();
    s.setValue("recentProjects", r);
    s.sync(); // on disk now: a crash must not lose where the results are
    refreshRecentMenu();
}

void MainWindow::offerUntitledProjects()
{
    // Results land in an untitled project before the user names one; after a crash it is offered
    // again here (newest first), as long as it holds a study.
    const QDir dir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation));
    const QStringList recent = QSettings().value("recentProjects").toStringList();
    QStringList found;
    for (const QFileInfo& f : dir.entryInfoList({"untitled-*.mpcproj"}, QDir::Files, QDir::Time | QDir::Reversed)) {
        try {
            if (ProjectStore::open(f.absoluteFilePath().toStdString(), ProjectStore::Mode::ReadOnly)->studies().empty())
                continue;
        } catch (const std::exception&) {
            continue; // not ours to judge here: Open says why if the user picks it
        }
        if (!recent.contains(f.absoluteFilePath()))
            addRecent(f.absoluteFilePath());
        found << f.fileName();
    }
    if (!found.isEmpty())
        statusBar()->showMessage(
            tr("Untitled projects with studies from earlier sessions: %1 (File > Open recent)").arg(found.join(", ")),
            30000);
}

void MainWindow::refreshRecentMenu()
{
    m_recent->clear();
    for (const QString& p : QSettings().value("recentProjects").toStringList())
        m_recent->addAction(p, this, [this, p] { openProject(p); });
    m_recent->setEnabled(!m_recent->isEmpty());
}

bool MainWindow::openProject(const QString& path)
{
    if (m_runner->isRunning())
        return false;
    std::unique_ptr<ProjectStore> store;
    try {
        store = ProjectStore::open(path.toStdString(), ProjectStore::Mode::ReadWrite);
    } catch (const StoreError& e) {
        // Still readable? Then show it read-only rather than nothing.
        try {
            store = ProjectStore::open(path.toStdString(), ProjectStore::Mode::ReadOnly);
            statusBar()->showMessage(tr("Opened read-only: %1").arg(shown(e.what())), 15000);
        } catch (const StoreError&) {
            error(tr("Open project"), shown(e.what()));
            return false;
        }
    }
    // Everything it holds is read and checked before the window switches to it: a damaged file
    // is refused with where it is damaged, and the project shown so far stays.
    std::vector<StoredProblem> problems;
    std::optional<StudyRecord> latest;
    try {
        problems = store->problems();
        const auto studies = store->studies();
        if (!studies.empty())
            latest = loadStudyAsItStands(*store, studies.back().id);
    } catch (const std::exception& e) {
        error(tr("Open project"), shown(e.what()));
        return false;
    }
    m_store = std::move(store);
    m_projectPath = path;
    m_studyId = 0;
    if (latest) {
        m_editor->setText(QString::fromStdString(latest->stored.text), QString::fromStdString(latest->stored.file));
        m_space->setBounds(latest->study.options.bounds);
        m_studyPanel->setOptions(latest->study.options);
        m_studyId = latest->study.id;
        m_results->showStudy(*latest, m_store.get());
        m_resume->setEnabled(latest->study.status != StudyStatus::Finished);
        m_flow->setCurrentWidget(m_results);
    } else if (!problems.empty()) {
        m_editor->setText(QString::fromStdString(problems.back().text), QString::fromStdString(problems.back().file));
    }
    m_studies->setProject(m_store.get(), m_studyId);
    addRecent(path);
    updateTitle();
    return true;
}

void MainWindow::showStoredStudy(long id)
{
    if (!m_store)
        return;
    try {
        const StudyRecord record = loadStudyAsItStands(*m_store, id);
        m_results->showStudy(record, m_store.get());
        m_resume->setEnabled(record.study.status != StudyStatus::Finished);
    } catch (const std::exception& e) {
        error(tr("Show study"), shown(e.what()));
    }
}

bool MainWindow::saveProjectAs(const QString& path)
{
    if (m_runner->isRunning())
        return false;
    try {
        if (m_store) {
            const std::string old = m_store->path();
            m_store.reset(); // closing checkpoints the journal into the file
            QFile::remove(path);
            if (!QFile::copy(QString::fromStdString(old), path))
                throw StoreError(path.toStdString() + ": cannot write the copy");
            // An untitled project saved under a name is that name now: not offered again later.
            const QFileInfo was(QString::fromStdString(old));
            if (was.fileName().startsWith("untitled-") &&
                was.absolutePath() == QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
                for (const char* ext : {"", "-wal", "-shm"})
                    QFile::remove(was.absoluteFilePath() + ext);
        }
        m_store = ProjectStore::open(path.toStdString(), ProjectStore::Mode::Create);
        if (m_editor->problem()) {
            m_store->addProblem(m_editor->text().toStdString(), m_editor->fileName().toStdString(),
                                m_editor->problem()->name);
            m_editor->markSaved();
        }
    } catch (const StoreError& e) {
        error(tr("Save project"), shown(e.what()));
        return false;
    }
    m_projectPath = path;
    m_studies->setProject(m_store.get(), m_studyId);
    addRecent(path);
    updateTitle();
    statusBar()->showMessage(tr("Saved %1").arg(path), 4000);
    return true;
}

bool MainWindow::saveProblemText()
{
    if (!m_store)
        return false;
    try {
        if (m_editor->problem()) {
            m_store->addProblem(m_editor->text().toStdString(), m_editor->fileName().toStdString(),
                                m_editor->problem()->name);
            m_editor->markSaved();
        }
        statusBar()->showMessage(tr("Saved %1").arg(m_projectPath), 4000);
        return true;
    } catch (const std::exception& e) {
        error(tr("Save project"), shown(e.what()));
        return false;
    }
}

bool MainWindow::ensureProject()
{
    if (m_store)
        return true;
    // Results land in a file as they are produced; before the user names one, it is an
    // untitled project in the data directory (Save As moves it).
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    QDir().mkpath(dir);
    const QString path = dir + "/untitled-" + QDateTime::currentDateTime().toString("yyyyMMdd-hhmmss-zzz") + ".mpcproj";
    return saveProjectAs(path);
}

void MainWindow::setRunning(bool running)
{
    // One busy state for every job: nothing else long starts while one runs.
    const bool study = running && (m_runner->kind() == JobKind::Study || m_runner->kind() == JobKind::Recertify);
    m_results->setSimulationAllowed(!running);
    updateRunState();
    m_resume->setEnabled(!running);
    m_export->setEnabled(!running);
    m_pause->setEnabled(study);
    m_cancel->setEnabled(running);
    m_pause->setText(tr("&Pause"));
    m_taskProgress->setVisible(running && !study);
    m_taskProgress->setRange(0, 0); // busy until the first report
    m_statusLabel->setText(running ? m_runner->title() : tr("idle"));
}

bool MainWindow::refuseWhileBusy(const QString& what)
{
    if (!m_runner->isRunning())
        return false;
    statusBar()->showMessage(
        tr("%1: wait for the running job (%2) to finish, or cancel it").arg(what, m_runner->title()), 8000);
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
    launch.known = m_machineProfiles;
    launch.backend = m_options.backend;
    try {
        launch.options.validate();
        checkStudyForProblem(*m_editor->problem(), launch.options);
    } catch (const std::exception& e) {
        return error(tr("Run study"), shown(e.what()));
    }
    if (!confirmSize(launch.options, tr("Run study")))
        return;
    m_results->beginStudy(*m_editor->problem(), launch.options);
    m_flow->setCurrentWidget(m_results);
    m_starting = m_runner->startStudy(launch, jobConnection(), m_studyPanel->jobs(),
                                      QApplication::applicationDirPath() + "/mpctuner");
}

std::optional<DeviceProfile> MainWindow::machineProfile(const std::string& modelHash, SolverKind solver) const
{
    for (const DeviceProfile& p : m_machineProfiles)
        if (p.modelHash == modelHash && p.solver == solver)
            return p;
    return readCachedProfile(modelHash, solver);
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
    const CalibrationOptions co = calibrationForStudy(o, solver);
    const Problem problem = *m_editor->problem();
    const std::string file = m_editor->fileName().toStdString();
    auto result = std::make_shared<CachedProfile>();
    m_calibrated = result;
    m_runner->startTask(
        JobKind::Calibrate, tr("Calibrating this machine (%1 solver)").arg(solverName(solver)),
        [problem, file, co, result, backend = m_options.backend](const auto& progress, const auto& cancelled) {
            const auto model = OcpModel::compile(problem, file, backend);
            *result = thisMachineProfile(model, co, progress, cancelled);
        });
    statusBar()->showMessage(tr("Calibrating this machine..."), 15000);
}

void MainWindow::profileCalibrated(const CachedProfile& made)
{
    m_machineProfiles.push_back(made.profile);
    const ProfileValidation& v = made.profile.validation;
    statusBar()->showMessage(tr("This machine's %1 profile: worst solve predicted within %2 % (p95), margin %3; %4")
                                 .arg(solverName(made.profile.solver))
                                 .arg(QLocale().toString(100 * v.worstP95Error, 'f', 1))
                                 .arg(QLocale().toString(made.profile.margin, 'f', 2))
                                 .arg(made.path.empty() ? tr("not cached") : tr("cached in %1").arg(shown(made.path))),
                             15000);
    emit calibrated(true);
}

void MainWindow::onTaskFinished(JobKind kind, const QString& message, bool cancelled)
{
    if (kind == JobKind::SimulateLonger) {
        std::shared_ptr<std::vector<StoredTrajectory>> loops = std::move(m_longer);
        if (loops && message.isEmpty() && !cancelled) {
            m_results->trajectories()->showLonger(std::move(*loops));
            statusBar()->showMessage(tr("The longer closed loops are drawn over the stored ones"), 5000);
        } else {
            statusBar()->showMessage(cancelled ? tr("Simulation cancelled") : tr("Simulation failed: %1").arg(message),
                                     10000);
        }
        emit longerSimulated(!cancelled && message.isEmpty());
        return;
    }
    if (kind == JobKind::Simulate) {
        m_results->reloadTrajectories();
        statusBar()->showMessage(message.isEmpty() ? tr("Candidate %1 simulated").arg(m_simulated) : message,
                                 message.isEmpty() ? 5000 : 10000);
        emit candidateSimulated(m_simulated);
        return;
    }
    if (kind != JobKind::Calibrate)
        return;
    m_starting = false; // a Run whose calibration was cancelled started no study
    const std::shared_ptr<CachedProfile> result = std::move(m_calibrated);
    if (cancelled || !message.isEmpty() || !result || result->profile.modelHash.empty()) {
        statusBar()->showMessage(cancelled ? tr("Calibration cancelled; nothing was stored")
                                           : tr("Calibration failed: %1").arg(message),
                                 10000);
        emit calibrated(false);
        return;
    }
    profileCalibrated(*result);
    m_studyPanel->selectProfile(result->profile);
}

void MainWindow::resumeStudy()
{
    if (refuseWhileBusy(tr("Resume study")) || !m_store)
        return;
    std::unique_ptr<StudySession> session;
    try {
        long id = m_studyId;
        if (!id) {
            const auto all = m_store->studies();
            if (all.empty())
                return;
            id = all.back().id;
        }
        std::unique_ptr<ProjectStore> own = jobConnection();
        session = StudySession::resume(*own, id, m_options.backend);
        session->ownStore(std::move(own));
    } catch (const std::exception& e) {
        return error(tr("Resume study"), shown(e.what()));
    }
    if (!confirmSize(session->options(), tr("Resume study")))
        return;
    m_results->beginStudy(session->problem(), session->options());
    m_flow->setCurrentWidget(m_results);
    m_runner->start(std::move(session), m_studyPanel->jobs(), QApplication::applicationDirPath() + "/mpctuner");
}

bool MainWindow::recertifyCandidate(int candidate)
{
    if (refuseWhileBusy(tr("Re-certify")) || !m_store || !m_studyId)
        return false;
    std::unique_ptr<StudySession> session;
    try {
        const StudyRecord record = loadStudy(*m_store, m_studyId);
        std::vector<DeviceProfile> devices;
        const EvalOptions& eval = record.study.options.eval;
        if (!eval.devices.empty() && !eval.deviceFor(SolverKind::Fast)) {
            // The study modelled its device: so does the re-certification, with this machine's profile.
            std::optional<DeviceProfile> p = machineProfile(modelHash(record.problem), SolverKind::Fast);
            if (!p) {
                error(tr("Re-certify"), tr("The study modelled its device; this machine has no profile for the fast "
                                           "solver yet: calibrate it first (Study > Target device > Calibrate)."));
                return false;
            }
            devices.push_back(*p);
        }
        std::unique_ptr<ProjectStore> own = jobConnection();
        session = StudySession::recertify(*own, m_studyId, candidate, SolverKind::Fast, devices, m_options.backend);
        session->ownStore(std::move(own));
    } catch (const std::exception& e) {
        error(tr("Re-certify"), shown(e.what()));
        return false;
    }
    m_studyId = session->studyId();
    m_results->beginStudy(session->problem(), session->options());
    m_flow->setCurrentWidget(m_results);
    return m_runner->start(std::move(session), m_studyPanel->jobs(), QApplication::applicationDirPath() + "/mpctuner",
                           JobKind::Recertify);
}

bool MainWindow::confirmSize(const StudyOptions& o, const QString& title)
{
    // At most: phase 1's dichotomy and scan on A0, then every candidate through every batch.
    const double phase1 = 3.0 + std::ceil(std::log2(1.0 / o.eps)) + std::ceil(1.0 / o.eps);
    // Phase 2 certifies up to maxCandidates() settings (several per sigma with the front search).
    const double loops = o.batchSize * (static_cast<double>(o.nTrials) * phase1 +
                                        static_cast<double>(o.maxCandidates()) * (o.nBatches - 1));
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
    if (!m_runner->isRunning())
        return;
    if (m_runner->isPaused()) {
        m_runner->resume();
        m_pause->setText(tr("&Pause"));
        m_statusLabel->setText(tr("running"));
        m_results->setPaused(false);
    } else {
        m_runner->pause();
        m_pause->setText(tr("Res&ume"));
        m_statusLabel->setText(tr("paused"));
        m_results->setPaused(true);
    }
}

void MainWindow::cancelStudy() { m_runner->cancel(); }

bool MainWindow::simulateCandidate(int candidate)
{
    // Through the job runner: never beside a study (Ipopt cannot share the process with another).
    if (refuseWhileBusy(tr("Simulate")) || !m_store || !m_studyId)
        return false;
    std::shared_ptr<const OcpModel> model;
    Candidate c;
    StudyOptions o;
    std::vector<Scenario> scenarios;
    try {
        const StudyRecord record = loadStudy(*m_store, m_studyId);
        const auto it = std::find_if(record.candidates.begin(), record.candidates.end(),
                                     [&](const Candidate& k) { return k.index == candidate; });
        if (it == record.candidates.end())
            return false;
        model = OcpModel::compile(record.problem, record.stored.file, m_options.backend);
        c = *it;
        o = record.study.options;
        scenarios = record.batches.at(0);
    } catch (const std::exception& e) {
        error(tr("Simulate"), shown(e.what()));
        return false;
    }
    m_simulated = candidate;
    statusBar()->showMessage(tr("Simulating candidate %1 on %2 scenarios...").arg(candidate).arg(scenarios.size()));
    return m_runner->startTask(JobKind::Simulate, tr("Simulating candidate %1").arg(candidate),
                               [store = std::shared_ptr<ProjectStore>(jobConnection()), id = m_studyId, model, c, o,
                                scenarios](const auto& progress, const auto& cancelled) {
                                   // The job's own connection: the views keep reading through the window's.
                                   storeClosedLoops(*store, id, model, c, o.eval, scenarios, cancelled);
                                   progress(1, 1);
                               });
}

bool MainWindow::simulateLonger(const QList<int>& candidates, int batch, int scenario, double duration)
{
    if (refuseWhileBusy(tr("Simulate for longer")) || !m_store || !m_studyId || candidates.isEmpty())
        return false;
    std::shared_ptr<const OcpModel> model;
    std::vector<Candidate> chosen;
    StudyOptions o;
    Scenario sc;
    QString unit; // the document's time unit
    try {
        const StudyRecord record = loadStudy(*m_store, m_studyId);
        for (int idx : candidates)
            for (const Candidate& c : record.candidates)
                if (c.index == idx && c.status != Candidate::Status::Pending)
                    chosen.push_back(c);
        sc = record.batches.at(static_cast<size_t>(batch)).at(static_cast<size_t>(scenario));
        model = OcpModel::compile(record.problem, record.stored.file, m_options.backend);
        o = record.study.options;
        unit = QString::fromLatin1(timeUnitSymbol(record.problem.timeUnit));
    } catch (const std::exception& e) {
        error(tr("Simulate for longer"), shown(e.what()));
        return false;
    }
    // The certified part as the study ran it, then on to `duration` for the charts only.
    o.eval.sim.duration = duration;
    auto loops = std::make_shared<std::vector<StoredTrajectory>>();
    m_longer = loops;
    statusBar()->showMessage(
        chosen.size() == 1
            ? tr("Simulating candidate %1 for %2 %3...").arg(chosen.front().index).arg(duration).arg(unit)
            : tr("Simulating %1 candidates for %2 %3...").arg(chosen.size()).arg(duration).arg(unit));
    return m_runner->startTask(
        JobKind::SimulateLonger, tr("Simulating for %1 %2").arg(duration).arg(unit),
        [model, chosen, o, sc, batch, scenario, loops](const auto& progress, const auto& cancelled) {
            for (size_t i = 0; i < chosen.size() && !(cancelled && cancelled()); ++i) {
                const Candidate& c = chosen[i];
                for (ClosedLoopResult& r : closedLoops(model, c.pi, c.solver, o.eval, {sc}, cancelled))
                    loops->push_back(StoredTrajectory{c.index, batch, scenario, std::move(r)});
                progress(static_cast<int>(i + 1), static_cast<int>(chosen.size()));
            }
        });
}

std::unique_ptr<ProjectStore> MainWindow::jobConnection() { return m_store ? m_store->anotherConnection() : nullptr; }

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
    if (m_runner->isRunning()) {
        // Asked, then cancelled and joined: what is finished is in the project file.
        if (!!m_options.dialogs &&
            QMessageBox::question(this, tr("Quit"),
                                  tr("%1 is running. Cancel it and quit? (Everything finished is in the project "
                                     "file; a study resumes.)")
                                      .arg(m_runner->title())) != QMessageBox::Yes) {
            e->ignore();
            return;
        }
        m_runner->cancel();
        m_runner->wait();
    }
    QSettings s;
    s.setValue("window/geometry", saveGeometry());
    s.setValue("window/state", saveState());
    e->accept();
}

} // namespace mpct::gui
