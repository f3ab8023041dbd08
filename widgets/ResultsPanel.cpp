#include "ResultsPanel.h"

#include "CandidateModel.h"
#include "ConditionStyle.h"

#include "ParallelCoordinates.h"
#include "design/Certificate.h"

#include <QBarCategoryAxis>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QScatterSeries>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QStackedBarSeries>
#include <QTabWidget>
#include <QTableView>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <set>

namespace mpct::gui {

namespace {

QChart* makeChart(const QString& title)
{
    auto* c = new QChart();
    c->setTitle(title);
    c->legend()->setAlignment(Qt::AlignRight);
    return c;
}

QChartView* viewOf(QChart* c, QWidget* parent)
{
    auto* v = new QChartView(c, parent);
    v->setRenderHint(QPainter::Antialiasing);
    v->setMinimumSize(260, 180);
    return v;
}

/// Replaces the series of `chart` by `series`, on fresh axes fitted to the data.
void fill(QChart* chart, const QList<QLineSeries*>& series, const QString& xTitle, const QString& yTitle)
{
    chart->removeAllSeries();
    for (auto* a : chart->axes()) {
        chart->removeAxis(a);
        delete a; // removeAxis hands the axis back to us
    }
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (auto* s : series)
        for (const QPointF& p : s->points()) {
            if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
                continue;
            x0 = std::min(x0, p.x());
            x1 = std::max(x1, p.x());
            y0 = std::min(y0, p.y());
            y1 = std::max(y1, p.y());
        }
    if (x0 > x1) {
        x0 = 0;
        x1 = 1;
        y0 = 0;
        y1 = 1;
    }
    if (y1 - y0 < 1e-12) {
        y0 -= 0.5;
        y1 += 0.5;
    }
    const double pad = 0.05 * (y1 - y0);
    auto* ax = new QValueAxis();
    ax->setRange(x0, x1 > x0 ? x1 : x0 + 1);
    ax->setTitleText(xTitle);
    auto* ay = new QValueAxis();
    ay->setRange(y0 - pad, y1 + pad);
    ay->setTitleText(yTitle);
    chart->addAxis(ax, Qt::AlignBottom);
    chart->addAxis(ay, Qt::AlignLeft);
    for (auto* s : series) {
        chart->addSeries(s);
        s->attachAxis(ax);
        s->attachAxis(ay);
    }
}

QLineSeries* line(const QString& name, double t0, double t1, double v, const QColor& color)
{
    auto* s = new QLineSeries();
    s->setName(name);
    s->append(t0, v);
    s->append(t1, v);
    QPen pen(color);
    pen.setStyle(Qt::DashLine);
    pen.setWidthF(1.5);
    s->setPen(pen);
    return s;
}

/// The table's rows: the status filter (a fixed string on the status column) and the brushes
/// of the parallel-coordinates chart.
class CandidateFilter final : public QSortFilterProxyModel {
public:
    CandidateFilter(const CandidateModel* model, const ParallelCoordinates* brushes, QObject* parent)
        : QSortFilterProxyModel(parent), m_model(model), m_brushes(brushes)
    {
    }
    void brushesChanged() { invalidateFilter(); }

protected:
    bool filterAcceptsRow(int row, const QModelIndex& parent) const override
    {
        return QSortFilterProxyModel::filterAcceptsRow(row, parent) &&
               m_brushes->accepts(m_model->candidates()[static_cast<size_t>(row)]);
    }

private:
    const CandidateModel* m_model;
    const ParallelCoordinates* m_brushes;
};

} // namespace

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

    m_tabs = new QTabWidget(this);
    m_exclusion = makeChart(tr("Excluded configurations vs batch"));
    m_exclusion->legend()->hide();
    m_reasons = makeChart(tr("Why, per batch"));
    m_reasons->legend()->setAlignment(Qt::AlignRight);
    auto* exclusions = new QSplitter(Qt::Vertical, this);
    exclusions->addWidget(viewOf(m_exclusion, this));
    exclusions->addWidget(viewOf(m_reasons, this));
    exclusions->setStretchFactor(0, 1);
    exclusions->setStretchFactor(1, 1);
    m_tabs->addTab(exclusions, tr("Exclusions"));

    m_model = new CandidateModel(this);
    m_parallel = new ParallelCoordinates(this);
    auto* filter = new CandidateFilter(m_model, m_parallel, this);
    connect(m_parallel, &ParallelCoordinates::brushChanged, this, [filter] { filter->brushesChanged(); });
    m_proxy = filter;
    m_proxy->setSourceModel(m_model);
    m_proxy->setSortRole(Qt::UserRole);
    m_proxy->setFilterKeyColumn(CandidateModel::Status);
    m_table = new QTableView(this);
    m_table->setObjectName("candidateTable");
    m_table->setModel(m_proxy);
    m_table->setSortingEnabled(true);
    m_table->sortByColumn(CandidateModel::Cost, Qt::AscendingOrder);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    // Several rows: their closed loops are overlaid on the Trajectories tab (Ctrl+click).
    m_table->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->hide();
    m_filter = new QComboBox(this);
    m_filter->setObjectName("statusFilter");
    m_filter->addItem(tr("all candidates"), QString());
    m_filter->addItem(tr("admissible"), tr("admissible"));
    m_filter->addItem(tr("excluded"), tr("excluded"));
    connect(m_filter, qOverload<int>(&QComboBox::currentIndexChanged), this,
            [this] { m_proxy->setFilterFixedString(m_filter->currentData().toString()); });
    auto* tablePage = new QWidget(this);
    auto* tl = new QVBoxLayout(tablePage);
    auto* fl = new QHBoxLayout();
    fl->addWidget(new QLabel(tr("Show")));
    fl->addWidget(m_filter);
    fl->addStretch();
    tl->addLayout(fl);
    tl->addWidget(m_table);
    m_tabs->addTab(tablePage, tr("Candidates"));

    m_tradeOff = makeChart(tr("Cost vs computational load (admissible settings; click to select, then Export)"));
    m_tabs->addTab(viewOf(m_tradeOff, this), tr("Trade-off"));

    auto* trajPage = new QWidget(this);
    auto* grid = new QGridLayout();
    const QStringList titles{tr("States (dashed: set-points)"), tr("Controls (dashed: saturation)"),
                             tr("Constraint violation (dashed: c_max)"), tr("Solver time per update (dashed: budget)"),
                             tr("Open-loop cost J_ol(k)")};
    for (int i = 0; i < titles.size(); ++i) {
        m_traj.push_back(makeChart(titles[i]));
        grid->addWidget(viewOf(m_traj.back(), trajPage), i / 3, i % 3);
    }
    m_scenarios = new QListWidget(trajPage);
    m_scenarios->setObjectName("scenarioList");
    m_scenarios->setSelectionMode(QAbstractItemView::MultiSelection);
    m_scenarios->setMaximumWidth(200);
    m_simulate = new QPushButton(tr("Simulate this candidate"), trajPage);
    m_simulate->setObjectName("simulateCandidate");
    m_simulate->setToolTip(
        tr("Runs the selected setting in closed loop on the scenarios of A0 and stores the trajectories"));
    m_simulate->setEnabled(false);
    connect(m_simulate, &QPushButton::clicked, this, [this] {
        if (selectedCandidate() >= 0)
            emit simulateRequested(selectedCandidate());
    });
    m_follow = new QCheckBox(tr("Follow the run"), trajPage);
    m_follow->setObjectName("followRun");
    m_follow->setToolTip(tr("While a study runs, show a closed loop it has just simulated (4 times a second; "
                            "studies in worker processes, Ipopt with several jobs, show none)"));
    m_follow->setChecked(true);
    auto* tr2 = new QHBoxLayout(trajPage);
    auto* sidePanel = new QWidget(trajPage);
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
    tr2->addLayout(grid, 1);
    m_tabs->addTab(trajPage, tr("Trajectories"));
    m_trajPage = trajPage;
    connect(m_tabs, &QTabWidget::currentChanged, this, [this] {
        if (m_pendingLive && m_trajPage->isVisible())
            showLive(m_pendingLive);
    });
    m_tabs->addTab(m_parallel, tr("Parallel coordinates"));
    connect(m_scenarios, &QListWidget::itemSelectionChanged, this, &ResultsPanel::drawTrajectories);

    connect(m_table->selectionModel(), &QItemSelectionModel::selectionChanged, this, [this] {
        reloadTrajectories();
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

int ResultsPanel::selectedCandidate() const
{
    const auto all = selectedCandidates();
    return all.isEmpty() ? -1 : all.first();
}

QList<int> ResultsPanel::selectedCandidates() const
{
    // The current row first (the one Export and Simulate act on), then the others in table order.
    QList<int> out;
    const QModelIndex current = m_table->selectionModel()->currentIndex();
    auto indexOf = [this](const QModelIndex& proxyIndex) {
        return m_model->candidates()[static_cast<size_t>(m_proxy->mapToSource(proxyIndex).row())].index;
    };
    const auto rows = m_table->selectionModel()->selectedRows();
    for (const QModelIndex& r : rows)
        if (current.isValid() && r.row() == current.row())
            out.push_back(indexOf(r));
    for (const QModelIndex& r : rows)
        if (!current.isValid() || r.row() != current.row())
            out.push_back(indexOf(r));
    return out;
}

void ResultsPanel::selectCandidate(int index)
{
    const int r = m_model->rowOf(index);
    if (r < 0)
        return;
    const QModelIndex p = m_proxy->mapFromSource(m_model->index(r, 0));
    m_table->selectionModel()->setCurrentIndex(p, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    m_table->scrollTo(p);
}

void ResultsPanel::reloadTrajectories()
{
    const QList<int> selected = selectedCandidates();
    m_loaded.clear();
    m_pendingLive.reset();
    for (int idx : selected) {
        try {
            if (m_store)
                for (StoredTrajectory& t : loadTrajectories(*m_store, m_record, idx))
                    m_loaded.push_back(std::move(t));
        } catch (const std::exception& e) {
            // A damaged row: said where it is, the rest of the study stays on screen.
            m_status->setText(tr("The closed loops of candidate %1 cannot be shown: %2")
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
    drawTrajectories();
}

bool ResultsPanel::currentHasClosedLoops() const
{
    const int idx = selectedCandidate();
    return std::any_of(m_loaded.begin(), m_loaded.end(),
                       [idx](const StoredTrajectory& t) { return t.candidate == idx; });
}

void ResultsPanel::updateSimulateButton()
{
    m_simulate->setEnabled(m_simulationAllowed && m_store && selectedCandidate() >= 0 && !currentHasClosedLoops());
}

void ResultsPanel::setSimulationAllowed(bool allowed)
{
    m_simulationAllowed = allowed;
    updateSimulateButton();
}

void ResultsPanel::showLive(ClosedLoopTap::Snapshot live)
{
    // By value: the pointer keeps the sample alive while the pending one is dropped below.
    if (!live || !m_follow->isChecked())
        return;
    if (!m_trajPage->isVisible()) {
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
    m_scenarios->addItem(tr("live: batch %1, scenario %2").arg(sample.request.batch + 1).arg(sample.scenario + 1));
    m_scenarios->item(0)->setToolTip(QString::fromStdString(sample.request.pi.str()));
    m_scenarios->item(0)->setSelected(true);
    m_scenarios->blockSignals(false);
    drawTrajectories();
}

void ResultsPanel::beginStudy(const Problem& problem, const StudyOptions& options)
{
    m_problem = problem;
    m_options = options;
    m_store = nullptr;
    m_excluded.clear();
    m_loaded.clear();
    m_model->setCandidates({}, problem.tau);
    m_parallel->clearBrushes();
    m_parallel->setCandidates({}, options.bounds);
    m_progress->setRange(0, options.nBatches);
    m_progress->setValue(0);
    m_clock.start();
    m_paused = false;
    m_lastProgress.reset();
    m_status->setText(tr("Running: phase 1 (dichotomy on A0)..."));
    onBatchFinished(-1, 0);
    m_tabs->setCurrentIndex(0);
}

void ResultsPanel::clear(const Problem& problem)
{
    StudyRecord none;
    none.problem = problem;
    showStudy(none, nullptr);
}

void ResultsPanel::showStudy(const StudyRecord& record, const ProjectStore* store)
{
    m_record = record;
    const Problem& problem = record.problem;
    const StudyOptions& options = record.study.options;
    const std::vector<Candidate>& candidates = record.candidates;
    const std::vector<int>& excluded = record.excludedAfterBatch;
    const long studyId = record.study.id;
    m_problem = problem;
    m_options = options;
    m_store = store;
    m_studyId = studyId;
    m_excluded = excluded;
    m_model->setCandidates(candidates, problem.tau);
    m_parallel->setCandidates(candidates, options.bounds);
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
    // Core diagnostics and statements stay in English (README, "Languages").
    const std::string certificate = record.study.status == StudyStatus::Finished
                                        ? certificateStatement(problem, options, candidates)
                                        : std::string();
    m_certificate->setText(tr("Certificate: %1").arg(QString::fromStdString(certificate)));
    m_certificate->setVisible(!certificate.empty());
    onBatchFinished(-1, 0);
    drawTradeOff();
    drawReasons();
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
}

void ResultsPanel::onProgress(const StudyProgress& p)
{
    m_lastProgress = p;
    const double el = m_clock.isValid() ? m_clock.elapsed() / 1000.0 : 0.0;
    const double done = p.phase == 1 ? 0.0 : p.phase2Done;
    QString remaining;
    if (done > 0.05 && !m_paused)
        remaining = tr(", about %1 s left").arg(el * (1 - done) / done, 0, 'f', 0);
    const QString state = m_paused ? tr("Paused") : tr("Running");
    m_status->setText(tr("%1: phase %2, batch %3/%4, %5 evaluations, %6 excluded, %7 s elapsed%8")
                          .arg(state)
                          .arg(p.phase)
                          .arg(p.batch + 1)
                          .arg(m_options.nBatches)
                          .arg(p.evaluationsDone)
                          .arg(p.excluded)
                          .arg(el, 0, 'f', 1)
                          .arg(remaining));
}

void ResultsPanel::setPaused(bool paused)
{
    m_paused = paused;
    if (m_lastProgress)
        onProgress(*m_lastProgress);
    else
        m_status->setText(paused ? tr("Paused: phase 1 (dichotomy on A0)")
                                 : tr("Running: phase 1 (dichotomy on A0)..."));
}

void ResultsPanel::onBatchFinished(int batch, int excluded)
{
    if (batch >= 0) {
        if (static_cast<int>(m_excluded.size()) <= batch)
            m_excluded.resize(static_cast<size_t>(batch + 1), excluded);
        m_excluded[static_cast<size_t>(batch)] = excluded;
        m_progress->setValue(batch + 1);
    }
    auto* s = new QLineSeries();
    s->setPointsVisible(true);
    for (size_t b = 0; b < m_excluded.size(); ++b)
        s->append(static_cast<double>(b + 1), m_excluded[b]);
    fill(m_exclusion, {s}, tr("batch"), tr("excluded configurations"));
    if (auto* ay = qobject_cast<QValueAxis*>(m_exclusion->axes(Qt::Vertical).value(0))) {
        // Up to every candidate, on round ticks (0, 5, 10, 15, 20; not 0, 4.75, 9.5, ...).
        ay->setRange(0, std::max({1, m_options.nTrials, static_cast<int>(m_model->candidates().size())}));
        ay->applyNiceNumbers();
    }
    if (auto* ax = qobject_cast<QValueAxis*>(m_exclusion->axes(Qt::Horizontal).value(0))) {
        // Batches are integers: ticks at 1, 5, 10, ... (or at every batch for short studies).
        ax->setRange(1, std::max(2, m_options.nBatches));
        ax->setLabelFormat("%d");
        ax->setTickType(QValueAxis::TicksDynamic);
        ax->setTickAnchor(0);
        ax->setTickInterval(m_options.nBatches <= 12 ? 1 : 5);
    }
    if (auto* ay = qobject_cast<QValueAxis*>(m_exclusion->axes(Qt::Vertical).value(0)))
        ay->setLabelFormat("%d");
}

void ResultsPanel::onCandidates(const std::vector<Candidate>& c)
{
    m_model->setCandidates(c, m_problem.tau);
    m_parallel->setCandidates(c, m_options.bounds);
    drawTradeOff();
    drawReasons();
}

void ResultsPanel::drawReasons()
{
    // Exclusions per batch by the condition that failed, stacked: the curve beside says how many,
    // this says why (phase 1's share is batch 1).
    const int nb = std::max(1, m_options.nBatches);
    constexpr size_t nr = std::size(kFailedConditions);
    std::vector<std::vector<int>> counts(nr, std::vector<int>(static_cast<size_t>(nb)));
    for (const Candidate& c : m_model->candidates()) {
        if (c.status != Candidate::Status::Excluded || c.exclusion.batch < 0 || c.exclusion.batch >= nb)
            continue;
        const auto r = std::find(std::begin(kFailedConditions), std::end(kFailedConditions), c.exclusion.condition);
        if (r != std::end(kFailedConditions))
            ++counts[static_cast<size_t>(r - std::begin(kFailedConditions))][static_cast<size_t>(c.exclusion.batch)];
    }
    m_reasons->removeAllSeries();
    for (auto* a : m_reasons->axes()) {
        m_reasons->removeAxis(a);
        delete a;
    }
    auto* series = new QStackedBarSeries();
    for (size_t r = 0; r < nr; ++r) {
        auto* set = new QBarSet(conditionName(kFailedConditions[r]));
        set->setColor(conditionColour(kFailedConditions[r]));
        set->setBorderColor(conditionColour(kFailedConditions[r]));
        for (int b = 0; b < nb; ++b)
            *set << counts[static_cast<size_t>(r)][static_cast<size_t>(b)];
        series->append(set);
    }
    m_reasons->addSeries(series);
    auto* ax = new QBarCategoryAxis();
    QStringList batches;
    for (int b = 1; b <= nb; ++b)
        batches << QString::number(b); // categories must differ: every batch is labelled
    ax->append(batches);
    ax->setTitleText(tr("batch"));
    auto* ay = new QValueAxis();
    ay->setLabelFormat("%d");
    ay->setTitleText(tr("excluded in the batch"));
    m_reasons->addAxis(ax, Qt::AlignBottom);
    m_reasons->addAxis(ay, Qt::AlignLeft);
    series->attachAxis(ax);
    series->attachAxis(ay);
    // The stacked height of the fullest batch; with no exclusion yet the axis still has a range
    // (Qt's own would be [nan, nan]).
    int most = 0;
    for (int b = 0; b < nb; ++b) {
        int stacked = 0;
        for (size_t r = 0; r < nr; ++r)
            stacked += counts[r][static_cast<size_t>(b)];
        most = std::max(most, stacked);
    }
    ay->setRange(0, std::max(1, most));
    if (most > 0)
        ay->applyNiceNumbers();
}

void ResultsPanel::drawTradeOff()
{
    m_tradeOff->removeAllSeries();
    for (auto* a : m_tradeOff->axes()) {
        m_tradeOff->removeAxis(a);
        delete a; // removeAxis hands the axis back to us
    }
    // Every admissible setting as a point (load = worst solve time / budget, C_RT + 1), and the
    // certified front through the ones no other beats in both cost and load.
    m_points = new QScatterSeries();
    m_points->setName(tr("admissible"));
    m_points->setMarkerSize(10);
    m_front = new QLineSeries();
    m_front->setName(tr("certified front"));
    m_front->setPointsVisible(true);
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    QList<int> indices;
    for (const auto& c : m_model->candidates())
        if (c.status == Candidate::Status::Admissible) {
            m_points->append(c.load(), c.meanCost());
            indices.push_back(c.index);
            x0 = std::min(x0, c.load());
            x1 = std::max(x1, c.load());
            y0 = std::min(y0, c.meanCost());
            y1 = std::max(y1, c.meanCost());
        }
    QList<int> frontIndices;
    for (const Candidate* c : certifiedFront(m_model->candidates())) {
        m_front->append(c->load(), c->meanCost());
        frontIndices.push_back(c->index);
    }
    auto* ax = new QValueAxis();
    auto* ay = new QValueAxis();
    ax->setTitleText(tr("load: worst solve time / budget (1 = the whole budget)"));
    ay->setTitleText(tr("cost"));
    if (indices.isEmpty()) {
        x0 = 0;
        x1 = 1;
        y0 = 0;
        y1 = 1;
    }
    const double px = std::max(1e-6, 0.1 * (x1 - x0)) + 1e-3 * std::fabs(x1),
                 py = std::max(1e-9, 0.1 * (y1 - y0)) + 1e-6 * std::fabs(y1);
    ax->setRange(std::max(0.0, x0 - px), x1 + px);
    ay->setRange(y0 - py, y1 + py);
    m_tradeOff->addAxis(ax, Qt::AlignBottom);
    m_tradeOff->addAxis(ay, Qt::AlignLeft);
    m_tradeOff->addSeries(m_points);
    m_tradeOff->addSeries(m_front);
    for (QXYSeries* s : {static_cast<QXYSeries*>(m_points), static_cast<QXYSeries*>(m_front)}) {
        s->attachAxis(ax);
        s->attachAxis(ay);
    }
    m_tradeOff->legend()->setVisible(frontIndices.size() > 1);
    // The clicked point: the nearest of the series, in axis-normalised distance.
    auto pick = [this, ax, ay](QXYSeries* series, const QList<int>& idx) {
        return [this, series, idx, ax, ay](const QPointF& p) {
            const auto pts = series->points();
            const double sx = std::max(1e-300, ax->max() - ax->min()), sy = std::max(1e-300, ay->max() - ay->min());
            int best = -1;
            double d = 1e300;
            for (int i = 0; i < pts.size(); ++i) {
                const double dd = std::hypot((pts[i].x() - p.x()) / sx, (pts[i].y() - p.y()) / sy);
                if (dd < d) {
                    d = dd;
                    best = i;
                }
            }
            if (best >= 0)
                selectCandidate(idx[best]);
        };
    };
    connect(m_points, &QScatterSeries::clicked, this, pick(m_points, indices));
    connect(m_front, &QLineSeries::clicked, this, pick(m_front, frontIndices));
}

void ResultsPanel::drawTrajectories()
{
    QList<QLineSeries*> states, controls, viol, solver, jol;
    const auto& scen = m_record.batches;
    double t1 = 0;
    const auto sel = m_scenarios->selectedItems();
    // Each selected scenario, with the closed loop of every selected candidate that has it.
    std::vector<const StoredTrajectory*> shown;
    std::set<int> candidates;
    for (QListWidgetItem* item : sel) {
        const auto key = m_keys[static_cast<size_t>(m_scenarios->row(item))];
        for (const StoredTrajectory& t : m_loaded)
            if (t.batch == key.first && t.scenario == key.second) {
                shown.push_back(&t);
                candidates.insert(t.candidate);
            }
    }
    for (const StoredTrajectory* stp : shown) {
        const StoredTrajectory& st = *stp;
        const ClosedLoopResult& r = st.result;
        const QString tag = (candidates.size() > 1 ? QString(" #%1").arg(st.candidate) : QString()) +
                            (sel.size() > 1 ? QString(" [%1]").arg(st.scenario + 1) : QString());
        if (r.t.empty())
            continue;
        t1 = std::max(t1, r.t.back());
        for (int i = 0; i < m_problem.nx(); ++i) {
            auto* s = new QLineSeries();
            s->setName(QString::fromStdString(m_problem.x[static_cast<size_t>(i)]) + tag);
            for (size_t k = 0; k < r.t.size(); ++k)
                s->append(r.t[k], r.x[k][static_cast<size_t>(i)]);
            states << s;
        }
        if (st.batch < static_cast<int>(scen.size()) &&
            st.scenario < static_cast<int>(scen[static_cast<size_t>(st.batch)].size())) {
            const Scenario& sc = scen[static_cast<size_t>(st.batch)][static_cast<size_t>(st.scenario)];
            for (const auto& [i, v] : m_problem.setpointValues(sc.p, sc.q))
                states << line(QString::fromStdString(m_problem.x[static_cast<size_t>(i)]) + "_ref" + tag, 0,
                               r.t.back(), v, Qt::darkGray);
        }
        for (int j = 0; j < m_problem.nu(); ++j) {
            auto* s = new QLineSeries();
            s->setName(QString::fromStdString(m_problem.u[static_cast<size_t>(j)]) + tag);
            for (size_t k = 0; k + 1 < r.t.size(); ++k) { // piecewise constant
                s->append(r.t[k], r.u[k][static_cast<size_t>(j)]);
                s->append(r.t[k + 1], r.u[k][static_cast<size_t>(j)]);
            }
            controls << s;
        }
        auto* v = new QLineSeries();
        v->setName(tr("violation") + tag);
        for (size_t k = 0; k < r.t.size(); ++k)
            v->append(r.t[k], r.violation[k]);
        viol << v;
        const Candidate* owner = m_model->candidate(st.candidate);
        const double tauU = owner ? owner->pi.tauU(m_problem.tau) : r.m > 0 ? r.t.back() / r.m : 0.0;
        if (r.tSettle >= 0) {
            // Where the long run found it settled (and stopped, unless simulated on).
            double lo = INFINITY, hi = -INFINITY;
            for (const auto& x : r.x)
                for (double v : x)
                    lo = std::min(lo, v), hi = std::max(hi, v);
            if (std::isfinite(lo) && std::isfinite(hi)) {
                auto* settled = new QLineSeries();
                settled->setName(tr("settled") + tag);
                settled->append(r.tSettle, lo);
                settled->append(r.tSettle, hi);
                QPen pen(Qt::darkGreen);
                pen.setStyle(Qt::DotLine);
                pen.setWidthF(1.5);
                settled->setPen(pen);
                states << settled;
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
        solver << ts;
        if (!r.tSolverMeasured.empty()) { // modelled times (a device profile): this machine's beside them
            ts->setName(tr("modelled") + tag);
            auto* measured = new QLineSeries();
            measured->setName(tr("measured") + tag);
            QPen pen = measured->pen();
            pen.setStyle(Qt::DotLine);
            measured->setPen(pen);
            for (size_t k = 0; k < r.tSolverMeasured.size(); ++k)
                measured->append(k * tauU, 1e3 * r.tSolverMeasured[k]);
            solver << measured;
        }
        jol << j;
    }
    // Reference lines once per chart (the same for every scenario of a setting).
    if (!shown.empty()) {
        const StoredTrajectory& first = *shown.front();
        // One dashed line per distinct bound (controls often share theirs): "u1 min", or
        // "u min" when several controls have it.
        std::vector<std::pair<double, QString>> bounds;
        auto addBound = [&](double v, const QString& control, const QString& side) {
            auto same = std::find_if(bounds.begin(), bounds.end(), [v](const auto& b) { return b.first == v; });
            if (same == bounds.end())
                bounds.emplace_back(v, control + " " + side);
            else
                same->second = "u " + side;
        };
        for (size_t j = 0; j < m_problem.uMin.size(); ++j) {
            const QString u = QString::fromStdString(m_problem.u[j]);
            addBound(m_problem.uMin[j], u, tr("min"));
            addBound(m_problem.uMax[j], u, tr("max"));
        }
        for (const auto& [v, name] : bounds)
            controls << line(name, 0, t1, v, Qt::red);
        viol << line(tr("c_max"), 0, t1, m_options.eval.sim.cMax, Qt::red);
        solver << line(tr("budget dev_acc*tau_u"), 0, t1, 1e3 * first.result.budget, Qt::red);
    }
    fill(m_traj[0], states, tr("t [s]"), tr("x"));
    fill(m_traj[1], controls, tr("t [s]"), tr("u"));
    fill(m_traj[2], viol, tr("t [s]"), tr("max_i max(0, c_i)"));
    fill(m_traj[3], solver, tr("t [s]"), tr("ms"));
    fill(m_traj[4], jol, tr("t [s]"), tr("J_ol"));
}

} // namespace mpct::gui
