#include "CandidateModel.h"
#include "Shown.h"

#include "ConditionStyle.h"

#include <algorithm>
#include <map>

#include <QBrush>
#include <QColor>
#include <QLocale>

namespace mpct::gui {

CandidateModel::CandidateModel(QObject* parent) : QAbstractTableModel(parent) {}

void CandidateModel::setCandidates(const std::vector<Candidate>& c, double tau, const QString& unit)
{
    if (unit != m_unit) {
        m_unit = unit;
        emit headerDataChanged(Qt::Horizontal, TauU, TPred);
    }
    // While a study runs, the same candidates come again with new results: rows that changed are
    // updated in place (the views keep their selection and scroll position); anything else is a
    // new list.
    const bool sameRows = tau == m_tau && c.size() == m_c.size() &&
                          std::equal(c.begin(), c.end(), m_c.begin(),
                                     [](const Candidate& a, const Candidate& b) { return a.index == b.index; });
    if (!sameRows) {
        beginResetModel();
        m_c = c;
        m_tau = tau;
        groupIdentical();
        endResetModel();
        return;
    }
    std::vector<bool> changed(c.size());
    for (size_t r = 0; r < c.size(); ++r) {
        changed[r] = c[r] != m_c[r];
        m_c[r] = c[r];
    }
    const std::vector<int> before = m_same;
    groupIdentical();
    for (size_t r = 0; r < c.size(); ++r)
        if (changed[r] || before[r] != m_same[r])
            emit dataChanged(index(static_cast<int>(r), 0), index(static_cast<int>(r), ColumnCount - 1));
}

void CandidateModel::groupIdentical()
{
    m_same.assign(m_c.size(), 1);
    m_first.assign(m_c.size(), true);
    std::map<EvaluationCache::Key, std::vector<size_t>> groups;
    for (size_t r = 0; r < m_c.size(); ++r)
        if (m_c[r].status != Candidate::Status::Pending)
            groups[EvaluationCache::settingKey(m_c[r].pi, m_c[r].solver)].push_back(r);
    for (const auto& [key, rows] : groups)
        for (size_t k = 0; k < rows.size(); ++k) {
            m_same[rows[k]] = static_cast<int>(rows.size());
            m_first[rows[k]] = k == 0;
        }
}

int CandidateModel::distinctSettings() const
{
    return static_cast<int>(std::count(m_first.begin(), m_first.end(), true));
}

const Candidate* CandidateModel::candidate(int index) const
{
    const int row = rowOf(index);
    return row < 0 ? nullptr : &m_c[static_cast<size_t>(row)];
}

int CandidateModel::rowOf(int index) const
{
    for (size_t r = 0; r < m_c.size(); ++r)
        if (m_c[r].index == index)
            return static_cast<int>(r);
    return -1;
}

int CandidateModel::rowCount(const QModelIndex& p) const { return p.isValid() ? 0 : static_cast<int>(m_c.size()); }
int CandidateModel::columnCount(const QModelIndex& p) const { return p.isValid() ? 0 : ColumnCount; }

void CandidateModel::setStudyFinished(bool finished)
{
    if (finished == m_finished)
        return;
    m_finished = finished;
    if (!m_c.empty())
        emit dataChanged(index(0, Status), index(rowCount() - 1, Status));
}

QString CandidateModel::admissibleName() const { return m_finished ? tr("certified") : tr("passed so far"); }

QVariant CandidateModel::headerData(int s, Qt::Orientation o, int role) const
{
    if (o != Qt::Horizontal || (role != Qt::DisplayRole && role != Qt::ToolTipRole))
        return {};
    if (role == Qt::ToolTipRole) {
        switch (s) {
        case Index: return tr("Candidate index (sigma drawn in this order; the front's further settings after them)");
        case Status:
            return tr("certified: passed every scenario of a finished study; passed so far: every scenario "
                      "of the batches run until now; excluded: failed one; pending: not evaluated yet");
        case Same: return tr("How many candidates of the study are this same setting");
        case Solver: return tr("The NMPC solver the candidate runs");
        case Kappa: return tr("Plant sampling periods per controller update");
        case TauU: return tr("Updating period kappa tau, in seconds");
        case NSteps: return tr("RK4 sub-steps per prediction step (from mu_d)");
        case NPred: return tr("Prediction steps of tau_u");
        case TPred: return tr("Prediction horizon N_pred tau_u, in seconds");
        case NCtr: return tr("Control blocks (degrees of freedom per control)");
        case RhoF: return tr("Terminal penalty weight");
        case RhoCstr: return tr("Soft-constraint penalty weight");
        case MaxIter: return tr("Solver iteration limit per update");
        case Alpha: return tr("alpha_hat: where on the sigma curve the candidate sits (0 cheapest, 1 most precise)");
        case Cost: return tr("Mean closed-loop cost over the scenarios passed (the problem's stage cost)");
        case Load:
            return tr("Computational load: the worst solve time over its budget (1 = the whole budget; C_RT + 1), the "
                      "trade-off chart's axis");
        case CRT: return tr("Worst real-time indicator: solve time / budget - 1 (<= 0 holds)");
        case CGamma: return tr("Worst contraction indicator (<= 0 holds)");
        case CCstr: return tr("Worst constraint violation max_i max(0, c_i) (<= c_max holds)");
        case Reason: return tr("Why and where it was excluded");
        default: return {};
        }
    }
    static const char* names[] = {"#",      "status",     "same",  "solver",  "kappa",    "tau_u [s]", "n_steps",
                                  "N_pred", "T_pred [s]", "n_ctr", "rho_f",   "rho_cstr", "max_iter",  "alpha",
                                  "cost",   "load",       "C_RT",  "C_gamma", "C_cstr",   "reason"};
    static_assert(std::size(names) == ColumnCount, "one header per column");
    if (s == Same)
        return tr("same");
    if (s == Status)
        return tr("status");
    if (s == Cost)
        return tr("cost");
    if (s == Solver)
        return tr("solver");
    if (s == Load)
        return tr("load");
    if (s == Reason)
        return tr("exclusion reason");
    if (s == TauU || s == TPred) // in the document's time unit
        return QString::fromLatin1(names[s]).replace("[s]", QString("[%1]").arg(m_unit));
    return QString::fromLatin1(names[s]);
}

QVariant CandidateModel::data(const QModelIndex& idx, int role) const
{
    if (!idx.isValid())
        return {};
    const Candidate& c = m_c[static_cast<size_t>(idx.row())];
    if (role == StatusRole)
        return static_cast<int>(c.status);
    const bool adm = c.status == Candidate::Status::Admissible;
    const bool decided = c.status != Candidate::Status::Pending;
    if (role == Qt::ForegroundRole && c.status == Candidate::Status::Excluded)
        return QBrush(QColor(0x90, 0x90, 0x90));
    if (role == Qt::BackgroundRole && adm)
        return QBrush(QColor(0xe8, 0xf5, 0xe9));
    const DesignVector& p = c.pi;
    QLocale locale; // the default locale: 0,5 in French
    locale.setNumberOptions(QLocale::OmitGroupSeparator);
    double num = 0;
    QString text;
    switch (idx.column()) {
    case Index:
        num = c.index;
        text = locale.toString(c.index);
        break;
    case Status:
        num = static_cast<int>(c.status);
        text = adm ? admissibleName() : c.status == Candidate::Status::Excluded ? tr("excluded") : tr("pending");
        break;
    case Same:
        num = m_same[static_cast<size_t>(idx.row())];
        text = num > 1 ? tr("x%1").arg(static_cast<int>(num)) : QString();
        if (role == Qt::ToolTipRole && num > 1)
            return tr("%1 candidates of this study are this same setting (their sigma reach the same "
                      "effective pi)")
                .arg(static_cast<int>(num));
        break;
    case Solver: text = solverName(c.solver); break;
    case Kappa:
        num = p.kappa;
        text = decided ? locale.toString(p.kappa) : QString();
        break;
    case TauU:
        num = p.tauU(m_tau);
        text = decided ? locale.toString(num, 'g', 4) : QString();
        break;
    case NSteps:
        num = p.nSteps();
        text = decided ? locale.toString(p.nSteps()) : QString();
        break;
    case NPred:
        num = p.N_pred;
        text = decided ? locale.toString(p.N_pred) : QString();
        break;
    case TPred:
        num = p.tPred(m_tau);
        text = decided ? locale.toString(num, 'g', 4) : QString();
        break;
    case NCtr:
        num = p.n_ctr;
        text = decided ? locale.toString(p.n_ctr) : QString();
        break;
    case RhoF:
        num = p.rho_f;
        text = decided ? locale.toString(p.rho_f, 'g', 4) : QString();
        break;
    case RhoCstr:
        num = p.rho_cstr;
        text = decided ? locale.toString(p.rho_cstr, 'g', 4) : QString();
        break;
    case MaxIter:
        num = p.max_iter;
        text = decided ? locale.toString(p.max_iter) : QString();
        break;
    case Alpha:
        num = c.alphaHat;
        text = decided ? locale.toString(c.alphaHat, 'g', 4) : QString();
        break;
    case Cost:
        num = adm ? c.meanCost() : 1e300;
        text = adm ? locale.toString(c.meanCost(), 'g', 6) : QString();
        break;
    case Load:
        num = adm ? c.load() : 1e300;
        text = adm ? locale.toString(c.load(), 'f', 3) : QString();
        break;
    case CRT:
        num = c.worstCRT;
        text = adm ? locale.toString(c.worstCRT, 'f', 3) : QString();
        break;
    case CGamma:
        num = c.worstCGamma;
        text = adm ? locale.toString(c.worstCGamma, 'f', 3) : QString();
        break;
    case CCstr:
        num = c.worstCCstr;
        text = adm ? locale.toString(c.worstCCstr, 'f', 4) : QString();
        break;
    case Reason:
        if (c.status == Candidate::Status::Excluded) {
            text = tr("%1 in batch %2, scenario %3 (alpha %4)")
                       .arg(conditionName(c.exclusion.condition))
                       .arg(c.exclusion.batch + 1)
                       .arg(c.exclusion.scenario + 1)
                       .arg(locale.toString(c.exclusion.alpha, 'g', 3));
            // what failed, where and by how much (core's words: "theta_upper violated by 12 % at t = 0.4 s")
            const QString why = shown(c.exclusion.detail);
            if (!why.isEmpty())
                text += ": " + why;
            if (role == Qt::ToolTipRole && !why.isEmpty())
                return why;
        }
        break;
    }
    if (role == Qt::DisplayRole)
        return text;
    if (role == Qt::UserRole)
        return idx.column() == Reason || idx.column() == Status || idx.column() == Solver ? QVariant(text)
                                                                                          : QVariant(num);
    return {};
}

} // namespace mpct::gui
