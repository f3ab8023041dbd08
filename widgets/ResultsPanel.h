#pragma once
/// \file ResultsPanel.h
/// Results as they arrive and after the fact: the status, progress and certificate above one
/// tab per view (ExclusionsView, CandidatesView, TradeOffView, TrajectoriesView,
/// ParallelCoordinates; the Studies tab is added by the window), all over one candidate model
/// and one selection (CandidateSelection).

#include "MetaTypes.h"
#include "design/Evaluation.h"
#include "design/Study.h"
#include "problem/Problem.h"
#include "store/ProjectStore.h"
#include "store/StudyRecord.h"

#include <QElapsedTimer>
#include <QWidget>
#include <optional>

class QChart;
class QCheckBox;
class QComboBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QScatterSeries;
class QLineSeries;
class QSortFilterProxyModel;
class QTableView;
class QTabWidget;

namespace mpct::gui {

class CandidateModel;
class CandidateSelection;
class CandidatesView;
class ExclusionsView;
class ParallelCoordinates;
class ImportanceView;
class TradeOffView;
class TrajectoriesView;

class ResultsPanel : public QWidget {
    Q_OBJECT
public:
    explicit ResultsPanel(QWidget* parent = nullptr);

    /// Clears everything for a study about to run (nb batches, N_trials candidates).
    /// `priorSeconds`: the work time the project file records for a study being resumed, so
    /// that the elapsed time shown is the study's, not this session's.
    void beginStudy(const Problem& problem, const StudyOptions& options, double priorSeconds = 0.0);
    /// The study's work time so far: `priorSeconds` and this session's, paused time left out.
    double workSeconds() const;
    /// Shows a stored study (after it ran, or when a project is reopened), as loadStudy checked it.
    void showStudy(const StudyRecord& record, const ProjectStore* store);
    /// Shows no study, for `problem`.
    void clear(const Problem& problem);

    CandidateModel* model() const { return m_model; }
    CandidateSelection* selection() const { return m_selection; }
    QTableView* table() const;
    QChart* exclusionChart() const;
    /// Exclusions per batch by reason, stacked.
    QChart* reasonsChart() const;
    QChart* tradeOffChart() const;
    /// pi of every candidate on parallel axes; its brushes filter the table.
    ParallelCoordinates* parallelCoordinates() const { return m_parallel; }
    ImportanceView* importance() const { return m_importance; }
    /// The five trajectory charts: states, controls, violation, solver time, J_ol.
    const std::vector<QChart*>& trajectoryCharts() const;
    QTabWidget* tabs() const { return m_tabs; }
    /// Whether the study shown is finished (what it holds is certified; Export needs it).
    bool showsFinishedStudy() const;
    /// Selected candidate index (the current row), -1 if none.
    int selectedCandidate() const;
    /// Every selected candidate, the current one first: their closed loops are overlaid.
    QList<int> selectedCandidates() const;
    /// How many live closed loops were drawn (the live view's test hook).
    int liveShown() const;
    void selectCandidate(int index);
    /// Reloads the selected candidate's stored trajectories (after new ones were saved).
    void reloadTrajectories();
    /// Whether the "simulate this candidate" action may run (no study running).
    void setSimulationAllowed(bool allowed);
    QPushButton* simulateButton() const;
    TrajectoriesView* trajectories() const { return m_trajectories; }

public slots:
    void onProgress(const mpct::StudyProgress& p);
    /// The status line says Paused (not Running) while the job waits.
    void setPaused(bool paused);
    void onBatchFinished(int batch, int excluded);
    void onCandidates(const std::vector<mpct::Candidate>& c);
    /// A closed loop the running study just simulated: drawn when "Follow the run" is checked.
    void showLive(mpct::ClosedLoopTap::Snapshot sample);

signals:
    void candidateSelected(int index);
    /// The user asked for the closed loops of a candidate that has none stored.
    void simulateRequested(int index);

private:
    QLabel* m_status;
    QLabel* m_certificate; ///< what a finished study certifies, in the report's words
    QProgressBar* m_progress;
    QTabWidget* m_tabs;
    CandidateModel* m_model;
    CandidateSelection* m_selection;
    ExclusionsView* m_exclusions;
    CandidatesView* m_candidates;
    TradeOffView* m_tradeOff;
    TrajectoriesView* m_trajectories;
    ParallelCoordinates* m_parallel;
    ImportanceView* m_importance;
    Problem m_problem;
    StudyOptions m_options;
    QElapsedTimer m_clock;
    QElapsedTimer m_pauseClock; ///< the pause under way
    qint64 m_pausedMs = 0;      ///< the pauses that ended, this session
    double m_priorSeconds = 0.0;
    /// Where the remaining time is measured from: phase 2's fraction done and the work time at
    /// this session's first phase-2 report (a resumed study replays its stored part in an
    /// instant; its rate is this session's).
    std::optional<std::pair<double, double>> m_rateFrom;
    bool m_paused = false;
    std::optional<StudyProgress> m_lastProgress;
};

} // namespace mpct::gui
