#include "ParallelCoordinates.h"

#include "ConditionStyle.h"

#include <QCategoryAxis>
#include <QChart>
#include <QLineSeries>
#include <QMouseEvent>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace mpct::gui {

namespace {

double unit(double v, double lo, double hi) { return hi > lo ? std::clamp((v - lo) / (hi - lo), 0.0, 1.0) : 0.5; }

/// Penalties span decades: a log axis when both bounds are positive.
double unitLog(double v, double lo, double hi)
{
    if (lo > 0 && hi > lo && v > 0)
        return unit(std::log(v), std::log(lo), std::log(hi));
    return unit(v, lo, hi);
}

QColor colourOf(const Candidate& c)
{
    return conditionColour(c.status == Candidate::Status::Admissible ? Condition::None : c.exclusion.condition);
}

} // namespace

ParallelCoordinates::ParallelCoordinates(QWidget* parent) : QChartView(parent)
{
    setObjectName("parallelCoordinates");
    setRenderHint(QPainter::Antialiasing);
    chart()->setTitle(tr("pi of every candidate (green admissible; excluded: orange real-time, red constraints, "
                         "purple contraction, blue does not settle, grey failure). Drag along an axis to filter the "
                         "table"));
    chart()->legend()->hide();
    redraw();
}

std::array<double, kNumComponents> ParallelCoordinates::positions(const Candidate& c) const
{
    const DesignBounds& b = m_bounds;
    const DesignVector& p = c.pi;
    return {unit(p.kappa, b.kappaMin, b.kappaMax),       unit(p.mu_d, b.muMin, b.muMax),
            unit(p.N_pred, b.nPredMin, b.nPredMax),      unit(p.n_ctr, b.nCtrMin, b.nPredMax),
            unitLog(p.rho_f, b.rhoFMin, b.rhoFMax),      unitLog(p.rho_cstr, b.rhoCstrMin, b.rhoCstrMax),
            unit(p.max_iter, b.maxIterMin, b.maxIterMax)};
}

bool ParallelCoordinates::accepts(const Candidate& c) const
{
    const bool brushed = std::any_of(m_brush.begin(), m_brush.end(), [](const auto& b) { return b.has_value(); });
    if (!brushed)
        return true;
    if (c.status == Candidate::Status::Pending)
        return false;
    const auto at = positions(c);
    for (size_t i = 0; i < m_brush.size(); ++i)
        if (m_brush[i] && (at[i] < m_brush[i]->first || at[i] > m_brush[i]->second))
            return false;
    return true;
}

void ParallelCoordinates::setCandidates(const std::vector<Candidate>& candidates, const DesignBounds& bounds)
{
    m_candidates = candidates;
    m_bounds = bounds;
    if (isVisible())
        redraw();
    else
        m_stale = true;
}

void ParallelCoordinates::showEvent(QShowEvent* e)
{
    QChartView::showEvent(e);
    if (m_stale)
        redraw();
}

void ParallelCoordinates::setBrush(int axis, double lo, double hi)
{
    if (axis < 0 || axis >= kNumComponents)
        return;
    m_brush[static_cast<size_t>(axis)] = std::make_pair(std::min(lo, hi), std::max(lo, hi));
    redraw();
    emit brushChanged();
}

void ParallelCoordinates::clearBrush(int axis)
{
    if (axis < 0 || axis >= kNumComponents || !m_brush[static_cast<size_t>(axis)])
        return;
    m_brush[static_cast<size_t>(axis)].reset();
    redraw();
    emit brushChanged();
}

void ParallelCoordinates::clearBrushes()
{
    m_brush.fill(std::nullopt);
    redraw();
    emit brushChanged();
}

void ParallelCoordinates::redraw()
{
    m_stale = false;
    QChart* c = chart();
    c->removeAllSeries();
    for (auto* a : c->axes()) {
        c->removeAxis(a);
        delete a;
    }
    auto* ax = new QCategoryAxis();
    for (int i = 0; i < kNumComponents; ++i)
        ax->append(QString::fromLatin1(componentName(i)), i);
    ax->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
    ax->setRange(-0.25, static_cast<double>(kNumComponents) - 0.75);
    auto* ay = new QValueAxis();
    ay->setRange(0.0, 1.0);
    ay->setTickCount(5);
    ay->setTitleText(tr("lower bound 0, upper bound 1 (penalties on a log scale)"));
    c->addAxis(ax, Qt::AlignBottom);
    c->addAxis(ay, Qt::AlignLeft);
    auto add = [&](QLineSeries* s) {
        c->addSeries(s);
        s->attachAxis(ax);
        s->attachAxis(ay);
    };
    // The candidates outside a brush first (grey, below), then the others in their colours.
    for (int pass = 0; pass < 2; ++pass)
        for (const Candidate& k : m_candidates) {
            if (k.status == Candidate::Status::Pending || accepts(k) != (pass == 1))
                continue;
            auto* s = new QLineSeries();
            const auto at = positions(k);
            for (int i = 0; i < kNumComponents; ++i)
                s->append(i, at[static_cast<size_t>(i)]);
            QPen pen(pass == 1 ? colourOf(k) : QColor(200, 200, 200));
            pen.setWidthF(pass == 1 ? 1.5 : 1.0);
            s->setPen(pen);
            s->setName(QString::number(k.index));
            add(s);
        }
    // The axes and the brushes on them.
    for (int i = 0; i < kNumComponents; ++i) {
        auto* axis = new QLineSeries();
        axis->append(i, 0);
        axis->append(i, 1);
        axis->setPen(QPen(Qt::black, 1));
        add(axis);
        if (const auto& b = m_brush[static_cast<size_t>(i)]) {
            auto* brush = new QLineSeries();
            brush->setName(tr("brush"));
            brush->append(i, b->first);
            brush->append(i, b->second);
            brush->setPen(QPen(QColor(30, 110, 220, 140), 9));
            add(brush);
        }
    }
}

void ParallelCoordinates::mousePressEvent(QMouseEvent* e)
{
    const QPointF v = chart()->mapToValue(chart()->mapFromScene(mapToScene(e->position().toPoint())));
    const int axis = static_cast<int>(std::lround(v.x()));
    if (axis >= 0 && axis < kNumComponents && std::fabs(v.x() - axis) < 0.2) {
        m_dragAxis = axis;
        m_dragFrom = std::clamp(v.y(), 0.0, 1.0);
        e->accept();
        return;
    }
    QChartView::mousePressEvent(e);
}

void ParallelCoordinates::mouseMoveEvent(QMouseEvent* e)
{
    if (m_dragAxis < 0) {
        QChartView::mouseMoveEvent(e);
        return;
    }
    e->accept();
}

void ParallelCoordinates::mouseReleaseEvent(QMouseEvent* e)
{
    if (m_dragAxis < 0) {
        QChartView::mouseReleaseEvent(e);
        return;
    }
    const QPointF v = chart()->mapToValue(chart()->mapFromScene(mapToScene(e->position().toPoint())));
    const double to = std::clamp(v.y(), 0.0, 1.0);
    const int axis = m_dragAxis;
    m_dragAxis = -1;
    if (std::fabs(to - m_dragFrom) < 0.01)
        clearBrush(axis); // a click: the axis unbrushed
    else
        setBrush(axis, m_dragFrom, to);
    e->accept();
}

} // namespace mpct::gui
