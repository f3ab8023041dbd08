#include "ImportanceView.h"

#include "Charts.h"

#include <QBarCategoryAxis>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QHorizontalBarSeries>
#include <QLabel>
#include <QLocale>
#include <QVBoxLayout>
#include <QValueAxis>

#include <cmath>

namespace mpct::gui {

ImportanceView::ImportanceView(QWidget* parent) : QWidget(parent)
{
    setObjectName("importance");
    m_chart = makeChart(tr("What decided this study, component by component"));
    m_chart->legend()->setAlignment(Qt::AlignBottom);
    m_note = new QLabel(this);
    m_note->setObjectName("importanceNote");
    m_note->setWordWrap(true);
    m_note->setText(
        tr("<b>Admission</b>: the admissible settings' mean position minus the excluded ones', a position being "
           "where the component lies between its bounds (0 lower, 1 upper; the penalties on a log scale). "
           "Positive: admission favours large values; near 0: the component did not decide it. "
           "<b>Cost</b>: Spearman's rank correlation of the component with the cost over the admissible settings "
           "(positive: larger values cost more). Both range over [-1, 1]; a missing bar has too few settings."));
    auto* l = new QVBoxLayout(this);
    l->addWidget(viewOf(m_chart, this), 1);
    l->addWidget(m_note);
}

void ImportanceView::setCandidates(const std::vector<Candidate>& candidates, const DesignBounds& bounds)
{
    m_candidates = candidates;
    m_bounds = bounds;
    m_importance = componentImportance(m_candidates, m_bounds);
    if (isVisible())
        draw();
    else
        m_stale = true;
}

void ImportanceView::showEvent(QShowEvent* e)
{
    QWidget::showEvent(e);
    if (m_stale)
        draw();
}

void ImportanceView::draw()
{
    m_stale = false;
    m_chart->removeAllSeries();
    for (auto* a : m_chart->axes()) {
        m_chart->removeAxis(a);
        delete a;
    }
    auto* admission = new QBarSet(tr("admission (admissible - excluded)"));
    auto* cost = new QBarSet(tr("cost (rank correlation)"));
    admission->setColor(seriesColour(0));
    cost->setColor(seriesColour(1));
    QStringList names;
    // Bottom to top in the component order (a horizontal bar chart draws its first category lowest).
    for (int i = kNumComponents - 1; i >= 0; --i) {
        const ComponentImportance& c = m_importance[static_cast<size_t>(i)];
        names << QString::fromLatin1(componentName(i));
        *admission << (std::isnan(c.admission) ? 0.0 : c.admission);
        *cost << (std::isnan(c.cost) ? 0.0 : c.cost);
    }
    auto* series = new QHorizontalBarSeries();
    series->append(admission);
    series->append(cost);
    series->setLabelsVisible(true);
    series->setLabelsFormat("@value");
    series->setLabelsPrecision(2);
    m_chart->addSeries(series);
    auto* y = new QBarCategoryAxis();
    y->append(names);
    auto* x = new QValueAxis();
    x->setRange(-1, 1);
    x->setTickCount(5);
    x->setTitleText(tr("-1 to 1"));
    m_chart->addAxis(y, Qt::AlignLeft);
    m_chart->addAxis(x, Qt::AlignBottom);
    series->attachAxis(y);
    series->attachAxis(x);
}

} // namespace mpct::gui
