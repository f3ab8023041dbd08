#pragma once
/// \file ParallelCoordinates.h
/// The pi components of every candidate of a study as polylines over seven parallel axes (each
/// scaled from its lower bound, 0, to its upper bound, 1; the penalties on a log scale), coloured
/// by status and exclusion reason, as Optuna's dashboard shows hyperparameters. Dragging along an
/// axis brushes a range of it (a click on the axis clears it); the candidates outside any brush
/// turn grey, and `accepts` tells the candidate table which rows to keep.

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
    explicit ParallelCoordinates(QWidget* parent = nullptr);

    /// Draws `candidates` (pending ones have no setting yet and are left out) on `bounds`.
    void setCandidates(const std::vector<Candidate>& candidates, const DesignBounds& bounds);
    /// Brushes component `axis` (Component) to [lo, hi] in axis units (0 = lower bound, 1 = upper).
    void setBrush(int axis, double lo, double hi);
    void clearBrush(int axis);
    void clearBrushes();
    const std::optional<std::pair<double, double>>& brush(int axis) const { return m_brush[static_cast<size_t>(axis)]; }
    /// Whether `c` lies inside every brush (pending candidates only when nothing is brushed).
    bool accepts(const Candidate& c) const;
    /// `c`'s position on each axis.
    std::array<double, kNumComponents> positions(const Candidate& c) const;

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
    std::vector<Candidate> m_candidates;
    DesignBounds m_bounds;
    std::array<std::optional<std::pair<double, double>>, kNumComponents> m_brush;
    bool m_stale = false; ///< candidates changed while hidden
    int m_dragAxis = -1;
    double m_dragFrom = 0.0;
};

} // namespace mpct::gui
