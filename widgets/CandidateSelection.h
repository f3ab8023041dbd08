#pragma once
/// \file CandidateSelection.h
/// The one selection of the result views (Qt's model/view: one item selection model over the
/// candidate model, as the table shows it): the table's rows, the point the trade-off chart
/// rings, the closed loops the Trajectories tab draws. The current candidate comes first.

#include "design/Candidate.h"

#include <QList>
#include <QObject>

#include <functional>
#include <optional>

class QItemSelectionModel;
class QSortFilterProxyModel;

namespace mpct::gui {

class CandidateModel;

class CandidateSelection : public QObject {
    Q_OBJECT
public:
    /// `accepts`: whether a candidate passes the views' filters beyond the status one (the
    /// parallel coordinates' brushes).
    CandidateSelection(CandidateModel* model, std::function<bool(const Candidate&)> accepts, QObject* parent);

    CandidateModel* model() const { return m_model; }
    /// The candidates as the table shows them: filtered (status, brushes) and sortable.
    QSortFilterProxyModel* proxy() const { return m_proxy; }
    QItemSelectionModel* selectionModel() const { return m_selection; }
    /// Keeps only the rows of `status` (none: every row).
    void filterStatus(std::optional<Candidate::Status> status);
    /// The filters beyond the status changed (a brush).
    void refilter();
    /// One row per distinct setting (the first candidate of each), or every candidate.
    void groupIdentical(bool group);

    /// The current candidate's index, -1 if none.
    int current() const;
    /// Every selected candidate, the current one first.
    QList<int> selected() const;
    /// Makes candidate `index` the current and only one (none, if the filters hide it).
    void select(int index);

signals:
    void changed();

private:
    CandidateModel* m_model;
    QSortFilterProxyModel* m_proxy;
    QItemSelectionModel* m_selection;
};

} // namespace mpct::gui
