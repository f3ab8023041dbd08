#pragma once
/// \file CodeEditor.h
/// The problem editor's text: a plain-text editor with line numbers in a gutter, since every
/// error it lists cites a line (FILE:LINE:COL).

#include <QPlainTextEdit>

namespace mpct::gui {

class CodeEditor : public QPlainTextEdit {
    Q_OBJECT
public:
    explicit CodeEditor(QWidget* parent = nullptr);
    /// The gutter's width: room for the largest line number and a margin.
    int gutterWidth() const;
    QWidget* gutter() const { return m_gutter; }

protected:
    void resizeEvent(QResizeEvent* e) override;

private:
    friend class Gutter;
    void paintGutter(QPaintEvent* e);
    void updateGutter(const QRect& rect, int dy);
    QWidget* m_gutter;
};

} // namespace mpct::gui
