#include "CandidateSelection.h"

#include "CandidateModel.h"

#include <QItemSelectionModel>
#include <QRegularExpression>
#include <QSortFilterProxyModel>

namespace mpct::gui {

namespace {

/// The status filter (a fixed string on the status column) and the others (`accepts`).
class CandidateFilter final : public QSortFilterProxyModel {
public:
    CandidateFilter(const CandidateModel* model, std::function<bool(const Candidate&)> accepts, QObject* parent)
        : QSortFilterProxyModel(parent), m_model(model), m_accepts(std::move(accepts))
    {
    }
    void refilter() { invalidateFilter(); }
    void setGrouped(bool grouped)
    {
        m_grouped = grouped;
        invalidateFilter();
    }

protected:
    bool filterAcceptsRow(int row, const QModelIndex& parent) const override
    {
        return QSortFilterProxyModel::filterAcceptsRow(row, parent) &&
               (!m_grouped || m_model->firstOfItsSetting(row)) &&
               (!m_accepts || m_accepts(m_model->candidates()[static_cast<size_t>(row)]));
    }

private:
    const CandidateModel* m_model;
    std::function<bool(const Candidate&)> m_accepts;
    bool m_grouped = false;
};

} // namespace

CandidateSelection::CandidateSelection(CandidateModel* model, std::function<bool(const Candidate&)> accepts,
                                       QObject* parent)
    : QObject(parent), m_model(model)
{
    auto* filter = new CandidateFilter(model, std::move(accepts), this);
    m_proxy = filter;
    m_proxy->setSourceModel(model);
    m_proxy->setSortRole(Qt::UserRole);
    m_proxy->setFilterKeyColumn(CandidateModel::Status);
    m_proxy->setFilterRole(CandidateModel::StatusRole);
    m_selection = new QItemSelectionModel(m_proxy, this);
    connect(m_selection, &QItemSelectionModel::selectionChanged, this, &CandidateSelection::changed);
}

void CandidateSelection::filterStatus(std::optional<Candidate::Status> status)
{
    // On the status's value, not its words, which change when the study ends.
    m_proxy->setFilterRegularExpression(
        status ? QRegularExpression(QStringLiteral("^%1$").arg(static_cast<int>(*status))) : QRegularExpression());
}

void CandidateSelection::refilter() { static_cast<CandidateFilter*>(m_proxy)->refilter(); }

void CandidateSelection::groupIdentical(bool group) { static_cast<CandidateFilter*>(m_proxy)->setGrouped(group); }

int CandidateSelection::current() const
{
    const auto all = selected();
    return all.isEmpty() ? -1 : all.first();
}

QList<int> CandidateSelection::selected() const
{
    // The current row first (the one Export and Simulate act on), then the others in table order.
    QList<int> out;
    const QModelIndex now = m_selection->currentIndex();
    auto indexOf = [this](const QModelIndex& proxyIndex) {
        return m_model->candidates()[static_cast<size_t>(m_proxy->mapToSource(proxyIndex).row())].index;
    };
    const auto rows = m_selection->selectedRows();
    for (const QModelIndex& r : rows)
        if (now.isValid() && r.row() == now.row())
            out.push_back(indexOf(r));
    for (const QModelIndex& r : rows)
        if (!now.isValid() || r.row() != now.row())
            out.push_back(indexOf(r));
    return out;
}

void CandidateSelection::select(int index)
{
    const int r = m_model->rowOf(index);
    if (r < 0)
        return;
    const QModelIndex p = m_proxy->mapFromSource(m_model->index(r, 0));
    m_selection->setCurrentIndex(p, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
}

} // namespace mpct::gui
