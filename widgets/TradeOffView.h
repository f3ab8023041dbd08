#pragma once
/// \file TradeOffView.h
/// The Trade-off tab: every admissible setting as a point of cost against load (worst solve
/// time over its budget) and the certified front through them; a click selects the nearest
/// point's candidate in the shared selection.

#include "design/Study.h"

#include <QWidget>

class QChart;
class QScatterSeries;

namespace mpct::gui {

class CandidateSelection;

class TradeOffView : public QWidget {
    Q_OBJECT
public:
    TradeOffView(CandidateSelection* selection, QWidget* parent = nullptr);
    QChart* chart() const { return m_chart; }
    /// Draws the candidates of the selection's model.
    void draw();
    /// The ring around the selected candidate's point (empty when it is not admissible).
    const QScatterSeries* ring() const { return m_ring; }
    /// What hovering candidate `index`'s point says: its setting, cost, load and solver.
    QString tipFor(int index) const;
    /// The tooltip shown last (empty: none since the chart was drawn).
    const QString& lastTip() const { return m_lastTip; }

private:
    /// Moves the ring to the shared selection's current candidate.
    void markSelection();

    CandidateSelection* m_selection;
    QChart* m_chart;
    QScatterSeries* m_ring = nullptr;
    QString m_lastTip;
};

} // namespace mpct::gui
