#pragma once
/// \file Charts.h
/// What the result views share to draw their charts.

#include <QColor>
#include <QList>
#include <QString>

class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;
class QWidget;

namespace mpct::gui {

/// A chart titled `title`, its legend on the right, its numbers in the default locale's format
/// (0,5 in French).
QChart* makeChart(const QString& title);
/// The i-th of the charts' 12 distinguishable colours (the chart theme's 5 repeat over the 7 to
/// 16 series of a trajectory chart).
QColor seriesColour(int i);
/// Gives `series` the i-th colour and the j-th line style (solid, dashed, dotted, dash-dot, ...):
/// in overlays a variable keeps its colour and each candidate has its style. fill() leaves it so,
/// and puts only style 0 in the legend.
void styleSeries(QLineSeries* series, int colour, int style);
/// The pen style of styleSeries' line style `style`: solid, dashed, dotted, dash-dot, dash-dot-dot.
Qt::PenStyle lineStyle(int style);
/// Its name, translated: "solid", "dashed", ...
QString lineStyleName(int style);
/// An antialiased view of `chart`, owned by `parent`.
QChartView* viewOf(QChart* chart, QWidget* parent);
/// Replaces the series of `chart` by `series`, on fresh axes fitted to the finite data; the
/// series that have no style of their own (styleSeries, line) get the colours in turn.
void fill(QChart* chart, const QList<QLineSeries*>& series, const QString& xTitle, const QString& yTitle);
/// Labels `axis` with whole numbers (batches, counts), on whole-number ticks of its range as set.
/// Qt 6.4's charts draw no label at all for the integer format "%d" when they localize numbers
/// (makeChart does): this is "%.0f".
void integerLabels(QValueAxis* axis);
/// Round ticks on `axis` (Qt's nice numbers) when its range is wide enough to have them: on a
/// range of a few ulps Qt's rounding gives NaN.
void niceNumbers(QValueAxis* axis);
/// A dashed horizontal line at `v` over [t0, t1], left out of the legend (the chart's title names
/// its dashes).
QLineSeries* line(const QString& name, double t0, double t1, double v, const QColor& color);

} // namespace mpct::gui
