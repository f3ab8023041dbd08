#include "TradeOffView.h"
#include "ConditionStyle.h"
#include "Shown.h"

#include "CandidateModel.h"
#include "CandidateSelection.h"
#include "Charts.h"

#include <QChart>
#include <QChartView>
#include <QCursor>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLocale>
#include <QPen>
#include <QScatterSeries>
#include <QToolTip>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace mpct::gui {

TradeOffView::TradeOffView(CandidateSelection* selection, QWidget* parent) : QWidget(parent), m_selection(selection)
{
    m_chart = makeChart(tr("Cost vs computational load (admissible settings; click to select, then Export)"));
    auto* l = new QVBoxLayout(this);
    l->setContentsMargins(0, 0, 0, 0);
    l->addWidget(viewOf(m_chart, this));
    connect(selection, &CandidateSelection::changed, this, &TradeOffView::markSelection);
}

QString TradeOffView::tipFor(int index) const
{
    const Candidate* c = m_selection->model()->candidate(index);
    if (!c)
        return {};
    return tr("Candidate %1 (%2 solver)\n%3\ncost %4, load %5 (worst solve time / budget)")
        .arg(c->index)
        .arg(solverName(c->solver))
        .arg(settingText(c->pi))
        .arg(QLocale().toString(c->meanCost(), 'g', 5))
        .arg(QLocale().toString(c->load(), 'g', 3));
}

void TradeOffView::markSelection()
{
    if (!m_ring)
        return;
    m_ring->clear();
    const int now = m_selection->current();
    for (const Candidate& c : m_selection->model()->candidates())
        if (c.index == now && c.status == Candidate::Status::Admissible)
            m_ring->append(c.load(), c.meanCost());
}

void TradeOffView::draw()
{
    const std::vector<Candidate>& candidates = m_selection->model()->candidates();
    m_lastTip.clear();
    m_chart->removeAllSeries();
    for (auto* a : m_chart->axes()) {
        m_chart->removeAxis(a);
        delete a; // removeAxis hands the axis back to us
    }
    // Every admissible setting as a point (load = worst solve time / budget, C_RT + 1), and the
    // certified front through the ones no other beats in both cost and load.
    auto* points = new QScatterSeries();
    const bool finished = m_selection->model()->studyFinished();
    points->setName(m_selection->model()->admissibleName());
    points->setMarkerSize(10);
    auto* front = new QLineSeries();
    front->setName(finished ? tr("certified front") : tr("front so far (not certified yet)"));
    front->setPointsVisible(true);
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    QList<int> indices;
    for (const auto& c : candidates)
        if (c.status == Candidate::Status::Admissible) {
            points->append(c.load(), c.meanCost());
            indices.push_back(c.index);
            x0 = std::min(x0, c.load());
            x1 = std::max(x1, c.load());
            y0 = std::min(y0, c.meanCost());
            y1 = std::max(y1, c.meanCost());
        }
    QList<int> frontIndices;
    for (const Candidate* c : certifiedFront(candidates)) {
        front->append(c->load(), c->meanCost());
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
    // Load from 0 (no load at all), both on round ticks.
    ax->setRange(0.0, x1 + px);
    ay->setRange(y0 - py, y1 + py);
    niceNumbers(ax);
    niceNumbers(ay);
    m_chart->addAxis(ax, Qt::AlignBottom);
    m_chart->addAxis(ay, Qt::AlignLeft);
    m_chart->addSeries(points);
    m_chart->addSeries(front);
    for (QXYSeries* s : {static_cast<QXYSeries*>(points), static_cast<QXYSeries*>(front)}) {
        s->attachAxis(ax);
        s->attachAxis(ay);
    }
    // The selected candidate, ringed: the same selection as the table's row.
    m_ring = new QScatterSeries();
    m_ring->setName(tr("selected"));
    m_ring->setMarkerSize(20);
    m_ring->setColor(Qt::transparent);
    m_ring->setBorderColor(Qt::black);
    QPen ringPen(Qt::black);
    ringPen.setWidthF(2.0);
    m_ring->setPen(ringPen);
    m_chart->addSeries(m_ring);
    m_ring->attachAxis(ax);
    m_ring->attachAxis(ay);
    markSelection();
    m_chart->legend()->setVisible(frontIndices.size() > 1);
    if (auto* marker = m_chart->legend()->markers(m_ring).value(0))
        marker->setVisible(false);
    // A click selects, a hover names, the candidate of the nearest point of the series, in
    // axis-normalised distance.
    auto nearest = [ax, ay](const QXYSeries* series, const QPointF& p) {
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
        return best;
    };
    auto listen = [this, nearest](QXYSeries* series, const QList<int>& idx) {
        connect(series, &QXYSeries::clicked, this, [this, nearest, series, idx](const QPointF& p) {
            if (const int best = nearest(series, p); best >= 0)
                m_selection->select(idx[best]);
        });
        connect(series, &QXYSeries::hovered, this, [this, nearest, series, idx](const QPointF& p, bool entered) {
            const int best = entered ? nearest(series, p) : -1;
            if (best < 0) {
                QToolTip::hideText();
                return;
            }
            m_lastTip = tipFor(idx[best]);
            QToolTip::showText(QCursor::pos(), m_lastTip, this);
        });
    };
    listen(points, indices);
    listen(front, frontIndices);
}

} // namespace mpct::gui
