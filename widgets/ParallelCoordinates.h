#pragma once
/// \file ParallelCoordinates.h
/// Every candidate of a study as a polyline over parallel axes, as Optuna's and HiPlot's
/// dashboards show hyperparameters: the seven pi components from their lower to their upper
/// bound (the penalties on a log scale), then the admissible settings' cost and load, each axis
/// labelled with its own values; coloured by status and exclusion reason. Dragging along an axis
/// brushes a range of it (a click on the axis clears it, the title lists the active ones); the
/// candidates outside any brush turn grey, and `accepts` tells the candidate table which rows to
/// keep.

#include "design/Study.h"

#include <QChartView>

#include <array>
#include <optional>
#include <utility>

class QLineSeries;

namespace mpct::gui {

class ParallelCoordinates : public QChartView {
    Q_OBJECT
public:
    /// The axes: the components (Component), then these two.
    enum { kCostAxis = kNumComponents, kLoadAxis, kAxes };
    /// One vertical axis: its name, range and scale.
    struct Axis {
        QString name;
        double lo = 0, hi = 1;
        bool log = false;
        /// Where `v` lies on the axis, 0 (lo) to 1 (hi); NaN for NaN.
        double unit(double v) const;
        /// The value at `u` in [0, 1].
        double value(double u) const;
        /// The values labelled on the axis: lo, hi and round values between (decades on a log axis).
        std::vector<double> ticks(bool integer) const;
    };

    explicit ParallelCoordinates(QWidget* parent = nullptr);

    /// Draws `candidates` (pending ones have no setting yet and are left out) on `bounds`.
    void setCandidates(const std::vector<Candidate>& candidates, const DesignBounds& bounds);
    /// Brushes `axis` to [lo, hi] in axis units (0 = the axis' lower end, 1 = its upper).
    void setBrush(int axis, double lo, double hi);
    void clearBrush(int axis);
    void clearBrushes();
    /// The candidates selected in the other views: drawn bold, on top.
    void setSelected(const QList<int>& indices);
    const QList<int>& selected() const { return m_selected; }
    const std::optional<std::pair<double, double>>& brush(int axis) const { return m_brush[static_cast<size_t>(axis)]; }
    /// Whether `c` lies inside every brush (pending candidates only when nothing is brushed).
    bool accepts(const Candidate& c) const;
    /// `c`'s position on each axis (cost and load: NaN unless it is admissible).
    std::array<double, kAxes> positions(const Candidate& c) const;
    const Axis& axis(int i) const { return m_axes[static_cast<size_t>(i)]; }
    /// The tick labels drawn on axis `i`: (value, text), bottom to top.
    std::vector<std::pair<double, QString>> tickLabels(int i) const;

signals:
    void brushChanged();

protected:
    /// Drawn when shown: a study updates the candidates often, and a hidden chart of a hundred
    /// polylines redrawn each time would hold up the window.
    void showEvent(QShowEvent* e) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;

private:
    void redraw();
    /// Puts the tick labels beside their axes (again whenever the plot area moves).
    void placeTicks();
    /// The axes of `m_bounds` and the admissible candidates' costs and loads.
    void makeAxes();
    std::vector<Candidate> m_candidates;
    DesignBounds m_bounds;
    std::array<Axis, kAxes> m_axes;
    std::array<std::optional<std::pair<double, double>>, kAxes> m_brush;
    struct Tick {
        int axis;
        double unit;
        class QGraphicsSimpleTextItem* item;
    };
    std::vector<Tick> m_ticks;
    QString m_title;
    QList<int> m_selected;
    bool m_stale = false; ///< candidates changed while hidden
    int m_dragAxis = -1;
    double m_dragFrom = 0.0;
};

} // namespace mpct::gui
