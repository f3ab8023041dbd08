#include "ProblemHighlighter.h"

#include "session/Documents.h"

namespace mpct::gui {

ProblemHighlighter::ProblemHighlighter(QTextDocument* doc) : QSyntaxHighlighter(doc)
{
    auto fmt = [](const QColor& c, bool bold = false, bool italic = false) {
        QTextCharFormat f;
        f.setForeground(c);
        if (bold)
            f.setFontWeight(QFont::Bold);
        f.setFontItalic(italic);
        return f;
    };
    m_rules.push_back({QRegularExpression(R"(^\s*[A-Za-z_][A-Za-z0-9_]*(?=\s*=))"), fmt(QColor(0x1f, 0x4e, 0x99))});
    m_rules.push_back({QRegularExpression(R"("[^"]*"|'[^']*')"), fmt(QColor(0x2e, 0x7d, 0x32))});
    m_rules.push_back({QRegularExpression(R"(\b[-+]?\d+(\.\d*)?([eE][-+]?\d+)?\b)"), fmt(QColor(0x8e, 0x44, 0xad))});
    QStringList fns;
    for (const std::string& w : languageWords())
        fns << QString::fromStdString(w);
    m_rules.push_back({QRegularExpression("\\b(" + fns.join('|') + ")\\b"), fmt(QColor(0xb3, 0x5c, 0x00), true)});
    m_rules.push_back({QRegularExpression(R"(^\s*\[[^\]]*\])"), fmt(QColor(0x80, 0x00, 0x40), true)});
    m_rules.push_back({QRegularExpression(R"(#.*$)"), fmt(QColor(0x75, 0x75, 0x75), false, true)});
}

void ProblemHighlighter::highlightBlock(const QString& text)
{
    for (const Rule& r : m_rules) {
        auto it = r.pattern.globalMatch(text);
        while (it.hasNext()) {
            auto m = it.next();
            setFormat(static_cast<int>(m.capturedStart()), static_cast<int>(m.capturedLength()), r.format);
        }
    }
}

} // namespace mpct::gui
