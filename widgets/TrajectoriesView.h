#pragma once
/// \file TrajectoriesView.h
/// The Trajectories tab: the closed loops of the selected candidates on the chosen scenarios
/// (states with set-points, controls with saturations, violation with c_max, solver time with
/// its budget, J_ol), several overlaid; "Simulate this candidate" for one without stored loops;
/// while a study runs, a closed loop it has just simulated ("Follow the run").

#include "design/Evaluation.h"
#include "design/Study.h"
#include "problem/Problem.h"
#include "store/ProjectStore.h"
#include "store/StudyRecord.h"

#include <QList>
#include <QWidget>

#include <set>
#include <utility>
#include <vector>

class QChart;
class QLineSeries;
class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QPushButton;

namespace mpct::gui {

class CandidateSelection;

class TrajectoriesView : public QWidget {
    Q_OBJECT
public:
    TrajectoriesView(CandidateSelection* selection, QWidget* parent = nullptr);

    /// The five charts: states, controls, violation, solver time, J_ol.
    const std::vector<QChart*>& charts() const { return m_charts; }
    QPushButton* simulateButton() const { return m_simulate; }
    int liveShown() const { return m_liveShown; }
    /// What the charts show: which candidate (its setting) and scenario (x0, p, q), or why
    /// nothing.
    QLabel* caption() const { return m_caption; }

    /// The study whose closed loops are shown (`store` null: none stored, a study running).
    void setStudy(const StudyRecord& record, const ProjectStore* store);
    /// The running study's scenarios, once it has stored them: its live loops are then drawn
    /// with their set-points.
    void setScenarios(std::vector<std::vector<Scenario>> batches);
    /// Reloads the stored closed loops of the selected candidates.
    void reload();
    void setSimulationAllowed(bool allowed);
    /// A closed loop the running study just simulated, if "Follow the run" is checked: drawn at
    /// once when the tab is visible, else when it is shown next.
    void showLive(ClosedLoopTap::Snapshot sample);
    /// The live sample that arrived while the tab was hidden, drawn now that it is shown.
    void showPendingLive();
    /// Closed loops run past what the study stored ("Simulate for longer"), drawn over the
    /// stored ones of their scenario until another study or candidate is shown.
    void showLonger(std::vector<StoredTrajectory> loops);
    /// s: how long "Simulate for longer" runs.
    QDoubleSpinBox* longerHorizon() const { return m_longT; }
    QPushButton* longerButton() const { return m_longer; }
    /// The shown study's time unit ("s", "min", "h").
    QString timeUnit() const;

signals:
    /// The user asked for the closed loops of a candidate that has none stored.
    void simulateRequested(int index);
    /// The user asked for the closed loops of `candidates` on one scenario over `duration` s.
    void simulateLongerRequested(const QList<int>& candidates, int batch, int scenario, double duration);
    /// A stored closed loop could not be read (a damaged row): why.
    void unavailable(const QString& why);

private:
    bool currentHasClosedLoops() const;
    void updateSimulateButton();
    void draw();
    /// The series of every chart, filled loop by loop.
    struct Series {
        QList<QLineSeries*> states, controls, viol, solver, jol;
        int setpoints = 0; ///< set-point lines drawn (the states chart's title says so only then)
    };
    /// The closed loops of the selected scenarios, each selected candidate's (the longer one
    /// where "Simulate for longer" ran), and the candidates among them.
    std::vector<const StoredTrajectory*> selectedLoops(std::set<int>& candidates) const;
    /// One loop's states, set-points, settle mark, controls, violation, solve times and J_ol, each
    /// variable in its colour and the loop in line style `style` (styleSeries).
    void addLoop(const StoredTrajectory& st, const QString& tag, int style, Series& out) const;
    /// Its states, and the state the controller was given when it was measured with noise.
    void addStates(const ClosedLoopResult& r, const QString& tag, int style, Series& out) const;
    /// Its scenario's set-points, stepping where they step.
    void addSetpoints(const StoredTrajectory& st, const QString& tag, Series& out) const;
    /// The disturbances it met, its controls and its violation.
    void addControls(const ClosedLoopResult& r, const QString& tag, int style, Series& out) const;
    /// Where it settled, its solve times and its J_ol, each update every tau_u.
    void addSolver(const StoredTrajectory& st, const QString& tag, int style, Series& out) const;
    /// Bounds, set-points, c_max and the budgets of the loops `shown`.
    void addReferences(const std::vector<const StoredTrajectory*>& shown, double t1, Series& out) const;
    /// The caption for the closed loops drawn (`shown`).
    void describe(const std::vector<const StoredTrajectory*>& shown);

    CandidateSelection* m_selection;
    std::vector<QChart*> m_charts;
    QListWidget* m_scenarios;
    QPushButton* m_simulate;
    QCheckBox* m_follow;
    QDoubleSpinBox* m_longT;
    QPushButton* m_longer;
    std::vector<StoredTrajectory> m_longerLoops; ///< "Simulate for longer"'s, of the study shown
    QLabel* m_caption;
    bool m_simulationAllowed = true;
    std::vector<StoredTrajectory> m_loaded;  ///< of every selected candidate (or the live one)
    std::vector<std::pair<int, int>> m_keys; ///< (batch, scenario) of each scenario list row
    ClosedLoopTap::Snapshot m_pendingLive;   ///< arrived while the tab was hidden
    int m_liveShown = 0;
    /// The live loop's setting, and the candidate that has it (-1 while phase 1 tries a setting
    /// that is no candidate's yet).
    DesignVector m_livePi;
    int m_liveCandidate = -1;
    StudyRecord m_record; ///< the study shown (its scenarios give the set-points)
    const ProjectStore* m_store = nullptr;
};

} // namespace mpct::gui
