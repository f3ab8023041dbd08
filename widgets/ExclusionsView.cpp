#include "ExclusionsView.h"

#include "Charts.h"
#include "ConditionStyle.h"

#include <QBarCategoryAxis>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QLineSeries>
#include <QSplitter>
#include <QStackedBarSeries>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>

namespace mpct::gui {

ExclusionsView::ExclusionsView(QWidget* parent) : QWidget(parent)
{
    m_exclusion = makeChart(tr("Excluded configurations vs batch"));
    m_exclusion->legend()->hide();
    m_reasons = makeChart(tr("Why, per batch"));
    m_reasons->legend()->setAlignment(Qt::AlignRight);
    auto* split = new QSplitter(Qt::Vertical, this);
    split->addWidget(viewOf(m_exclusion, this));
    split->addWidget(viewOf(m_reasons, this));
    split->setStretchFactor(0, 1);
    split->setStretchFactor(1, 1);
    auto* l = new QVBoxLayout(this);
    l->setContentsMargins(0, 0, 0, 0);
    l->addWidget(split);
}

void ExclusionsView::setStudy(const StudyOptions& options, std::vector<int> excluded)
{
    m_options = options;
    m_excluded = std::move(excluded);
}

void ExclusionsView::batchFinished(int batch, int excluded, size_t candidates)
{
    if (batch >= 0) {
        if (static_cast<int>(m_excluded.size()) <= batch)
            m_excluded.resize(static_cast<size_t>(batch + 1), excluded);
        m_excluded[static_cast<size_t>(batch)] = excluded;
    }
    auto* s = new QLineSeries();
    s->setPointsVisible(true);
    for (size_t b = 0; b < m_excluded.size(); ++b)
        s->append(static_cast<double>(b + 1), m_excluded[b]);
    fill(m_exclusion, {s}, tr("batch"), tr("excluded configurations"));
    if (auto* ay = qobject_cast<QValueAxis*>(m_exclusion->axes(Qt::Vertical).value(0))) {
        // Up to every candidate, on round ticks (0, 5, 10, 15, 20; not 0, 4.75, 9.5, ...).
        ay->setRange(0, std::max({1, m_options.nTrials, static_cast<int>(candidates)}));
        ay->applyNiceNumbers();
        integerLabels(ay);
    }
    if (auto* ax = qobject_cast<QValueAxis*>(m_exclusion->axes(Qt::Horizontal).value(0))) {
        // Batches are integers: ticks at 1, 5, 10, ... (or at every batch for short studies).
        ax->setRange(1, std::max(2, m_options.nBatches));
        ax->setTickType(QValueAxis::TicksDynamic);
        ax->setTickAnchor(0);
        ax->setTickInterval(m_options.nBatches <= 12 ? 1 : 5);
        integerLabels(ax);
    }
}

void ExclusionsView::drawReasons(const std::vector<Candidate>& candidates)
{
    // Exclusions per batch by the condition that failed, stacked: the curve beside says how many,
    // this says why (phase 1's share is batch 1).
    const int nb = std::max(1, m_options.nBatches);
    constexpr size_t nr = std::size(kFailedConditions);
    std::vector<std::vector<int>> counts(nr, std::vector<int>(static_cast<size_t>(nb)));
    for (const Candidate& c : candidates) {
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
    integerLabels(ay);
}

} // namespace mpct::gui
