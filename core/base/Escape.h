#pragma once
/// \file Escape.h
/// Text from a document, a project file or a device profile that reaches a generated file goes
/// through one of these, one per target language, and through nothing else: a problem's name can
/// hold "*/", a newline and C code, a profile's name markup, a cell a formula.

#include <string>
#include <string_view>

namespace mpct {

/// Text that may stand inside a C comment (/* ... */, or after //): letters, digits, spaces and
/// punctuation that cannot end, nest or splice a comment stay; valid UTF-8 beyond ASCII stays;
/// every other byte ('*', '/', '\\', '?', control characters, invalid UTF-8) is written as
/// \xHH (a backslash followed by x, never by a newline). One line.
std::string cCommentText(std::string_view text);

/// A C string literal with its quotes: printable ASCII but '"', '\\' and '?' as themselves, those
/// three escaped, every other byte as a three-digit octal escape (no trigraph, no hex greed).
std::string cStringLiteral(std::string_view text);

/// Markdown: the text as an inline code span, whose content is shown literally (no emphasis,
/// links or HTML): backticks longer than any run inside it, line breaks and control characters
/// as spaces.
std::string markdownCode(std::string_view text);

/// A CSV cell (RFC 4180): quoted when it holds a comma, a quote or a line break, quotes doubled;
/// a cell a spreadsheet would run as a formula (starting with =, +, -, @, tab or CR) gets a
/// leading apostrophe.
std::string csvCell(std::string_view text);

/// A TOML basic string with its quotes: ", \\ and control characters escaped (\uXXXX), invalid
/// UTF-8 as U+FFFD.
std::string tomlString(std::string_view text);

/// The length of the valid UTF-8 sequence at the start of `s`, 0 if there is none (a lone or
/// overlong lead byte, a surrogate, beyond U+10FFFF, cut short).
size_t utf8SequenceLength(std::string_view s);

} // namespace mpct
