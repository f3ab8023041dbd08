#pragma once
/// \file ProblemEditor.h
/// The problem document editor: highlighting, live validation (debounced) with every error
/// underlined at its line:col and listed in a panel below; clicking an error moves there.

#include "problem/Diagnostic.h"
#include "problem/Problem.h"

#include <QWidget>

#include <optional>

class QListWidget;
class QPlainTextEdit;
class QLabel;
class QTimer;

namespace mpct::gui {

class ProblemEditor : public QWidget {
    Q_OBJECT
public:
    explicit ProblemEditor(QWidget* parent = nullptr);

    QString text() const;
    void setText(const QString& text, const QString& fileName = QString());
    QString fileName() const { return m_fileName; }
    /// Whether the text was edited since it was loaded or stored in the project.
    bool isModified() const;
    /// The text as it is now is stored (in the project, or by a study that recorded it).
    void markSaved();
    /// The last valid problem, if the current text validates.
    const std::optional<Problem>& problem() const { return m_problem; }
    const Diagnostics& diagnostics() const { return m_errors; }

    QPlainTextEdit* textEdit() const { return m_edit; }
    QListWidget* errorList() const { return m_list; }

public slots:
    /// Validates now (normally done 300 ms after the last keystroke).
    void validate();
    /// Moves the cursor to a 1-based line and column.
    void goTo(int line, int column);

signals:
    void validated(bool ok);

private:
    QPlainTextEdit* m_edit;
    QListWidget* m_list;
    QLabel* m_status;
    QTimer* m_timer;
    QString m_fileName;
    std::optional<Problem> m_problem;
    Diagnostics m_errors;
};

} // namespace mpct::gui
