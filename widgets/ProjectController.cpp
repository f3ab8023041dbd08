#include "ProjectController.h"
#include "JobRunner.h"
#include "Shown.h"

#include "session/Devices.h"
#include "session/Project.h"
#include "session/Simulation.h"
#include "session/StudyLaunch.h"
#include "session/StudySession.h"

#include <QApplication>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QSettings>
#include <QStandardPaths>

namespace mpct::gui {

ProjectController::ProjectController(const WorkbenchOptions& options, QObject* parent)
    : QObject(parent), m_options(options), m_runner(new JobRunner(this))
{
    connect(m_runner, &JobRunner::taskFinished, this, &ProjectController::onTaskFinished);
    connect(m_runner, &JobRunner::profileCalibrated, this, [this](const CachedProfile& made) {
        m_machineProfiles.push_back(made.profile);
        emit profileMade(made);
    });
    connect(m_runner, &JobRunner::studyStarted, this, [this](long id) {
        m_studyId = id;
        emit studyStarted(id);
    });
}

ProjectController::~ProjectController()
{
    m_runner->cancel();
    m_runner->wait();
}

ProjectStore* ProjectController::store() const { return m_project ? &m_project->store() : nullptr; }

QString ProjectController::path() const { return m_project ? QString::fromStdString(m_project->path()) : QString(); }

QString ProjectController::open(const QString& path, QString* readOnly)
{
    if (m_runner->isRunning())
        return tr("a job is running");
    try {
        std::unique_ptr<Project> p = Project::open(path.toStdString());
        if (readOnly)
            *readOnly = shown(p->readOnlyReason());
        m_project = std::move(p);
    } catch (const std::exception& e) {
        return shown(e.what());
    }
    m_studyId = m_project->latestStudy() ? m_project->latestStudy()->study.id : 0;
    addRecent(path);
    return {};
}

QString ProjectController::saveAs(const QString& path, const ProblemText& problem)
{
    if (m_runner->isRunning())
        return tr("a job is running");
    try {
        if (m_project)
            m_project->saveAs(path.toStdString(), untitledDirectory().toStdString());
        else
            m_project = Project::create(path.toStdString());
        if (!problem.text.empty())
            m_project->saveProblem(problem.text, problem.file, problem.name);
    } catch (const std::exception& e) {
        return shown(e.what());
    }
    addRecent(path);
    return {};
}

QString ProjectController::saveProblem(const ProblemText& problem)
{
    if (!m_project)
        return tr("no project is open");
    if (problem.text.empty())
        return {};
    try {
        m_project->saveProblem(problem.text, problem.file, problem.name);
        return {};
    } catch (const std::exception& e) {
        return shown(e.what());
    }
}

QString ProjectController::ensureProject(const ProblemText& problem)
{
    if (m_project)
        return {};
    const QString dir = untitledDirectory();
    QDir().mkpath(dir);
    return saveAs(dir + "/untitled-" + QDateTime::currentDateTime().toString("yyyyMMdd-hhmmss-zzz") + ".mpcproj",
                  problem);
}

void ProjectController::close()
{
    m_project.reset();
    m_studyId = 0;
}

std::optional<std::pair<std::string, std::string>> ProjectController::problemToEdit() const
{
    if (!m_project)
        return std::nullopt;
    if (const std::optional<StoredProblem> p = m_project->problemToEdit())
        return std::pair{p->text, p->file};
    return std::nullopt;
}

const std::optional<StudyRecord>& ProjectController::latestStudy() const
{
    static const std::optional<StudyRecord> none; // immutable: the answer without a project
    return m_project ? m_project->latestStudy() : none;
}

StudyRecord ProjectController::study(long id) const
{
    if (!m_project)
        throw StoreError("no project is open");
    return loadStudyAsItStands(m_project->store(), id);
}

QString ProjectController::untitledDirectory()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
}

QStringList ProjectController::recentProjects() { return QSettings().value("recentProjects").toStringList(); }

void ProjectController::addRecent(const QString& path)
{
    QSettings s;
    QStringList r = s.value("recentProjects").toStringList();
    r.removeAll(path);
    r.prepend(path);
    while (r.size() > 8)
        r.removeLast();
    s.setValue("recentProjects", r);
    s.sync(); // on disk now: a crash must not lose where the results are
}

QStringList ProjectController::offerUntitledProjects()
{
    // Results land in an untitled project before the user names one; after a crash it is offered
    // again (newest first), as long as it holds a study.
    const QDir dir(untitledDirectory());
    const QStringList recent = recentProjects();
    QStringList found;
    for (const QFileInfo& f : dir.entryInfoList({"untitled-*.mpcproj"}, QDir::Files, QDir::Time | QDir::Reversed)) {
        if (!Project::holdsStudies(f.absoluteFilePath().toStdString()))
            continue; // empty, or not ours to judge here: Open says why if the user picks it
        if (!recent.contains(f.absoluteFilePath()))
            addRecent(f.absoluteFilePath());
        found << f.fileName();
    }
    return found;
}

std::unique_ptr<ProjectStore> ProjectController::jobConnection()
{
    return m_project ? m_project->jobConnection() : nullptr;
}

QString ProjectController::workerExe() const { return QApplication::applicationDirPath() + "/mpctuner"; }

bool ProjectController::runStudy(const StudyLaunch& launch, int jobs)
{
    StudyLaunch l = launch;
    l.known = m_machineProfiles;
    l.backend = m_options.backend;
    return m_runner->startStudy(l, jobConnection(), jobs, workerExe());
}

bool ProjectController::resume(int jobs, QString* error)
{
    if (m_runner->isRunning() || !m_project)
        return false;
    std::unique_ptr<StudySession> session;
    try {
        const long id = m_studyId ? m_studyId : latestStudyId(m_project->store());
        std::unique_ptr<ProjectStore> own = jobConnection();
        session = StudySession::resume(*own, id, m_options.backend);
        session->ownStore(std::move(own));
    } catch (const std::exception& e) {
        if (error)
            *error = shown(e.what());
        return false;
    }
    m_studyId = session->studyId();
    return m_runner->start(std::move(session), jobs, workerExe());
}

bool ProjectController::recertify(int candidate, int jobs)
{
    if (m_runner->isRunning() || !m_project || !m_studyId)
        return false;
    RecertifyLaunch r;
    r.studyId = m_studyId;
    r.candidate = candidate;
    r.solver = SolverKind::Fast;
    r.known = m_machineProfiles;
    r.backend = m_options.backend;
    return m_runner->startRecertification(r, jobConnection(), jobs, workerExe());
}

bool ProjectController::simulateCandidate(int candidate)
{
    // Through the job runner: never beside a study (Ipopt cannot share the process with another).
    if (m_runner->isRunning() || !m_project || !m_studyId)
        return false;
    m_simulated = candidate;
    return m_runner->startTask(JobKind::Simulate, tr("Simulating candidate %1").arg(candidate),
                               [store = std::shared_ptr<ProjectStore>(jobConnection()), id = m_studyId, candidate,
                                backend = m_options.backend](const auto& progress, const auto& cancelled) {
                                   // The job's own connection: the views keep reading through the window's.
                                   simulateStoredCandidate(*store, id, candidate, backend, cancelled);
                                   progress(1, 1);
                               });
}

bool ProjectController::simulateLonger(const QList<int>& candidates, int batch, int scenario, double duration)
{
    if (m_runner->isRunning() || !m_project || !m_studyId || candidates.isEmpty())
        return false;
    auto loops = std::make_shared<std::vector<StoredTrajectory>>();
    m_longer = loops;
    return m_runner->startTask(
        JobKind::SimulateLonger, tr("Simulating for %1").arg(duration),
        [store = std::shared_ptr<ProjectStore>(jobConnection()), id = m_studyId,
         chosen = std::vector<int>(candidates.begin(), candidates.end()), batch, scenario, duration,
         backend = m_options.backend, loops](const auto& progress, const auto& cancelled) {
            *loops = mpct::simulateLonger(*store, id, chosen, batch, scenario, duration, backend, progress, cancelled);
        });
}

bool ProjectController::calibrate(const Problem& problem, const std::string& file, const StudyOptions& options,
                                  SolverKind solver)
{
    auto result = std::make_shared<CachedProfile>();
    m_calibrated = result;
    return m_runner->startTask(
        JobKind::Calibrate, tr("Calibrating this machine (%1 solver)").arg(shown(toString(solver))),
        [problem, file, options, solver, result, backend = m_options.backend](const auto& progress,
                                                                              const auto& cancelled) {
            *result = calibrateForStudy(problem, file, options, solver, backend, progress, cancelled);
        });
}

void ProjectController::onTaskFinished(JobKind kind, const QString& error, bool cancelled)
{
    switch (kind) {
    case JobKind::Simulate: emit simulated(m_simulated, error, cancelled); return;
    case JobKind::SimulateLonger: emit longerSimulated(std::exchange(m_longer, nullptr), error, cancelled); return;
    case JobKind::Calibrate: {
        const std::shared_ptr<CachedProfile> result = std::exchange(m_calibrated, nullptr);
        std::optional<CachedProfile> made;
        if (!cancelled && error.isEmpty() && result && !result->profile.modelHash.empty()) {
            m_machineProfiles.push_back(result->profile);
            made = *result;
        }
        emit calibrationFinished(made, error, cancelled);
        return;
    }
    case JobKind::Study:
    case JobKind::Recertify: return;
    }
}

} // namespace mpct::gui
