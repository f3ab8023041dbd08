#pragma once
/// \file CandidatesView.h
/// The Candidates tab: every candidate in a sortable table, filtered by status (and by the
/// parallel coordinates' brushes), its rows the shared selection.

#include <QWidget>

class QCheckBox;
class QComboBox;
class QTableView;

namespace mpct::gui {

class CandidateSelection;

class CandidatesView : public QWidget {
    Q_OBJECT
public:
    CandidatesView(CandidateSelection* selection, QWidget* parent = nullptr);
    QTableView* table() const { return m_table; }

private:
    QTableView* m_table;
    QComboBox* m_filter;
    QCheckBox* m_group;
};

} // namespace mpct::gui
