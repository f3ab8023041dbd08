#include "ParallelCoordinates.h"

#include "ConditionStyle.h"

#include <QCategoryAxis>
#include <QChart>
#include <QGraphicsSimpleTextItem>
#include <QLineSeries>
#include <QLocale>
#include <QMouseEvent>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace mpct::gui {

namespace {

QColor colourOf(const Candidate& c)
{
    return conditionColour(c.status == Candidate::Status::Admissible ? Condition::None : c.exclusion.condition);
}

bool integerComponent(int i) { return i == kKappa || i == kNPred || i == kNCtr || i == kMaxIter; }

} // namespace

double ParallelCoordinates::Axis::unit(double v) const
{
    if (std::isnan(v))
        return v;
    if (log && lo > 0 && hi > lo && v > 0)
        return std::clamp((std::log(v) - std::log(lo)) / (std::log(hi) - std::log(lo)), 0.0, 1.0);
    return hi > lo ? std::clamp((v - lo) / (hi - lo), 0.0, 1.0) : 0.5;
}

double ParallelCoordinates::Axis::value(double u) const
{
    if (log && lo > 0 && hi > lo)
        return std::exp(std::log(lo) + u * (std::log(hi) - std::log(lo)));
    return lo + u * (hi - lo);
}

std::vector<double> ParallelCoordinates::Axis::ticks(bool integer) const
{
    std::vector<double> t{lo};
    if (!(hi > lo))
        return t;
    auto roomFor = [&](double v) { // not on top of lo, hi or each other
        const double u = unit(v);
        return u > 0.06 && u < 0.94 &&
               std::all_of(t.begin(), t.end(), [&](double w) { return std::fabs(unit(w) - u) > 0.06; });
    };
    if (log && lo > 0) {
        for (double d = std::pow(10.0, std::ceil(std::log10(lo))); d < hi; d *= 10)
            if (roomFor(d))
                t.push_back(d);
    } else {
        // A 1-2-5 step giving about four intervals; whole numbers on an integer axis.
        const double raw = (hi - lo) / 4, mag = std::pow(10.0, std::floor(std::log10(raw)));
        double step = raw / mag < 1.5 ? mag : raw / mag < 3.5 ? 2 * mag : raw / mag < 7.5 ? 5 * mag : 10 * mag;
        if (integer)
            step = std::max(1.0, std::round(step));
        for (double v = std::ceil(lo / step) * step; v < hi; v += step)
            if (roomFor(v))
                t.push_back(v);
    }
    t.push_back(hi);
    std::sort(t.begin(), t.end());
    return t;
}

ParallelCoordinates::ParallelCoordinates(QWidget* parent) : QChartView(parent)
{
    setObjectName("parallelCoordinates");
    setRenderHint(QPainter::Antialiasing);
    m_title = tr("Green: admissible, on to its cost and load. Excluded: orange real-time, red constraints, purple "
                 "contraction, blue does not settle, grey failure.<br>Drag along an axis to filter the table.");
    chart()->setTitle(m_title);
    chart()->legend()->hide();
    connect(chart(), &QChart::plotAreaChanged, this, &ParallelCoordinates::placeTicks);
    makeAxes();
    // Drawn when first shown, at its size: a chart given axes before its first layout keeps a
    // second, stale set of them painted over the real one.
    m_stale = true;
}

void ParallelCoordinates::makeAxes()
{
    const DesignBounds& b = m_bounds;
    const std::pair<double, double> ranges[kNumComponents] = {
        {b.kappaMin, b.kappaMax}, {b.muMin, b.muMax},           {b.nPredMin, b.nPredMax},    {b.nCtrMin, b.nPredMax},
        {b.rhoFMin, b.rhoFMax},   {b.rhoCstrMin, b.rhoCstrMax}, {b.maxIterMin, b.maxIterMax}};
    for (int i = 0; i < kNumComponents; ++i) {
        Axis& a = m_axes[static_cast<size_t>(i)];
        a.name = QString::fromLatin1(componentName(i));
        a.lo = ranges[i].first;
        a.hi = ranges[i].second;
        a.log = (i == kRhoF || i == kRhoCstr) && a.lo > 0;
    }
    double c0 = INFINITY, c1 = -INFINITY, l0 = INFINITY, l1 = -INFINITY;
    for (const Candidate& c : m_candidates)
        if (c.status == Candidate::Status::Admissible && std::isfinite(c.meanCost())) {
            c0 = std::min(c0, c.meanCost());
            c1 = std::max(c1, c.meanCost());
            l0 = std::min(l0, c.load());
            l1 = std::max(l1, c.load());
        }
    Axis& cost = m_axes[kCostAxis];
    cost.name = tr("cost");
    cost.lo = std::isfinite(c0) ? c0 : 0;
    cost.hi = std::isfinite(c1) ? c1 : 1;
    cost.log = cost.lo > 0 && cost.hi > 30 * cost.lo; // costs of settings span decades
    Axis& load = m_axes[kLoadAxis];
    load.name = tr("load");
    load.lo = std::isfinite(l0) ? std::min(0.0, l0) : 0; // from 0: the budget unused
    load.hi = std::isfinite(l1) ? std::max(l1, 1e-9) : 1;
    load.log = false;
}

std::array<double, ParallelCoordinates::kAxes> ParallelCoordinates::positions(const Candidate& c) const
{
    const DesignVector& p = c.pi;
    const double values[kNumComponents] = {double(p.kappa), p.mu_d,     double(p.N_pred),  double(p.n_ctr),
                                           p.rho_f,         p.rho_cstr, double(p.max_iter)};
    std::array<double, kAxes> at{};
    for (int i = 0; i < kNumComponents; ++i)
        at[static_cast<size_t>(i)] = m_axes[static_cast<size_t>(i)].unit(values[i]);
    const bool admissible = c.status == Candidate::Status::Admissible;
    at[kCostAxis] = admissible ? m_axes[kCostAxis].unit(c.meanCost()) : NAN;
    at[kLoadAxis] = admissible ? m_axes[kLoadAxis].unit(c.load()) : NAN;
    return at;
}

std::vector<std::pair<double, QString>> ParallelCoordinates::tickLabels(int i) const
{
    const Axis& a = m_axes[static_cast<size_t>(i)];
    const QLocale l;
    std::vector<std::pair<double, QString>> out;
    for (double v : a.ticks(i < kNumComponents && integerComponent(i))) {
        QString text;
        if (a.log && v > 0 && std::fabs(std::log10(v) - std::round(std::log10(v))) < 1e-9)
            text = QString("1e%1").arg(static_cast<int>(std::round(std::log10(v)))); // a decade
        else
            text = l.toString(v, 'g', 3);
        out.emplace_back(v, text);
    }
    return out;
}

bool ParallelCoordinates::accepts(const Candidate& c) const
{
    const bool brushed = std::any_of(m_brush.begin(), m_brush.end(), [](const auto& b) { return b.has_value(); });
    if (!brushed)
        return true;
    if (c.status == Candidate::Status::Pending)
        return false;
    const auto at = positions(c);
    for (size_t i = 0; i < m_brush.size(); ++i) // NaN (no cost) is outside every brush
        if (m_brush[i] && !(at[i] >= m_brush[i]->first && at[i] <= m_brush[i]->second))
            return false;
    return true;
}

void ParallelCoordinates::setCandidates(const std::vector<Candidate>& candidates, const DesignBounds& bounds)
{
    m_candidates = candidates;
    m_bounds = bounds;
    makeAxes();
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
    if (axis < 0 || axis >= kAxes)
        return;
    m_brush[static_cast<size_t>(axis)] = std::make_pair(std::min(lo, hi), std::max(lo, hi));
    redraw();
    emit brushChanged();
}

void ParallelCoordinates::clearBrush(int axis)
{
    if (axis < 0 || axis >= kAxes || !m_brush[static_cast<size_t>(axis)])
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

void ParallelCoordinates::setSelected(const QList<int>& indices)
{
    if (indices == m_selected)
        return;
    m_selected = indices;
    if (isVisible())
        redraw();
    else
        m_stale = true;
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
    for (int i = 0; i < kAxes; ++i)
        ax->append(m_axes[static_cast<size_t>(i)].name, i);
    ax->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
    ax->setRange(-0.25, static_cast<double>(kAxes) - 0.5);
    ax->setGridLineVisible(false);
    auto* ay = new QValueAxis();
    ay->setRange(0.0, 1.0);
    ay->setVisible(false); // each axis carries its own values
    c->addAxis(ax, Qt::AlignBottom);
    c->addAxis(ay, Qt::AlignLeft);
    auto add = [&](QLineSeries* s) {
        c->addSeries(s);
        s->attachAxis(ax);
        s->attachAxis(ay);
    };
    // The candidates outside a brush first (grey, below), then the others in their colours, then
    // the selected ones, bold.
    for (int pass = 0; pass < 3; ++pass)
        for (const Candidate& k : m_candidates) {
            const bool chosen = m_selected.contains(k.index);
            if (k.status == Candidate::Status::Pending || (pass == 2) != chosen ||
                (pass < 2 && accepts(k) != (pass == 1)))
                continue;
            auto* s = new QLineSeries();
            const auto at = positions(k);
            for (int i = 0; i < kAxes; ++i)
                if (!std::isnan(at[static_cast<size_t>(i)]))
                    s->append(i, at[static_cast<size_t>(i)]);
            QPen pen(pass == 0 ? QColor(200, 200, 200) : colourOf(k));
            pen.setWidthF(pass == 2 ? 4.0 : pass == 1 ? 1.5 : 1.0);
            s->setPen(pen);
            s->setName(QString::number(k.index));
            add(s);
        }
    // The axes and the brushes on them; the active ones listed in the title, in real values.
    QStringList filters;
    const QLocale l;
    for (int i = 0; i < kAxes; ++i) {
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
            const Axis& a = m_axes[static_cast<size_t>(i)];
            filters << tr("%1 in [%2, %3]")
                           .arg(a.name, l.toString(a.value(b->first), 'g', 3), l.toString(a.value(b->second), 'g', 3));
        }
    }
    c->setTitle(filters.isEmpty()
                    ? m_title
                    : m_title + "\n" + tr("Filtered: %1 (click an axis to clear)").arg(filters.join("; ")));
    for (const Tick& t : m_ticks)
        delete t.item;
    m_ticks.clear();
    for (int i = 0; i < kAxes; ++i)
        for (const auto& [v, text] : tickLabels(i)) {
            auto* item = new QGraphicsSimpleTextItem(text, c);
            item->setBrush(QColor(60, 60, 60));
            m_ticks.push_back(Tick{i, m_axes[static_cast<size_t>(i)].unit(v), item});
        }
    placeTicks();
}

void ParallelCoordinates::placeTicks()
{
    for (const Tick& t : m_ticks) {
        const QPointF at = chart()->mapToPosition(QPointF(t.axis, t.unit));
        const QRectF r = t.item->boundingRect();
        t.item->setPos(at.x() + 4, at.y() - r.height() / 2);
    }
}

void ParallelCoordinates::mousePressEvent(QMouseEvent* e)
{
    const QPointF v = chart()->mapToValue(chart()->mapFromScene(mapToScene(e->position().toPoint())));
    const int axis = static_cast<int>(std::lround(v.x()));
    if (axis >= 0 && axis < kAxes && std::fabs(v.x() - axis) < 0.2) {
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
