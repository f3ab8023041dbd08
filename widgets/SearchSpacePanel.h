#pragma once
/// \file SearchSpacePanel.h
/// The design search space: bounds of every pi component (log-scale steps for the penalties,
/// integers where integers), each with a pair of linked sliders beside its boxes (log-scaled for
/// the penalties), sigma_max, a shape sigma per component with its slider, and a live
/// chart of pi_i(alpha) (each normalised to its range) for those shapes. "Sample" draws the
/// family of curves of N sampled candidates for one component.

#include "design/DesignSpace.h"

#include <QWidget>

#include <array>

class QChart;
class QGridLayout;
class QHBoxLayout;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSlider;
class QSpinBox;
class QAbstractSpinBox;

namespace mpct::gui {

class SearchSpacePanel : public QWidget {
    Q_OBJECT
public:
    explicit SearchSpacePanel(QWidget* parent = nullptr);

    DesignBounds bounds() const;
    void setBounds(const DesignBounds& b);
    Sigma shapes() const;
    QChart* chart() const { return m_chart; }
    QAbstractSpinBox* minControl(int component) const { return m_min[static_cast<size_t>(component)]; }
    QAbstractSpinBox* maxControl(int component) const { return m_max[static_cast<size_t>(component)]; }
    QSpinBox* shapeControl(int component) const { return m_sigma[static_cast<size_t>(component)]; }
    /// Why the bounds as edited cannot be studied ("N_pred: the lower bound 26 is above the upper
    /// bound 25"), or "" when they can. The boxes at fault are marked while it is not "".
    QString invalidReason() const { return m_invalid; }

public slots:
    void updateChart();
    /// Shows the curves of `count` candidates sampled with `seed` for the chosen component.
    void sampleCandidates();
    /// The bounds and shapes of the defaults (the Recommended preset's).
    void resetBounds();

signals:
    void boundsChanged();

private:
    /// The table of the seven components: bounds, shape sigma, their sliders.
    QGridLayout* componentGrid();
    /// One component's row of componentGrid.
    void addComponentRow(QGridLayout* grid, int i, const QString& label);
    /// sigma_max, the log-scale option and "Reset bounds".
    QHBoxLayout* shapeOptions();
    /// "Curves of N sampled candidates for ..." and "Show shapes".
    QHBoxLayout* samplingRow();
    std::array<QAbstractSpinBox*, kNumComponents> m_min{}, m_max{};
    std::array<QSpinBox*, kNumComponents> m_sigma{};
    std::array<QSlider*, kNumComponents> m_shapeSliders{};
    QSpinBox* m_sigmaMax;
    QCheckBox* m_logPenalties;
    QSpinBox* m_sampleCount;
    QComboBox* m_sampleComponent;
    QChart* m_chart;
    bool m_updating = false;
    QString m_invalid;
    /// Marks the boxes whose bounds cross, and says why; m_invalid is the first reason.
    void checkBounds();
};

} // namespace mpct::gui
