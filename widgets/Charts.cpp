#include "Charts.h"

#include <QChart>
#include <QChartView>
#include <QCoreApplication>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLocale>
#include <QPen>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace mpct::gui {

QChart* makeChart(const QString& title)
{
    auto* c = new QChart();
    c->setTitle(title);
    c->legend()->setAlignment(Qt::AlignRight);
    c->setLocalizeNumbers(true);
    c->setLocale(QLocale());
    return c;
}

namespace {
const char* const kStyled = "mpctStyled";       ///< a series' property: it has its own pen
const char* const kReference = "mpctReference"; ///< a line() (a bound, a set-point): the title names it
const char* const kStyle = "mpctStyle";         ///< styleSeries' line style: only style 0 is in the legend
} // namespace

QColor seriesColour(int i)
{
    // Tableau's 10 (as matplotlib and Optuna draw), then two darker ones.
    static const QRgb colours[] = {0x1f77b4, 0xff7f0e, 0x2ca02c, 0xd62728, 0x9467bd, 0x8c564b,
                                   0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf, 0x393b79, 0x637939};
    constexpr int n = sizeof colours / sizeof colours[0];
    return QColor(colours[((i % n) + n) % n]);
}

namespace {
struct LineStyle {
    Qt::PenStyle pen;
    const char* name;
};
const LineStyle kLineStyles[] = {{Qt::SolidLine, QT_TRANSLATE_NOOP("mpct::gui::Charts", "solid")},
                                 {Qt::DashLine, QT_TRANSLATE_NOOP("mpct::gui::Charts", "dashed")},
                                 {Qt::DotLine, QT_TRANSLATE_NOOP("mpct::gui::Charts", "dotted")},
                                 {Qt::DashDotLine, QT_TRANSLATE_NOOP("mpct::gui::Charts", "dash-dot")},
                                 {Qt::DashDotDotLine, QT_TRANSLATE_NOOP("mpct::gui::Charts", "dash-dot-dot")}};
const LineStyle& lineStyleOf(int style)
{
    constexpr int n = sizeof kLineStyles / sizeof kLineStyles[0];
    return kLineStyles[((style % n) + n) % n];
}
} // namespace

Qt::PenStyle lineStyle(int style) { return lineStyleOf(style).pen; }

QString lineStyleName(int style) { return QCoreApplication::translate("mpct::gui::Charts", lineStyleOf(style).name); }

void styleSeries(QLineSeries* series, int colour, int style)
{
    QPen pen(seriesColour(colour));
    pen.setWidthF(style == 0 ? 2.0 : 1.8);
    pen.setStyle(lineStyle(style));
    series->setPen(pen);
    series->setProperty(kStyled, true);
    series->setProperty(kStyle, style);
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
    // Quantities that cannot be negative (time, load, violation, cost) start their axis at 0,
    // and every axis ends on round ticks (0, 0.5, 1.0; not 0.13, 0.38).
    const double pad = 0.05 * (y1 - y0);
    auto* ax = new QValueAxis();
    ax->setRange(x0 >= 0 ? 0.0 : x0, x1 > x0 ? x1 : x0 + 1);
    ax->setTitleText(xTitle);
    niceNumbers(ax);
    auto* ay = new QValueAxis();
    ay->setRange(y0 >= 0 ? 0.0 : y0 - pad, y1 + pad);
    ay->setTitleText(yTitle);
    niceNumbers(ay);
    chart->addAxis(ax, Qt::AlignBottom);
    chart->addAxis(ay, Qt::AlignLeft);
    int next = 0;
    for (auto* s : series) {
        const bool styled = s->property(kStyled).toBool();
        const QPen own = s->pen();
        chart->addSeries(s);
        s->attachAxis(ax);
        s->attachAxis(ay);
        // Reference lines stay out of the legend (each chart's title says what its dashes are), and
        // so do the overlaid loops after the first (the legend names each variable's colour once,
        // the caption each loop's line style): the legend has as many entries as one loop has.
        if (s->property(kReference).toBool() || s->property(kStyle).toInt() > 0)
            for (QLegendMarker* m : chart->legend()->markers(s))
                m->setVisible(false);
        if (styled) {
            s->setPen(own); // the theme's colour would replace it
        } else {
            QPen pen = s->pen();
            pen.setColor(seriesColour(next++));
            s->setPen(pen);
        }
    }
}

void integerLabels(QValueAxis* axis)
{
    axis->setLabelFormat(QStringLiteral("%.0f"));
    // Ticks on whole numbers only: a range of a few units gets one tick per unit (0 to 1 with
    // Qt's five ticks would read 0, 0, 1, 1, 1).
    const double span = axis->max() - axis->min();
    if (axis->tickType() == QValueAxis::TicksFixed && span > 0 && span < axis->tickCount() - 1)
        axis->setTickCount(static_cast<int>(std::lround(span)) + 1);
}

void niceNumbers(QValueAxis* axis)
{
    const double lo = axis->min(), hi = axis->max();
    if (std::isfinite(lo) && std::isfinite(hi) && hi - lo > 1e-9 * std::max({1.0, std::fabs(lo), std::fabs(hi)}))
        axis->applyNiceNumbers();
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
    s->setProperty(kStyled, true);
    s->setProperty(kReference, true);
    return s;
}

} // namespace mpct::gui
