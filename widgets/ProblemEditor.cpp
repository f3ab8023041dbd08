#include "ProblemEditor.h"

#include "CodeEditor.h"

#include "ProblemHighlighter.h"
#include "session/Documents.h"

#include <QFontDatabase>
#include <QLabel>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QSplitter>
#include <QTextBlock>
#include <QTimer>
#include <QVBoxLayout>

namespace mpct::gui {

ProblemEditor::ProblemEditor(QWidget* parent) : QWidget(parent)
{
    m_edit = new CodeEditor(this);
    m_edit->setObjectName("problemText");
    m_edit->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    m_edit->setLineWrapMode(QPlainTextEdit::NoWrap);
    new ProblemHighlighter(m_edit->document());
    m_list = new QListWidget(this);
    m_list->setObjectName("problemErrors");
    m_status = new QLabel(this);
    auto* split = new QSplitter(Qt::Vertical, this);
    split->addWidget(m_edit);
    auto* bottom = new QWidget(split);
    auto* bl = new QVBoxLayout(bottom);
    bl->setContentsMargins(0, 0, 0, 0);
    bl->addWidget(m_status);
    bl->addWidget(m_list);
    split->addWidget(bottom);
    split->setStretchFactor(0, 4);
    split->setStretchFactor(1, 1);
    auto* l = new QVBoxLayout(this);
    l->setContentsMargins(0, 0, 0, 0);
    l->addWidget(split);

    m_timer = new QTimer(this);
    m_timer->setSingleShot(true);
    m_timer->setInterval(300);
    connect(m_timer, &QTimer::timeout, this, &ProblemEditor::validate);
    connect(m_edit, &QPlainTextEdit::textChanged, m_timer, qOverload<>(&QTimer::start));
    connect(m_list, &QListWidget::itemActivated, this,
            [this](QListWidgetItem* it) { goTo(it->data(Qt::UserRole).toInt(), it->data(Qt::UserRole + 1).toInt()); });
    connect(m_list, &QListWidget::itemClicked, this,
            [this](QListWidgetItem* it) { goTo(it->data(Qt::UserRole).toInt(), it->data(Qt::UserRole + 1).toInt()); });
}

QString ProblemEditor::text() const { return m_edit->toPlainText(); }

void ProblemEditor::setText(const QString& text, const QString& fileName)
{
    m_fileName = fileName;
    m_edit->setPlainText(text);
    markSaved(); // what was loaded is what the file or the project holds
    validate();
}

bool ProblemEditor::isModified() const { return m_edit->document()->isModified(); }

void ProblemEditor::markSaved() { m_edit->document()->setModified(false); }

void ProblemEditor::validate()
{
    m_timer->stop();
    const std::string name = m_fileName.isEmpty() ? std::string("problem.toml") : m_fileName.toStdString();
    Document r = readDocument(m_edit->toPlainText().toStdString(), name);
    m_errors = r.errors;
    m_problem = r.problem;
    m_list->clear();
    QList<QTextEdit::ExtraSelection> marks;
    for (const Diagnostic& d : m_errors) {
        auto* it = new QListWidgetItem(
            tr("line %1, column %2: %3").arg(d.pos.line).arg(d.pos.column).arg(QString::fromStdString(d.message)),
            m_list);
        it->setData(Qt::UserRole, d.pos.line);
        it->setData(Qt::UserRole + 1, d.pos.column);
        it->setForeground(QColor(0xb0, 0x00, 0x20));
        const QTextBlock block = m_edit->document()->findBlockByNumber(std::max(0, d.pos.line - 1));
        if (!block.isValid())
            continue;
        QTextEdit::ExtraSelection sel;
        sel.cursor = QTextCursor(block);
        const int col = std::clamp(d.pos.column - 1, 0, std::max(0, block.length() - 1));
        sel.cursor.setPosition(block.position() + col);
        // Underline the offending token (up to the next space or quote).
        int end = col;
        const QString t = block.text();
        while (end < t.size() && !t[end].isSpace() && t[end] != '"' &&
               (end == col || (t[end].isLetterOrNumber() || t[end] == '_')))
            ++end;
        sel.cursor.setPosition(block.position() + std::max(end, col + 1), QTextCursor::KeepAnchor);
        sel.format.setUnderlineStyle(QTextCharFormat::WaveUnderline);
        sel.format.setUnderlineColor(Qt::red);
        sel.format.setBackground(QColor(255, 230, 230));
        marks.push_back(sel);
    }
    m_edit->setExtraSelections(marks);
    if (m_problem)
        m_status->setText(tr("Valid: nx = %1, nu = %2, np = %3, nq = %4, nc = %5")
                              .arg(m_problem->nx())
                              .arg(m_problem->nu())
                              .arg(m_problem->np())
                              .arg(m_problem->nq())
                              .arg(m_problem->nc()));
    else
        m_status->setText(tr("%n error(s)", "", static_cast<int>(m_errors.size())));
    emit validated(m_problem.has_value());
}

void ProblemEditor::goTo(int line, int column)
{
    const QTextBlock block = m_edit->document()->findBlockByNumber(std::max(0, line - 1));
    if (!block.isValid())
        return;
    QTextCursor c(block);
    c.setPosition(block.position() + std::clamp(column - 1, 0, std::max(0, block.length() - 1)));
    m_edit->setTextCursor(c);
    m_edit->setFocus();
}

} // namespace mpct::gui
