#pragma once
/// \file CandidateModel.h
/// Table model of a study's candidates: admissible ones with their pi values, alpha, cost and
/// worst indicators; excluded ones with the reason (condition, batch, scenario). Sorting uses
/// the numeric value (Qt::UserRole).

#include "design/Study.h"

#include <QAbstractTableModel>

namespace mpct::gui {

class CandidateModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column {
        Index,
        Status,
        Same,
        Solver,
        Kappa,
        TauU,
        NSteps,
        NPred,
        TPred,
        NCtr,
        RhoF,
        RhoCstr,
        MaxIter,
        Alpha,
        Cost,
        Load,
        CRT,
        CGamma,
        CCstr,
        Reason,
        ColumnCount
    };

    /// The candidate's Candidate::Status as an int, in every column: what the status filter
    /// matches (the words shown change when the study finishes).
    static constexpr int StatusRole = Qt::UserRole + 1;

    explicit CandidateModel(QObject* parent = nullptr);
    /// `tau` and the times shown are in `unit`, the document's time unit.
    void setCandidates(const std::vector<Candidate>& c, double tau, const QString& unit = QStringLiteral("s"));
    const std::vector<Candidate>& candidates() const { return m_c; }
    /// Whether the study is finished: its admissible candidates are then certified; before, they
    /// have only passed the batches run so far, and every view says so.
    void setStudyFinished(bool finished);
    bool studyFinished() const { return m_finished; }
    /// What an admissible candidate is called now: "certified" or "passed so far".
    QString admissibleName() const;
    /// Row of candidate `index`, -1 if none.
    int rowOf(int index) const;
    /// Candidate `index`, null if none.
    const Candidate* candidate(int index) const;
    /// Whether row `row` is the first of its identical settings (a pending candidate is its own).
    bool firstOfItsSetting(int row) const { return m_first[static_cast<size_t>(row)]; }
    /// Distinct settings among the candidates.
    int distinctSettings() const;

    int rowCount(const QModelIndex& = {}) const override;
    int columnCount(const QModelIndex& = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation o, int role) const override;

private:
    void groupIdentical();
    std::vector<Candidate> m_c;
    std::vector<int> m_same;
    std::vector<bool> m_first;
    double m_tau = 0.0;
    QString m_unit = QStringLiteral("s");
    bool m_finished = false;
};

} // namespace mpct::gui
