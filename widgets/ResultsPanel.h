#pragma once
/// \file ResultsPanel.h
/// Results as they arrive and after the fact: progress, the excluded-vs-batch chart, the
/// sortable candidate table (filter by status), the trade-off scatter of cost against the
/// worst real-time margin (click selects), and the closed-loop trajectories of the selected
/// candidate on chosen scenarios (several can be overlaid).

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
class ParallelCoordinates;

class ResultsPanel : public QWidget {
    Q_OBJECT
public:
    explicit ResultsPanel(QWidget* parent = nullptr);

    /// Clears everything for a study about to run (nb batches, N_trials candidates).
    void beginStudy(const Problem& problem, const StudyOptions& options);
    /// Shows a stored study (after it ran, or when a project is reopened), as loadStudy checked it.
    void showStudy(const StudyRecord& record, const ProjectStore* store);
    /// Shows no study, for `problem`.
    void clear(const Problem& problem);

    CandidateModel* model() const { return m_model; }
    QTableView* table() const { return m_table; }
    QChart* exclusionChart() const { return m_exclusion; }
    /// Exclusions per batch by reason, stacked.
    QChart* reasonsChart() const { return m_reasons; }
    QChart* tradeOffChart() const { return m_tradeOff; }
    /// pi of every candidate on parallel axes; its brushes filter the table.
    ParallelCoordinates* parallelCoordinates() const { return m_parallel; }
    /// The five trajectory charts: states, controls, violation, solver time, J_ol.
    const std::vector<QChart*>& trajectoryCharts() const { return m_traj; }
    QProgressBar* progressBar() const { return m_progress; }
    QTabWidget* tabs() const { return m_tabs; }
    /// Selected candidate index (the current row), -1 if none.
    int selectedCandidate() const;
    /// Every selected candidate, the current one first: their closed loops are overlaid.
    QList<int> selectedCandidates() const;
    /// How many live closed loops were drawn (the live view's test hook).
    int liveShown() const { return m_liveShown; }
    void selectCandidate(int index);
    /// Reloads the selected candidate's stored trajectories (after new ones were saved).
    void reloadTrajectories();
    /// Whether the "simulate this candidate" action may run (no study running).
    void setSimulationAllowed(bool allowed);
    QPushButton* simulateButton() const { return m_simulate; }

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
    void drawTrajectories();
    bool currentHasClosedLoops() const;
    void updateSimulateButton();
    void drawTradeOff();
    void drawReasons();

    QLabel* m_status;
    QLabel* m_certificate; ///< what a finished study certifies, in the report's words
    QProgressBar* m_progress;
    QTabWidget* m_tabs;
    QChart* m_exclusion;
    QChart* m_reasons;
    CandidateModel* m_model;
    QSortFilterProxyModel* m_proxy;
    QTableView* m_table;
    QComboBox* m_filter;
    QChart* m_tradeOff;
    ParallelCoordinates* m_parallel;
    QScatterSeries* m_points = nullptr;
    QLineSeries* m_front = nullptr; ///< the certified front (design/Study.h certifiedFront)
    QListWidget* m_scenarios;
    QPushButton* m_simulate;
    bool m_simulationAllowed = true;
    std::vector<QChart*> m_traj;
    std::vector<StoredTrajectory> m_loaded;  ///< of every selected candidate (or the live one)
    std::vector<std::pair<int, int>> m_keys; ///< (batch, scenario) of each scenario list row
    QCheckBox* m_follow;
    QWidget* m_trajPage = nullptr;
    ClosedLoopTap::Snapshot m_pendingLive; ///< arrived while the Trajectories tab was hidden
    int m_liveShown = 0;
    Problem m_problem;
    StudyOptions m_options;
    StudyRecord m_record; ///< the study shown, as loaded (its scenarios give the set-points)
    const ProjectStore* m_store = nullptr;
    long m_studyId = 0;
    QElapsedTimer m_clock;
    bool m_paused = false;
    std::optional<StudyProgress> m_lastProgress;
    std::vector<int> m_excluded;
};

} // namespace mpct::gui
