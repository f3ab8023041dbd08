#include "ResultsPanel.h"
#include "Shown.h"

#include "CandidateModel.h"
#include "CandidateSelection.h"
#include "CandidatesView.h"
#include "ExclusionsView.h"
#include "ImportanceView.h"
#include "ParallelCoordinates.h"
#include "TradeOffView.h"
#include "TrajectoriesView.h"
#include "design/Certificate.h"
#include "design/Certification.h"
#include "design/StudyOptions.h"

#include <QHBoxLayout>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QTabWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace mpct::gui {

ResultsPanel::ResultsPanel(QWidget* parent) : QWidget(parent)
{
    m_status = new QLabel(tr("No study yet: set up the problem and the search space, then Study > Run."), this);
    m_status->setObjectName("studyStatus");
    m_status->setWordWrap(true); // an interrupted study says where it stands in a sentence or two
    m_certificate = new QLabel(this);
    m_certificate->setObjectName("certificate");
    m_certificate->setWordWrap(true);
    m_certificate->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_certificate->hide();
    m_progress = new QProgressBar(this);
    m_progress->setObjectName("studyProgress");
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_progress->setFormat(tr("%v / %m"));

    // One candidate model and one selection under every view.
    m_model = new CandidateModel(this);
    m_parallel = new ParallelCoordinates(this);
    m_selection = new CandidateSelection(
        m_model, [this](const Candidate& c) { return m_parallel->accepts(c); }, this);
    connect(m_parallel, &ParallelCoordinates::brushChanged, m_selection, &CandidateSelection::refilter);
    m_exclusions = new ExclusionsView(this);
    m_candidates = new CandidatesView(m_selection, this);
    m_tradeOff = new TradeOffView(m_selection, this);
    m_trajectories = new TrajectoriesView(m_selection, this);
    connect(m_trajectories, &TrajectoriesView::simulateRequested, this, &ResultsPanel::simulateRequested);
    connect(m_trajectories, &TrajectoriesView::unavailable, m_status, &QLabel::setText);

    m_tabs = new QTabWidget(this);
    m_tabs->addTab(m_exclusions, tr("Exclusions"));
    m_tabs->addTab(m_candidates, tr("Candidates"));
    m_tabs->addTab(m_tradeOff, tr("Trade-off"));
    m_tabs->addTab(m_trajectories, tr("Trajectories"));
    m_tabs->addTab(m_parallel, tr("Parallel coordinates"));
    m_importance = new ImportanceView(this);
    m_tabs->addTab(m_importance, tr("Importance"));
    connect(m_tabs, &QTabWidget::currentChanged, m_trajectories, &TrajectoriesView::showPendingLive);
    connect(m_selection, &CandidateSelection::changed, this, [this] {
        m_parallel->setSelected(m_selection->selected());
        m_trajectories->reload();
        emit candidateSelected(selectedCandidate());
    });

    auto* l = new QVBoxLayout(this);
    auto* top = new QHBoxLayout();
    top->addWidget(m_status, 1);
    top->addWidget(m_progress, 1);
    l->addLayout(top);
    l->addWidget(m_certificate);
    l->addWidget(m_tabs, 1);
}

QTableView* ResultsPanel::table() const { return m_candidates->table(); }
QChart* ResultsPanel::exclusionChart() const { return m_exclusions->exclusionChart(); }
QChart* ResultsPanel::reasonsChart() const { return m_exclusions->reasonsChart(); }
QChart* ResultsPanel::tradeOffChart() const { return m_tradeOff->chart(); }
const std::vector<QChart*>& ResultsPanel::trajectoryCharts() const { return m_trajectories->charts(); }
int ResultsPanel::liveShown() const { return m_trajectories->liveShown(); }
QPushButton* ResultsPanel::simulateButton() const { return m_trajectories->simulateButton(); }
int ResultsPanel::selectedCandidate() const { return m_selection->current(); }
QList<int> ResultsPanel::selectedCandidates() const { return m_selection->selected(); }
void ResultsPanel::selectCandidate(int index) { m_selection->select(index); }
void ResultsPanel::reloadTrajectories() { m_trajectories->reload(); }
void ResultsPanel::setSimulationAllowed(bool allowed) { m_trajectories->setSimulationAllowed(allowed); }
void ResultsPanel::showLive(ClosedLoopTap::Snapshot sample) { m_trajectories->showLive(std::move(sample)); }

void ResultsPanel::beginStudy(const Problem& problem, const StudyOptions& options, double priorSeconds)
{
    m_problem = problem;
    m_options = options;
    StudyRecord running; // nothing stored to show yet
    running.problem = problem;
    running.study.options = options;
    m_trajectories->setStudy(running, nullptr);
    m_exclusions->setStudy(options, {});
    // Nothing of the study shown before stays: its certificate least of all.
    m_certificate->clear();
    m_certificate->hide();
    m_model->setStudyFinished(false);
    m_model->setCandidates({}, problem.tau, QString::fromLatin1(timeUnitSymbol(problem.timeUnit)));
    m_parallel->clearBrushes();
    m_parallel->setCandidates({}, options.bounds);
    m_importance->setCandidates({}, options.bounds);
    m_progress->setRange(0, options.nBatches);
    m_progress->setValue(0);
    m_clock.start();
    m_pausedMs = 0;
    m_priorSeconds = priorSeconds;
    m_rateFrom.reset();
    m_paused = false;
    m_lastProgress.reset();
    m_status->setText(tr("Running: phase 1 (dichotomy on A0)..."));
    onBatchFinished(-1, 0);
    m_tabs->setCurrentIndex(0);
}

bool ResultsPanel::showsFinishedStudy() const { return m_model->studyFinished(); }

void ResultsPanel::clear(const Problem& problem)
{
    StudyRecord none;
    none.problem = problem;
    showStudy(none, nullptr);
}

void ResultsPanel::showStudy(const StudyRecord& record, const ProjectStore* store)
{
    const Problem& problem = record.problem;
    const StudyOptions& options = record.study.options;
    const std::vector<Candidate>& candidates = record.candidates;
    const std::vector<int>& excluded = record.excludedAfterBatch;
    const long studyId = record.study.id;
    m_problem = problem;
    m_options = options;
    m_exclusions->setStudy(options, excluded);
    m_trajectories->setStudy(record, store);
    m_model->setStudyFinished(record.study.status == StudyStatus::Finished);
    m_model->setCandidates(candidates, problem.tau, QString::fromLatin1(timeUnitSymbol(problem.timeUnit)));
    m_parallel->setCandidates(candidates, options.bounds);
    m_importance->setCandidates(candidates, options.bounds);
    m_progress->setRange(0, options.nBatches);
    m_progress->setValue(static_cast<int>(excluded.size()));
    const auto admissible = admissibleByCost(candidates);
    const int adm = static_cast<int>(admissible.size());
    QString status;
    if (record.study.status != StudyStatus::Finished && studyId > 0) {
        // Where an unfinished study stands, from what is stored, and what Resume will do.
        const int excludedNow =
            static_cast<int>(std::count_if(candidates.begin(), candidates.end(),
                                           [](const Candidate& c) { return c.status == Candidate::Status::Excluded; }));
        const QString where = excluded.empty() ? tr("in phase 1 (the dichotomy on A0)")
                                               : tr("after batch %1 of %2").arg(excluded.size()).arg(options.nBatches);
        status = tr("Study %1, %2 %3: %4 surviving so far (their costs over the batches they passed), %5 excluded, "
                    "of %6 candidates; %7 evaluations stored. Resume continues from there without running them "
                    "again.")
                     .arg(studyId)
                     .arg(record.study.status == StudyStatus::Running ? tr("not finished (running, or stopped "
                                                                           "without a word)")
                                                                      : tr("interrupted"))
                     .arg(where)
                     .arg(adm)
                     .arg(excludedNow)
                     .arg(candidates.size())
                     .arg(record.study.evaluations);
    } else {
        status = tr("Study %1: %2 admissible of %3 candidates").arg(studyId).arg(adm).arg(candidates.size());
        // Over every candidate, excluded ones included (the admissible ones' count follows).
        if (const int distinctAll = m_model->distinctSettings();
            adm < static_cast<int>(candidates.size()) && distinctAll < static_cast<int>(candidates.size()))
            status += distinctAll == 1 ? tr(" (1 distinct setting in all)")
                                       : tr(" (%1 distinct settings in all)").arg(distinctAll);
        if (const size_t distinct = distinctSettings(admissible).size(); distinct < admissible.size()) {
            status += distinct == 1 ? tr(", 1 distinct setting") : tr(", %1 distinct settings").arg(distinct);
            if (distinct == 1 && options.alphaSearch != AlphaSearch::Front)
                status += tr(" - the cost / load front (Study tab, alpha search) also tries cheaper settings");
        }
        if (collapsedAtAlphaOne(options, candidates))
            status += tr(" - they reached alpha = 1, the same setting for all, and it failed: on the Study tab, "
                         "let phase 1 look for the largest admissible alpha");
    }
    m_status->setText(status);
    const QString certificate = record.study.status == StudyStatus::Finished
                                    ? shown(certificatePhrase(problem, options, candidates))
                                    : QString();
    m_certificate->setText(tr("Certificate: %1").arg(certificate));
    m_certificate->setVisible(!certificate.isEmpty());
    onBatchFinished(-1, 0);
    m_tradeOff->draw();
    m_exclusions->drawReasons(candidates);
    // Select the best admissible setting, if any.
    int best = -1;
    double cost = 1e300;
    for (const auto& c : candidates)
        if (c.status == Candidate::Status::Admissible && c.meanCost() < cost) {
            cost = c.meanCost();
            best = c.index;
        }
    if (best >= 0)
        selectCandidate(best);
    else
        m_trajectories->reload();
}

double ResultsPanel::workSeconds() const
{
    if (!m_clock.isValid())
        return m_priorSeconds;
    const qint64 paused = m_pausedMs + (m_paused && m_pauseClock.isValid() ? m_pauseClock.elapsed() : 0);
    return m_priorSeconds + std::max<qint64>(0, m_clock.elapsed() - paused) / 1000.0;
}

void ResultsPanel::onProgress(const StudyProgress& p)
{
    m_lastProgress = p;
    const double el = workSeconds();
    const double done = p.phase == 1 ? 0.0 : p.phase2Done;
    if (p.phase == 2 && !m_rateFrom)
        m_rateFrom = std::make_pair(done, el);
    QString remaining;
    // At this session's rate, once a twentieth of what it has left is done.
    if (m_rateFrom && !m_paused) {
        const auto [done0, el0] = *m_rateFrom;
        if (const double gained = done - done0; gained > 0.05 * (1 - done0) && el > el0)
            remaining = tr(", about %1 s left").arg(QLocale().toString((el - el0) * (1 - done) / gained, 'f', 0));
    }
    const QString state = m_paused ? tr("Paused") : tr("Running");
    m_status->setText(tr("%1: phase %2, batch %3/%4, %5 evaluations, %6 excluded, %7 s elapsed%8")
                          .arg(state)
                          .arg(p.phase)
                          .arg(p.batch + 1)
                          .arg(m_options.nBatches)
                          .arg(p.evaluationsDone)
                          .arg(p.excluded)
                          .arg(QLocale().toString(el, 'f', 1))
                          .arg(remaining));
}

void ResultsPanel::setPaused(bool paused)
{
    if (paused && !m_paused)
        m_pauseClock.start();
    else if (!paused && m_paused && m_pauseClock.isValid())
        m_pausedMs += m_pauseClock.elapsed();
    m_paused = paused;
    if (m_lastProgress)
        onProgress(*m_lastProgress);
    else
        m_status->setText(paused ? tr("Paused: phase 1 (dichotomy on A0)")
                                 : tr("Running: phase 1 (dichotomy on A0)..."));
}

void ResultsPanel::onBatchFinished(int batch, int excluded)
{
    if (batch >= 0)
        m_progress->setValue(batch + 1);
    m_exclusions->batchFinished(batch, excluded, m_model->candidates().size());
}

void ResultsPanel::onCandidates(const std::vector<Candidate>& c)
{
    m_model->setCandidates(c, m_problem.tau, QString::fromLatin1(timeUnitSymbol(m_problem.timeUnit)));
    m_parallel->setCandidates(c, m_options.bounds);
    m_importance->setCandidates(c, m_options.bounds);
    m_tradeOff->draw();
    m_exclusions->drawReasons(c);
}

} // namespace mpct::gui
