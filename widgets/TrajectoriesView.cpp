#include "TrajectoriesView.h"
#include "Shown.h"

#include "CandidateModel.h"
#include "CandidateSelection.h"
#include "Charts.h"

#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineSeries>
#include <QListWidget>
#include <QLocale>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <set>

namespace mpct::gui {

TrajectoriesView::TrajectoriesView(CandidateSelection* selection, QWidget* parent)
    : QWidget(parent), m_selection(selection)
{
    auto* grid = new QGridLayout();
    const QStringList titles{tr("States (dashed: set-points)"), tr("Controls (dashed: saturation)"),
                             tr("Constraint violation (dashed: c_max)"), tr("Solver time per update (dashed: budget)"),
                             tr("Open-loop cost J_ol(k)")};
    for (int i = 0; i < titles.size(); ++i) {
        m_charts.push_back(makeChart(titles[i]));
        grid->addWidget(viewOf(m_charts.back(), this), i / 3, i % 3);
    }
    m_scenarios = new QListWidget(this);
    m_scenarios->setObjectName("scenarioList");
    m_scenarios->setSelectionMode(QAbstractItemView::MultiSelection);
    m_scenarios->setMaximumWidth(200);
    m_simulate = new QPushButton(tr("Simulate this candidate"), this);
    m_simulate->setObjectName("simulateCandidate");
    m_simulate->setToolTip(
        tr("Runs the selected setting in closed loop on the scenarios of A0 and stores the trajectories"));
    m_simulate->setEnabled(false);
    connect(m_simulate, &QPushButton::clicked, this, [this] {
        if (m_selection->current() >= 0)
            emit simulateRequested(m_selection->current());
    });
    m_follow = new QCheckBox(tr("Follow the run"), this);
    m_follow->setObjectName("followRun");
    m_follow->setToolTip(tr("While a study runs, show a closed loop it has just simulated (4 times a second; "
                            "studies in worker processes, Ipopt with several jobs, show none)"));
    m_follow->setChecked(true);
    auto* tr2 = new QHBoxLayout(this);
    auto* sidePanel = new QWidget(this);
    sidePanel->setMaximumWidth(220); // the charts get the width
    auto* side = new QVBoxLayout(sidePanel);
    side->setContentsMargins(0, 0, 0, 0);
    auto* hint = new QLabel(tr("Scenarios (select several to overlay; Ctrl+click candidates in the table to "
                               "compare them)"));
    hint->setWordWrap(true);
    side->addWidget(hint);
    side->addWidget(m_scenarios);
    side->addWidget(m_follow);
    side->addWidget(m_simulate);
    tr2->addWidget(sidePanel);
    // A longer closed loop than the study stored: does it converge and stay?
    m_longT = new QDoubleSpinBox(this);
    m_longT->setObjectName("longerHorizon");
    m_longT->setRange(0.01, 1e5);
    m_longT->setDecimals(2);
    m_longT->setSuffix(tr(" s"));
    m_longT->setToolTip(tr("How long \"Simulate for longer\" runs the selected candidates' closed loops on the "
                           "chosen scenario (by default 10 T, or twice the problem's T_max in the long run)"));
    m_longer = new QPushButton(tr("Simulate for longer"), this);
    m_longer->setObjectName("simulateLonger");
    m_longer->setToolTip(tr("Runs the selected candidates on the chosen scenario for the time beside, as a job, "
                            "and draws those closed loops over the stored ones"));
    m_longer->setEnabled(false);
    connect(m_longer, &QPushButton::clicked, this, [this] {
        const auto items = m_scenarios->selectedItems();
        if (items.isEmpty() || m_selection->selected().isEmpty())
            return;
        const auto key = m_keys[static_cast<size_t>(m_scenarios->row(items.first()))];
        emit simulateLongerRequested(m_selection->selected(), key.first, key.second, m_longT->value());
    });
    side->addWidget(new QLabel(tr("Run for longer:")));
    side->addWidget(m_longT);
    side->addWidget(m_longer);
    m_caption = new QLabel(this);
    m_caption->setObjectName("trajectoriesCaption");
    m_caption->setWordWrap(true);
    m_caption->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* chartsColumn = new QVBoxLayout();
    chartsColumn->addWidget(m_caption);
    chartsColumn->addLayout(grid, 1);
    tr2->addLayout(chartsColumn, 1);
    connect(m_scenarios, &QListWidget::itemSelectionChanged, this, &TrajectoriesView::draw);
}

namespace {

QString numbers(const std::vector<double>& v)
{
    QStringList out;
    for (double d : v)
        out << QLocale().toString(d, 'g', 4);
    return "(" + out.join(", ") + ")";
}

/// The distinct budgets of the loops `shown`, each with the index of the first loop that has it
/// (whose line style its budget line takes when there are several).
std::vector<std::pair<double, int>> distinctBudgets(const std::vector<const StoredTrajectory*>& shown)
{
    std::vector<std::pair<double, int>> budgets;
    for (size_t i = 0; i < shown.size(); ++i) {
        const double b = shown[i]->result.budget;
        if (std::none_of(budgets.begin(), budgets.end(), [b](const auto& e) { return e.first == b; }))
            budgets.emplace_back(b, static_cast<int>(i));
    }
    return budgets;
}

} // namespace

void TrajectoriesView::describe(const std::vector<const StoredTrajectory*>& shown)
{
    if (shown.empty()) {
        const int now = m_selection->current();
        m_caption->setText(now < 0   ? tr("Select a candidate in the table, the trade-off chart or the parallel "
                                            "coordinates to see its closed loops.")
                           : m_store ? tr("Candidate %1 has no stored closed loops: Simulate this candidate runs "
                                          "them on the scenarios of A0.")
                                           .arg(now)
                                     : tr("Candidate %1: its closed loops are stored when the study ends.").arg(now));
        return;
    }
    std::set<int> candidates;
    std::set<std::pair<int, int>> scenarios;
    for (const StoredTrajectory* t : shown) {
        candidates.insert(t->candidate);
        scenarios.emplace(t->batch, t->scenario);
    }
    QStringList who;
    for (int idx : candidates) {
        const Candidate* c = m_selection->model()->candidate(idx);
        who << (idx < 0 ? (m_liveCandidate >= 0 ? tr("candidate %1 (%2), as the study runs it")
                                                      .arg(m_liveCandidate)
                                                      .arg(settingText(m_livePi))
                                                : tr("a setting phase 1 is trying (%1)").arg(settingText(m_livePi)))
                : c     ? tr("candidate %1 (%2)").arg(idx).arg(settingText(c->pi))
                        : tr("candidate %1").arg(idx));
    }
    QString where;
    if (scenarios.size() == 1) {
        const auto [b, sc] = *scenarios.begin();
        where = tr("batch %1, scenario %2").arg(b + 1).arg(sc + 1);
        const auto& batches = m_record.batches;
        if (b < static_cast<int>(batches.size()) && sc < static_cast<int>(batches[static_cast<size_t>(b)].size())) {
            const Scenario& s = batches[static_cast<size_t>(b)][static_cast<size_t>(sc)];
            where += tr(": x0 = %1").arg(numbers(s.x0));
            if (!s.p.empty())
                where += tr(", p = %1").arg(numbers(s.p));
            if (!s.q.empty())
                where += tr(", q = %1").arg(numbers(s.q));
        }
    } else {
        where = tr("%1 scenarios overlaid (tagged [n])").arg(scenarios.size());
    }
    QString styles;
    if (shown.size() > 1) { // the line style of each loop, in the order draw() gives them
        QStringList each;
        for (size_t i = 0; i < shown.size(); ++i)
            each << tr("%1 #%2 [%3]")
                        .arg(lineStyleName(static_cast<int>(i)))
                        .arg(shown[i]->candidate)
                        .arg(shown[i]->scenario + 1);
        styles = tr(". Lines: %1 (the legend names the first)").arg(each.join(", "));
        if (distinctBudgets(shown).size() > 1)
            styles += tr("; each red budget line has the style of its loop");
    }
    m_caption->setText(tr("%1 on %2").arg(who.join(QStringLiteral("; ")), where) + styles);
}

QString TrajectoriesView::timeUnit() const { return QString::fromLatin1(timeUnitSymbol(m_record.problem.timeUnit)); }

void TrajectoriesView::setStudy(const StudyRecord& record, const ProjectStore* store)
{
    m_record = record;
    m_store = store;
    m_loaded.clear();
    m_longerLoops.clear();
    m_pendingLive.reset();
    const SimOptions& sim = record.study.options.eval.sim;
    m_longT->setValue(sim.horizon == Horizon::LongRun ? 2 * record.problem.settleTMax() : 10 * sim.T);
    m_longT->setSuffix(QString::fromStdString(record.problem.unitSuffix()));
}

void TrajectoriesView::showLonger(std::vector<StoredTrajectory> loops)
{
    m_longerLoops = std::move(loops);
    draw();
}

void TrajectoriesView::showPendingLive()
{
    if (m_pendingLive && isVisible())
        showLive(m_pendingLive);
}

void TrajectoriesView::reload()
{
    const QList<int> selected = m_selection->selected();
    // The longer loops of candidates no longer selected go.
    std::erase_if(m_longerLoops, [&](const StoredTrajectory& t) { return !selected.contains(t.candidate); });
    m_loaded.clear();
    m_pendingLive.reset();
    for (int idx : selected) {
        try {
            if (m_store)
                for (StoredTrajectory& t : loadTrajectories(*m_store, m_record, idx))
                    m_loaded.push_back(std::move(t));
        } catch (const std::exception& e) {
            // A damaged row: said where it is, the rest of the study stays on screen.
            emit unavailable(tr("The closed loops of candidate %1 cannot be shown: %2")
                                 .arg(idx)
                                 .arg(QString::fromStdString(e.what())));
        }
    }
    // The scenarios: those of the first selected candidate that has closed loops stored (the
    // others are overlaid where they have the same scenario).
    m_keys.clear();
    for (const StoredTrajectory& t : m_loaded)
        if (t.candidate == m_loaded.front().candidate)
            m_keys.emplace_back(t.batch, t.scenario);
    m_scenarios->blockSignals(true);
    m_scenarios->clear();
    for (const auto& [b, sc] : m_keys)
        m_scenarios->addItem(tr("batch %1, scenario %2").arg(b + 1).arg(sc + 1));
    if (m_scenarios->count())
        m_scenarios->item(0)->setSelected(true);
    m_scenarios->blockSignals(false);
    updateSimulateButton();
    draw();
}

bool TrajectoriesView::currentHasClosedLoops() const
{
    const int idx = m_selection->current();
    return std::any_of(m_loaded.begin(), m_loaded.end(),
                       [idx](const StoredTrajectory& t) { return t.candidate == idx; });
}

void TrajectoriesView::updateSimulateButton()
{
    m_longer->setEnabled(m_simulationAllowed && m_store && !m_keys.empty() && m_selection->current() >= 0);
    m_simulate->setEnabled(m_simulationAllowed && m_store && m_selection->current() >= 0 && !currentHasClosedLoops());
}

void TrajectoriesView::setSimulationAllowed(bool allowed)
{
    m_simulationAllowed = allowed;
    updateSimulateButton();
}

void TrajectoriesView::setScenarios(std::vector<std::vector<Scenario>> batches)
{
    m_record.batches = std::move(batches);
}

void TrajectoriesView::showLive(ClosedLoopTap::Snapshot live)
{
    // By value: the pointer keeps the sample alive while the pending one is dropped below.
    if (!live || !m_follow->isChecked())
        return;
    if (!isVisible()) {
        m_pendingLive = std::move(live); // drawn when the Trajectories tab is shown, not behind the user's back
        return;
    }
    m_pendingLive.reset();
    ++m_liveShown;
    const ClosedLoopTap::Sample& sample = *live;
    m_loaded = {StoredTrajectory{-1, sample.request.batch, sample.scenario, sample.result}};
    m_keys = {{sample.request.batch, sample.scenario}};
    m_scenarios->blockSignals(true);
    m_scenarios->clear();
    // Which candidate it is: the first with this setting (identical settings share their loops);
    // none while phase 1's search tries a setting on the way to a candidate's.
    int candidate = -1;
    for (const Candidate& c : m_selection->model()->candidates())
        if (c.pi == sample.request.pi && c.solver == sample.request.solver) {
            candidate = c.index;
            break;
        }
    m_livePi = sample.request.pi;
    m_liveCandidate = candidate;
    m_scenarios->addItem(
        candidate >= 0 ? tr("live: candidate %1, batch %2, scenario %3")
                             .arg(candidate)
                             .arg(sample.request.batch + 1)
                             .arg(sample.scenario + 1)
                       : tr("live: batch %1, scenario %2").arg(sample.request.batch + 1).arg(sample.scenario + 1));
    m_scenarios->item(0)->setToolTip(settingText(sample.request.pi));
    m_scenarios->item(0)->setSelected(true);
    m_scenarios->blockSignals(false);
    draw();
}

std::vector<const StoredTrajectory*> TrajectoriesView::selectedLoops(std::set<int>& candidates) const
{
    std::vector<const StoredTrajectory*> shown;
    for (QListWidgetItem* item : m_scenarios->selectedItems()) {
        const auto key = m_keys[static_cast<size_t>(m_scenarios->row(item))];
        // A stored loop is the beginning of the longer one of its candidate and scenario, the same
        // bits: only the longer one is drawn.
        auto longerOf = [&](const StoredTrajectory& t) {
            return std::any_of(m_longerLoops.begin(), m_longerLoops.end(), [&](const StoredTrajectory& l) {
                return l.candidate == t.candidate && l.batch == t.batch && l.scenario == t.scenario;
            });
        };
        for (const StoredTrajectory& t : m_loaded)
            if (t.batch == key.first && t.scenario == key.second && !longerOf(t)) {
                shown.push_back(&t);
                candidates.insert(t.candidate);
            }
        for (const StoredTrajectory& t : m_longerLoops)
            if (t.batch == key.first && t.scenario == key.second) {
                shown.push_back(&t);
                candidates.insert(t.candidate);
            }
    }
    return shown;
}

void TrajectoriesView::addLoop(const StoredTrajectory& st, const QString& tag, int style, Series& out) const
{
    addStates(st.result, tag, style, out);
    addSetpoints(st, tag, out);
    addControls(st.result, tag, style, out);
    addSolver(st, tag, style, out);
}

void TrajectoriesView::addStates(const ClosedLoopResult& r, const QString& tag, int style, Series& out) const
{
    const Problem& prob = m_record.problem;
    for (int i = 0; i < prob.nx(); ++i) {
        auto* s = new QLineSeries();
        s->setName(QString::fromStdString(prob.x[static_cast<size_t>(i)]) + tag);
        for (size_t k = 0; k < r.t.size(); ++k)
            s->append(r.t[k], r.x[k][static_cast<size_t>(i)]);
        styleSeries(s, i, style);
        out.states << s;
    }
    // What the controller was given: the state measured with noise, faint in its state's colour.
    const size_t kappa = r.xMeasured.empty() || r.x.size() < 2 ? 1 : (r.x.size() - 1) / r.xMeasured.size();
    for (int i = 0; i < prob.nx() && !r.xMeasured.empty(); ++i) {
        auto* s = new QLineSeries();
        s->setName(QString::fromStdString(prob.x[static_cast<size_t>(i)]) + tr(" measured") + tag);
        for (size_t k = 0; k < r.xMeasured.size() && k * kappa < r.t.size(); ++k)
            s->append(r.t[k * kappa], r.xMeasured[k][static_cast<size_t>(i)]);
        QColor c = seriesColour(i);
        c.setAlphaF(0.35);
        QPen pen(c);
        pen.setWidthF(1.0);
        s->setPen(pen);
        out.states << s;
    }
}

void TrajectoriesView::addSetpoints(const StoredTrajectory& st, const QString& tag, Series& out) const
{
    const ClosedLoopResult& r = st.result;
    const Problem& prob = m_record.problem;
    const auto& scen = m_record.batches;
    if (st.batch < static_cast<int>(scen.size()) &&
        st.scenario < static_cast<int>(scen[static_cast<size_t>(st.batch)].size())) {
        const Scenario& sc = scen[static_cast<size_t>(st.batch)][static_cast<size_t>(st.scenario)];
        if (r.q.empty()) {
            for (const auto& [i, v] : prob.setpointValues(sc.p, sc.q)) {
                out.states << line(QString::fromStdString(prob.x[static_cast<size_t>(i)]) + "_ref" + tag, 0, r.t.back(),
                                   v, seriesColour(i)); // dashed, in its state's colour
                ++out.setpoints;
            }
        } else {
            // Set-points that step: each one's steps, dashed in its state's colour.
            const auto first = prob.setpointValues(sc.p, r.q.front());
            for (size_t n = 0; n < first.size(); ++n) {
                const int i = first[n].first;
                QLineSeries* l = line(QString::fromStdString(prob.x[static_cast<size_t>(i)]) + "_ref" + tag, 0,
                                      r.t.back(), first[n].second, seriesColour(i));
                l->clear();
                double last = NAN;
                for (size_t k = 0; k < r.q.size(); ++k) {
                    const double v = prob.setpointValues(sc.p, r.q[k])[n].second;
                    if (v != last && k > 0)
                        l->append(r.t[k], last);
                    if (v != last)
                        l->append(r.t[k], v);
                    last = v;
                }
                l->append(r.t.back(), last);
                out.states << l;
                ++out.setpoints;
            }
        }
    }
}

void TrajectoriesView::addControls(const ClosedLoopResult& r, const QString& tag, int style, Series& out) const
{
    const Problem& prob = m_record.problem;
    // The disturbances the plant met, dashed beside the controls.
    for (int j = 0; j < prob.nd() && !r.d.empty(); ++j) {
        auto* s = new QLineSeries();
        s->setName(QString::fromStdString(prob.d[static_cast<size_t>(j)]) + tr(" (disturbance)") + tag);
        for (size_t k = 0; k < r.d.size() && k < r.t.size(); ++k)
            s->append(r.t[k], r.d[k][static_cast<size_t>(j)]);
        styleSeries(s, prob.nu() + j, style);
        QPen pen = s->pen();
        pen.setStyle(Qt::DashLine);
        s->setPen(pen);
        out.controls << s;
    }
    for (int j = 0; j < prob.nu(); ++j) {
        auto* s = new QLineSeries();
        s->setName(QString::fromStdString(prob.u[static_cast<size_t>(j)]) + tag);
        for (size_t k = 0; k + 1 < r.t.size(); ++k) { // piecewise constant
            s->append(r.t[k], r.u[k][static_cast<size_t>(j)]);
            s->append(r.t[k + 1], r.u[k][static_cast<size_t>(j)]);
        }
        styleSeries(s, j, style);
        out.controls << s;
    }
    auto* v = new QLineSeries();
    v->setName(tr("violation") + tag);
    for (size_t k = 0; k < r.t.size(); ++k)
        v->append(r.t[k], r.violation[k]);
    styleSeries(v, 0, style);
    out.viol << v;
}

void TrajectoriesView::addSolver(const StoredTrajectory& st, const QString& tag, int style, Series& out) const
{
    const ClosedLoopResult& r = st.result;
    const Problem& prob = m_record.problem;
    const Candidate* owner = m_selection->model()->candidate(st.candidate);
    const double tauU = r.tauU > 0 ? r.tauU : owner ? owner->pi.tauU(prob.tau) : 0.0;
    if (r.tSettle >= 0) {
        // Where the long run found it settled (and stopped, unless simulated on).
        double lo = INFINITY, hi = -INFINITY;
        for (const auto& x : r.x)
            for (double xi : x)
                lo = std::min(lo, xi), hi = std::max(hi, xi);
        if (std::isfinite(lo) && std::isfinite(hi)) {
            auto* settled = new QLineSeries();
            settled->setName(tr("settled") + tag);
            settled->append(r.tSettle, lo);
            settled->append(r.tSettle, hi);
            styleSeries(settled, 0, style); // then its own pen
            QPen pen(Qt::darkGreen);
            pen.setStyle(Qt::DotLine);
            pen.setWidthF(1.5);
            settled->setPen(pen);
            out.states << settled;
        }
    }
    auto* ts = new QLineSeries();
    ts->setName(tr("t_solver [ms]") + tag);
    ts->setPointsVisible(true);
    auto* j = new QLineSeries();
    j->setName(tr("J_ol") + tag);
    j->setPointsVisible(true);
    for (size_t k = 0; k < r.tSolver.size(); ++k) {
        ts->append(k * tauU, 1e3 * r.tSolver[k]);
        j->append(k * tauU, r.Jol[k]);
    }
    styleSeries(ts, 0, style);
    styleSeries(j, 0, style);
    out.solver << ts;
    if (!r.tSolverMeasured.empty()) { // modelled times (a device profile): this machine's beside them
        ts->setName(tr("modelled") + tag);
        auto* measured = new QLineSeries();
        measured->setName(tr("measured") + tag);
        styleSeries(measured, 1, style);
        for (size_t k = 0; k < r.tSolverMeasured.size(); ++k)
            measured->append(k * tauU, 1e3 * r.tSolverMeasured[k]);
        out.solver << measured;
    }
    out.jol << j;
}

void TrajectoriesView::addReferences(const std::vector<const StoredTrajectory*>& shown, double t1, Series& out) const
{
    const Problem& prob = m_record.problem;
    // One dashed line per distinct bound (controls often share theirs): "u1 min", or "u min" when
    // several controls have it.
    std::vector<std::pair<double, QString>> bounds;
    auto addBound = [&](double v, const QString& control, const QString& side) {
        auto same = std::find_if(bounds.begin(), bounds.end(), [v](const auto& b) { return b.first == v; });
        if (same == bounds.end())
            bounds.emplace_back(v, control + " " + side);
        else
            same->second = "u " + side;
    };
    for (size_t j = 0; j < prob.uMin.size(); ++j) {
        const QString u = QString::fromStdString(prob.u[j]);
        addBound(prob.uMin[j], u, tr("min"));
        addBound(prob.uMax[j], u, tr("max"));
    }
    for (const auto& [v, name] : bounds)
        out.controls << line(name, 0, t1, v, Qt::red);
    out.viol << line(tr("c_max"), 0, t1, m_record.study.options.eval.sim.cMax, Qt::red);
    // One budget line per distinct budget: overlaid candidates may have different updating
    // periods. When they differ, each red line takes the line style of the first loop that has it.
    const auto budgets = distinctBudgets(shown);
    for (const auto& [budget, firstLoop] : budgets) {
        QLineSeries* l = line(tr("budget"), 0, t1, 1e3 * budget, Qt::red);
        if (budgets.size() > 1) {
            QPen pen = l->pen();
            pen.setStyle(lineStyle(firstLoop));
            l->setPen(pen);
        }
        out.solver << l;
    }
}

void TrajectoriesView::draw()
{
    std::set<int> candidates;
    std::vector<const StoredTrajectory*> shown = selectedLoops(candidates);
    shown.erase(
        std::remove_if(shown.begin(), shown.end(), [](const StoredTrajectory* t) { return t->result.t.empty(); }),
        shown.end()); // nothing to draw: not counted among the loops and their line styles
    const bool severalScenarios = m_scenarios->selectedItems().size() > 1;
    const QString unit = QString::fromLatin1(timeUnitSymbol(m_record.problem.timeUnit));
    Series series;
    double t1 = 0;
    int style = 0; // one line style per loop drawn
    for (const StoredTrajectory* stp : shown) {
        const ClosedLoopResult& r = stp->result;
        const bool longer =
            !m_longerLoops.empty() && stp >= m_longerLoops.data() && stp < m_longerLoops.data() + m_longerLoops.size();
        const QString tag =
            (candidates.size() > 1 ? QString(" #%1").arg(stp->candidate) : QString()) +
            (severalScenarios ? QString(" [%1]").arg(stp->scenario + 1) : QString()) +
            (longer ? tr(" (to %1 %2)").arg(QLocale().toString(r.t.back(), 'g', 3)).arg(unit) : QString());
        t1 = std::max(t1, r.t.back());
        addLoop(*stp, tag, style++, series);
    }
    // Reference lines once per chart (the same for every scenario of a setting).
    if (!shown.empty())
        addReferences(shown, t1, series);
    describe(shown);
    // The document's time unit on every time axis; solve times are milliseconds of computation.
    const QString t = tr("t [%1]").arg(unit);
    m_charts[0]->setTitle(series.setpoints > 0 ? tr("States (dashed: set-points)") : tr("States"));
    fill(m_charts[0], series.states, t, tr("x"));
    fill(m_charts[1], series.controls, t, tr("u"));
    fill(m_charts[2], series.viol, t, tr("max_i max(0, c_i)"));
    fill(m_charts[3], series.solver, t, tr("ms of computation"));
    fill(m_charts[4], series.jol, t, tr("J_ol"));
}

} // namespace mpct::gui
