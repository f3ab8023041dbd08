#pragma once
/// \file ProblemHighlighter.h
/// Syntax colours for problem documents: sections, keys, strings, numbers, comments, and the
/// functions of the expression language inside strings.

#include <QRegularExpression>
#include <QSyntaxHighlighter>

namespace mpct::gui {

class ProblemHighlighter : public QSyntaxHighlighter {
    Q_OBJECT
public:
    explicit ProblemHighlighter(QTextDocument* doc);

protected:
    void highlightBlock(const QString& text) override;

private:
    struct Rule {
        QRegularExpression pattern;
        QTextCharFormat format;
    };
    QVector<Rule> m_rules;
};

} // namespace mpct::gui
