#pragma once
/// \file ExclusionsView.h
/// The Exclusions tab: how many settings were excluded at or before each batch (filled live),
/// and below it why: each batch's exclusions stacked by the condition that failed.

#include "design/Study.h"

#include <QWidget>

#include <vector>

class QChart;

namespace mpct::gui {

class ExclusionsView : public QWidget {
    Q_OBJECT
public:
    explicit ExclusionsView(QWidget* parent = nullptr);
    QChart* exclusionChart() const { return m_exclusion; }
    QChart* reasonsChart() const { return m_reasons; }

    /// A study of `options` (its batches and N_trials give the axes) with `excluded` so far.
    void setStudy(const StudyOptions& options, std::vector<int> excluded);
    /// Batch `batch` done with `excluded` excluded at or before it (-1: redraw only); the
    /// candidates known (`candidates`) bound the axis.
    void batchFinished(int batch, int excluded, size_t candidates);
    /// The reasons of `candidates`' exclusions, per batch.
    void drawReasons(const std::vector<Candidate>& candidates);

private:
    QChart* m_exclusion;
    QChart* m_reasons;
    StudyOptions m_options;
    std::vector<int> m_excluded;
};

} // namespace mpct::gui
