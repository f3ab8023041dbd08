#include "MainWindow.h"

#include "CandidateModel.h"
#include "ExportDialog.h"
#include "ProblemEditor.h"
#include "ResultsPanel.h"
#include "SearchSpacePanel.h"
#include "StudyPanel.h"
#include "StudyRunner.h"
#include "ocp/OcpModel.h"
#include "problem/ProblemReader.h"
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
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QThread>
#include <QToolBar>

#include <algorithm>
#include <cmath>

namespace mpct::gui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
    setObjectName("MainWindow");
    m_editor = new ProblemEditor(this);
    m_space = new SearchSpacePanel(this);
    m_studyPanel = new StudyPanel(this);
    m_results = new ResultsPanel(this);
    m_flow = new QTabWidget(this);
    m_flow->setObjectName("flow");
    m_flow->addTab(m_editor, tr("1 Problem"));
    m_flow->addTab(m_space, tr("2 Search space"));
    m_flow->addTab(m_studyPanel, tr("3 Study"));
    m_flow->addTab(m_results, tr("4 Results"));
    setCentralWidget(m_flow);
    m_statusLabel = new QLabel(this);
    statusBar()->addPermanentWidget(m_statusLabel);
    m_runner = new StudyRunner(this);

    connect(m_runner, &StudyRunner::progress, m_results, &ResultsPanel::onProgress);
    connect(m_runner, &StudyRunner::batchFinished, m_results, &ResultsPanel::onBatchFinished);
    connect(m_runner, &StudyRunner::candidatesUpdated, m_results, &ResultsPanel::onCandidates);
    connect(m_runner, &StudyRunner::finished, this, [this](const StudyResult& r, long id) {
        setRunning(false);
        m_studyId = id;
        showStoredStudy(id);
        statusBar()->showMessage(r.cancelled ? tr("Study %1 interrupted; Study > Resume continues it").arg(id)
                                             : tr("Study %1 finished").arg(id),
                                 10000);
        emit studyFinished(id);
    });
    connect(m_runner, &StudyRunner::failed, this, [this](const QString& msg) {
        setRunning(false);
        error(tr("Study failed"),
              msg + tr("\n\nEverything evaluated so far is in the project file; Study > Resume continues."));
    });
    connect(m_results, &ResultsPanel::simulateRequested, this, &MainWindow::simulateCandidate);
    connect(m_editor, &ProblemEditor::validated, this, [this](bool ok) {
        m_run->setEnabled(ok && !m_runner->isRunning());
        m_statusLabel->setText(ok ? tr("problem valid") : tr("problem has errors"));
    });

    buildMenus();
    QSettings s;
    restoreGeometry(s.value("window/geometry").toByteArray());
    restoreState(s.value("window/state").toByteArray());
    if (!loadExample("pvtol"))
        loadProblemText(QString(), QString());
    updateTitle();
}

MainWindow::~MainWindow()
{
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
        QFile f(p);
        if (!f.open(QIODevice::ReadOnly))
            return error(tr("Open problem"), tr("Cannot read %1").arg(p));
        loadProblemText(QString::fromUtf8(f.readAll()), p);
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
        try {
            if (m_editor->problem())
                m_store->addProblem(m_editor->text().toStdString(), m_editor->fileName().toStdString(),
                                    m_editor->problem()->name);
            statusBar()->showMessage(tr("Saved %1").arg(m_projectPath), 4000);
        } catch (const std::exception& e) {
            error(tr("Save project"), QString::fromStdString(e.what()));
        }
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
        ExportDialog d(*m_store, m_studyId, m_results->selectedCandidate(), this);
        d.exec();
    });
    m_export->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* examples = menuBar()->addMenu(tr("E&xamples"));
    examples->addAction(tr("PVTOL aircraft (paper Sec. V)"), this, [this] { loadExample("pvtol"); });
    examples->addAction(tr("CSTR reactor"), this, [this] { loadExample("cstr"); });

    QMenu* study = menuBar()->addMenu(tr("&Study"));
    m_run = study->addAction(tr("&Run"), this, &MainWindow::runStudy);
    m_run->setShortcut(QKeySequence(Qt::Key_F5));
    m_pause = study->addAction(tr("&Pause"), this, &MainWindow::togglePause);
    m_pause->setShortcut(QKeySequence(Qt::Key_F6));
    m_cancel = study->addAction(tr("&Cancel"), this, &MainWindow::cancelStudy);
    m_cancel->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F5));
    m_resume = study->addAction(tr("Resume &interrupted study"), this, &MainWindow::resumeStudy);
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
    if (qEnvironmentVariableIsSet("MPCT_NO_DIALOGS")) // tests and screenshots: no modal boxes
        return;
    QMessageBox::critical(this, title, message);
}

bool MainWindow::loadExample(const QString& name)
{
    QFile f(":/examples/" + name + ".toml");
    if (!f.open(QIODevice::ReadOnly))
        return false;
    loadProblemText(QString::fromUtf8(f.readAll()), name + ".toml");
    return true;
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
    refreshRecentMenu();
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
            statusBar()->showMessage(tr("Opened read-only: %1").arg(QString::fromStdString(e.what())), 15000);
        } catch (const StoreError&) {
            error(tr("Open project"), QString::fromStdString(e.what()));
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
            latest = loadStudy(*store, studies.back().id);
    } catch (const std::exception& e) {
        error(tr("Open project"), QString::fromStdString(e.what()));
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
    addRecent(path);
    updateTitle();
    return true;
}

void MainWindow::showStoredStudy(long id)
{
    if (!m_store)
        return;
    try {
        const StudyRecord record = loadStudy(*m_store, id);
        m_results->showStudy(record, m_store.get());
        m_resume->setEnabled(record.study.status != StudyStatus::Finished);
    } catch (const std::exception& e) {
        error(tr("Show study"), QString::fromStdString(e.what()));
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
        }
        m_store = ProjectStore::open(path.toStdString(), ProjectStore::Mode::Create);
        if (m_editor->problem())
            m_store->addProblem(m_editor->text().toStdString(), m_editor->fileName().toStdString(),
                                m_editor->problem()->name);
    } catch (const StoreError& e) {
        error(tr("Save project"), QString::fromStdString(e.what()));
        return false;
    }
    m_projectPath = path;
    addRecent(path);
    updateTitle();
    statusBar()->showMessage(tr("Saved %1").arg(path), 4000);
    return true;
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
    m_results->setSimulationAllowed(!running);
    m_run->setEnabled(!running && m_editor->problem().has_value());
    m_resume->setEnabled(!running);
    m_pause->setEnabled(running);
    m_cancel->setEnabled(running);
    m_pause->setText(tr("&Pause"));
    m_statusLabel->setText(running ? tr("running") : tr("idle"));
}

void MainWindow::runStudy()
{
    if (m_runner->isRunning())
        return;
    m_editor->validate();
    if (!m_editor->problem()) {
        m_flow->setCurrentWidget(m_editor);
        return error(tr("Run study"), tr("The problem has errors; they are listed under the editor."));
    }
    if (!ensureProject())
        return;
    StudyOptions o = m_studyPanel->options();
    o.bounds = m_space->bounds();
    if (!confirmSize(o, tr("Run study")))
        return;
    std::unique_ptr<StudySession> session;
    try {
        session =
            StudySession::create(m_store.get(), m_editor->text().toStdString(), m_editor->fileName().toStdString(), o);
    } catch (const std::exception& e) {
        return error(tr("Run study"), QString::fromStdString(e.what()));
    }
    m_studyId = session->studyId();
    m_results->beginStudy(*m_editor->problem(), o);
    m_flow->setCurrentWidget(m_results);
    setRunning(true);
    m_runner->start(std::move(session), m_store.get(), m_studyPanel->jobs(),
                    QApplication::applicationDirPath() + "/mpctuner");
}

void MainWindow::resumeStudy()
{
    if (m_runner->isRunning() || !m_store)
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
        session = StudySession::resume(*m_store, id);
    } catch (const std::exception& e) {
        return error(tr("Resume study"), QString::fromStdString(e.what()));
    }
    if (!confirmSize(session->options(), tr("Resume study")))
        return;
    m_results->beginStudy(session->problem(), session->options());
    m_flow->setCurrentWidget(m_results);
    setRunning(true);
    m_runner->start(std::move(session), m_store.get(), m_studyPanel->jobs(),
                    QApplication::applicationDirPath() + "/mpctuner");
}

bool MainWindow::confirmSize(const StudyOptions& o, const QString& title)
{
    // At most: phase 1's dichotomy and scan on A0, then every candidate through every batch.
    const double phase1 = 3.0 + std::ceil(std::log2(1.0 / o.eps)) + std::ceil(1.0 / o.eps);
    const double loops = static_cast<double>(o.nTrials) * o.batchSize * (phase1 + (o.nBatches - 1));
    if (loops <= kConfirmClosedLoops)
        return true;
    const QString question = tr("This study may run up to %1 closed loops (%2 candidates, %3 x %4 scenarios), "
                                "hours to days of computing. Run it?")
                                 .arg(loops, 0, 'g', 3)
                                 .arg(o.nTrials)
                                 .arg(o.nBatches)
                                 .arg(o.batchSize);
    if (qEnvironmentVariableIsSet("MPCT_NO_DIALOGS")) { // tests and screenshots: the answer is no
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
    } else {
        m_runner->pause();
        m_pause->setText(tr("Res&ume"));
        m_statusLabel->setText(tr("paused"));
    }
}

void MainWindow::cancelStudy() { m_runner->cancel(); }

void MainWindow::simulateCandidate(int candidate)
{
    // Ipopt cannot share the process with a running study's in-process solver.
    if (!m_store || !m_studyId || m_runner->isRunning())
        return;
    std::shared_ptr<const OcpModel> model;
    Candidate c;
    StudyOptions o;
    std::vector<Scenario> scenarios;
    try {
        const StudyRecord record = loadStudy(*m_store, m_studyId);
        const auto it = std::find_if(record.candidates.begin(), record.candidates.end(),
                                     [&](const Candidate& k) { return k.index == candidate; });
        if (it == record.candidates.end())
            return;
        model = OcpModel::compile(record.problem);
        c = *it;
        o = record.study.options;
        scenarios = record.batches.at(0);
    } catch (const std::exception& e) {
        return error(tr("Simulate"), QString::fromStdString(e.what()));
    }
    auto error = std::make_shared<QString>();
    m_results->setSimulationAllowed(false);
    m_run->setEnabled(false);
    statusBar()->showMessage(tr("Simulating candidate %1 on %2 scenarios...").arg(candidate).arg(scenarios.size()));
    QThread* t = QThread::create([store = m_store.get(), id = m_studyId, model, c, o, scenarios, error] {
        try {
            storeClosedLoops(*store, id, model, c, o.eval, scenarios);
        } catch (const std::exception& e) {
            *error = QString::fromStdString(e.what()); // a read-only project: shown, not stored
        }
    });
    connect(t, &QThread::finished, this, [this, t, error, candidate] {
        t->deleteLater();
        m_results->setSimulationAllowed(true);
        m_run->setEnabled(m_editor->problem().has_value());
        m_results->reloadTrajectories();
        statusBar()->showMessage(error->isEmpty() ? tr("Candidate %1 simulated").arg(candidate) : *error,
                                 error->isEmpty() ? 5000 : 10000);
        emit candidateSimulated(candidate);
    });
    t->start();
}

void MainWindow::closeEvent(QCloseEvent* e)
{
    if (m_runner->isRunning()) {
        m_runner->cancel();
        m_runner->wait();
    }
    QSettings s;
    s.setValue("window/geometry", saveGeometry());
    s.setValue("window/state", saveState());
    e->accept();
}

} // namespace mpct::gui
