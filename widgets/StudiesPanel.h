#pragma once
/// \file StudiesPanel.h
/// Every study of the project: a list (id, date, problem, what differs from the defaults, status,
/// certified and distinct settings, time over all its sessions) where a click shows a study, and
/// a comparison of two selected ones: their certified fronts and exclusion curves overlaid, and
/// the options they differ in. What users compare: fast vs Ipopt, two device profiles, two bound
/// sets.

#include "store/StudyRecord.h"

#include <QWidget>

#include <vector>

class QChart;
class QLabel;
class QPushButton;
class QTableWidget;

namespace mpct {
class ProjectStore;
}

namespace mpct::gui {

class StudiesPanel : public QWidget {
    Q_OBJECT
public:
    explicit StudiesPanel(QWidget* parent = nullptr);

    /// Lists the studies of `store` (null: none), `current` selected. A study that cannot be read
    /// is listed with why, and cannot be shown or compared.
    void setProject(const ProjectStore* store, long current);
    /// Overlays studies `a` and `b` (ids of the list); false if either is not listed.
    bool compare(long a, long b);

    QTableWidget* table() const { return m_table; }
    QChart* frontChart() const { return m_fronts; }
    QChart* exclusionChart() const { return m_exclusions; }
    QLabel* differences() const { return m_differences; }

signals:
    /// The user clicked a study of the list: show it.
    void studyChosen(long id);

private:
    struct Listed {
        long id = 0;
        bool readable = false;
        StudyRecord record;
    };
    const Listed* find(long id) const;
    void selectionChanged();

    std::vector<Listed> m_studies;
    QTableWidget* m_table;
    QPushButton* m_compare;
    QChart* m_fronts;
    QChart* m_exclusions;
    QLabel* m_differences;
    bool m_filling = false;
};

} // namespace mpct::gui
