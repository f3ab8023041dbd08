#include "CandidatesView.h"

#include "CandidateModel.h"
#include "CandidateSelection.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QVBoxLayout>

namespace mpct::gui {

CandidatesView::CandidatesView(CandidateSelection* selection, QWidget* parent) : QWidget(parent)
{
    m_table = new QTableView(this);
    m_table->setObjectName("candidateTable");
    m_table->setModel(selection->proxy());
    m_table->setSelectionModel(selection->selectionModel());
    m_table->setSortingEnabled(true);
    m_table->sortByColumn(CandidateModel::Cost, Qt::AscendingOrder);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    // Several rows: their closed loops are overlaid on the Trajectories tab (Ctrl+click).
    m_table->setSelectionMode(QAbstractItemView::ExtendedSelection);
    // Columns as wide as their contents, so that the cost and the indicators are on screen at
    // 1280 pixels; the exclusion reason takes the rest.
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->hide();
    // A candidate chosen in another view is brought into sight here.
    connect(selection->selectionModel(), &QItemSelectionModel::currentChanged, this, [this](const QModelIndex& now) {
        if (now.isValid())
            m_table->scrollTo(now);
    });
    m_filter = new QComboBox(this);
    m_filter->setObjectName("statusFilter");
    m_filter->addItem(tr("all candidates"), -1);
    m_filter->addItem(tr("admissible (certified, or passed so far)"), static_cast<int>(Candidate::Status::Admissible));
    m_filter->addItem(tr("excluded"), static_cast<int>(Candidate::Status::Excluded));
    connect(m_filter, qOverload<int>(&QComboBox::currentIndexChanged), this, [this, selection] {
        const int status = m_filter->currentData().toInt();
        selection->filterStatus(status < 0 ? std::nullopt
                                           : std::optional<Candidate::Status>(static_cast<Candidate::Status>(status)));
    });
    m_group = new QCheckBox(tr("One row per distinct setting"), this);
    m_group->setObjectName("groupIdentical");
    m_group->setToolTip(tr("Several sigma can reach the same setting (the integer components round alike, or "
                           "every component at its bound): show each once; the column \"same\" says how many "
                           "candidates it stands for"));
    connect(m_group, &QCheckBox::toggled, selection, &CandidateSelection::groupIdentical);
    auto* l = new QVBoxLayout(this);
    auto* fl = new QHBoxLayout();
    fl->addWidget(new QLabel(tr("Show")));
    fl->addWidget(m_filter);
    fl->addWidget(m_group);
    fl->addStretch();
    l->addLayout(fl);
    l->addWidget(m_table);
}

} // namespace mpct::gui
