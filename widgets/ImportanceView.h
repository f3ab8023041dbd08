#pragma once
/// \file ImportanceView.h
/// The Importance tab: which components of pi decided the study (core/design/Importance.h), as
/// two bars per component, with the statistics said in words beside them.

#include "design/Importance.h"

#include <QWidget>

class QChart;
class QLabel;

namespace mpct::gui {

class ImportanceView : public QWidget {
    Q_OBJECT
public:
    explicit ImportanceView(QWidget* parent = nullptr);
    /// Recomputes from the study's candidates (drawn when shown, as a study updates them often).
    void setCandidates(const std::vector<Candidate>& candidates, const DesignBounds& bounds);
    QChart* chart() const { return m_chart; }
    const std::array<ComponentImportance, kNumComponents>& importance() const { return m_importance; }

protected:
    void showEvent(QShowEvent* e) override;

private:
    void draw();
    QChart* m_chart;
    QLabel* m_note;
    std::vector<Candidate> m_candidates;
    DesignBounds m_bounds;
    std::array<ComponentImportance, kNumComponents> m_importance{};
    bool m_stale = true;
};

} // namespace mpct::gui
