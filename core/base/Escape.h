#pragma once
/// \file Escape.h
/// Text from a document, a project file or a device profile that reaches a generated file goes
/// through one of these, one per target language, and through nothing else: a problem's name can
/// hold "*/", a newline and C code, a profile's name markup, a cell a formula.

#include <string>
#include <string_view>

namespace mpct {

/// Text that may stand inside a C comment (/* ... */, or after //), in ASCII: letters, digits,
/// spaces and punctuation that cannot end, nest or splice a comment stay; a code point beyond
/// ASCII is written \uXXXX (bidirectional controls could reorder the code for a reader, and GCC
/// refuses unpaired ones), every other byte ('*', '/', '\\', '?', control characters, invalid
/// UTF-8) as \xHH (a backslash followed by u or x, never by a newline). One line.
std::string cCommentText(std::string_view text);

/// A C string literal with its quotes: printable ASCII but '"', '\\' and '?' as themselves, those
/// three escaped, every other byte as a three-digit octal escape (no trigraph, no hex greed).
std::string cStringLiteral(std::string_view text);

/// Markdown: the text as an inline code span, whose content is shown literally (no emphasis,
/// links or HTML): backticks longer than any run inside it, line breaks and control characters
/// as spaces, the invisible and bidirectional controls (invisibleCodePoint) as \uXXXX.
std::string markdownCode(std::string_view text);

/// A CSV cell (RFC 4180): quoted when it holds a comma, a quote or a line break, quotes doubled;
/// a cell a spreadsheet would run as a formula (starting with =, +, -, @, tab or CR) gets a
/// leading apostrophe.
std::string csvCell(std::string_view text);

/// A TOML basic string with its quotes: ", \\ and control characters escaped (\uXXXX), invalid
/// UTF-8 as U+FFFD.
std::string tomlString(std::string_view text);

/// Text from a document, a project or a profile as a terminal, a log or a label may show it: a
/// line break and a tab stay, every other control character (ESC, BEL, CR, NUL, C1) and every
/// invisible or bidirectional control (invisibleCodePoint) is written \xHH or \uXXXX, invalid
/// UTF-8 as \xHH; the rest of UTF-8 stays. Nothing it writes can move a cursor, retitle a
/// terminal, hide text or reorder it.
std::string printable(std::string_view text);

/// True for a code point no reader should meet unseen: C0 and C1 controls, DEL, the bidirectional
/// embeddings, overrides, isolates and marks (U+202A-202E, U+2066-2069, U+200E, U+200F, U+061C),
/// zero-width characters (U+200B-200D, U+2060-2064, U+FEFF), the line and paragraph separators
/// (U+2028, U+2029) and the interlinear annotations (U+FFF9-FFFB).
bool invisibleCodePoint(unsigned codePoint);

/// The length of the valid UTF-8 sequence at the start of `s`, 0 if there is none (a lone or
/// overlong lead byte, a surrogate, beyond U+10FFFF, cut short).
size_t utf8SequenceLength(std::string_view s);
/// The code point of the valid UTF-8 sequence of `n` bytes (utf8SequenceLength) at the start of `s`.
unsigned utf8CodePoint(std::string_view s, size_t n);

} // namespace mpct
