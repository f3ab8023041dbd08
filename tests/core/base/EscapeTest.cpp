// The escapes of generated files, by hand: what stays, what is escaped, and that nothing hostile
// survives in a form its language would act on.
#include "base/Escape.h"

#include <gtest/gtest.h>

using namespace mpct;

TEST(Escape, CCommentTextCannotEndNestOrSpliceAComment)
{
    EXPECT_EQ(cCommentText("PVTOL (paper, Sec. V)"), "PVTOL (paper, Sec. V)");
    EXPECT_EQ(cCommentText("a */ b"), "a \\x2a\\x2f b");
    EXPECT_EQ(cCommentText("/* // ?\?/"), "\\x2f\\x2a \\x2f\\x2f \\x3f\\x3f\\x2f");
    EXPECT_EQ(cCommentText("line\nnext\\"), "line\\x0anext\\x5c");
    EXPECT_EQ(cCommentText(std::string("nul\0end", 7)), "nul\\x00end");
    EXPECT_EQ(cCommentText("caf\xc3\xa9"), "caf\\u00e9");      // beyond ASCII, a code point in ASCII
    EXPECT_EQ(cCommentText("bad\xc3(\xff"), "bad\\xc3(\\xff"); // invalid bytes do not
    for (const char* hostile : {"*/", "a*/b", "\n#define X", "\\\n", "?\?/\n"}) {
        const std::string out = cCommentText(hostile);
        EXPECT_EQ(out.find("*/"), std::string::npos) << hostile;
        EXPECT_EQ(out.find('\n'), std::string::npos) << hostile;
        EXPECT_EQ(out.find("??"), std::string::npos) << hostile;
    }
}

TEST(Escape, CStringLiteral)
{
    EXPECT_EQ(cStringLiteral("fast"), "\"fast\"");
    EXPECT_EQ(cStringLiteral("a\"b\\c?"), "\"a\\\"b\\\\c\\?\"");
    EXPECT_EQ(cStringLiteral(std::string("\n\0\x01\xff", 4)), "\"\\012\\000\\001\\377\"");
    EXPECT_EQ(cStringLiteral("?\?="), "\"\\?\\?=\"") << "no trigraph";
}

TEST(Escape, MarkdownCodeShowsTextLiterally)
{
    EXPECT_EQ(markdownCode("uniform(-0.8*pi, 0.8*pi)"), "`uniform(-0.8*pi, 0.8*pi)`");
    EXPECT_EQ(markdownCode("a `b` c"), "``a `b` c``");
    EXPECT_EQ(markdownCode("`x"), "`` `x ``");
    EXPECT_EQ(markdownCode("two\nlines <b>"), "`two lines <b>`");
    EXPECT_EQ(markdownCode("bad\xff"), "`bad\xef\xbf\xbd`");
}

TEST(Escape, CsvCellsAreQuotedAndNeverFormulas)
{
    EXPECT_EQ(csvCell("theta"), "theta");
    EXPECT_EQ(csvCell("a,b"), "\"a,b\"");
    EXPECT_EQ(csvCell("say \"hi\""), "\"say \"\"hi\"\"\"");
    EXPECT_EQ(csvCell("=cmd|' /C calc'!A0"), "'=cmd|' /C calc'!A0");
    EXPECT_EQ(csvCell("+1"), "'+1");
    EXPECT_EQ(csvCell("-2,3"), "\"'-2,3\"");
    EXPECT_EQ(csvCell("@SUM(A1)"), "'@SUM(A1)");
}

TEST(Escape, TomlStringsRoundTripAnyText)
{
    EXPECT_EQ(tomlString("PVTOL"), "\"PVTOL\"");
    EXPECT_EQ(tomlString("a\"b\\c\nd\te"), "\"a\\\"b\\\\c\\nd\\te\"");
    EXPECT_EQ(tomlString(std::string("\0\x1f\x7f", 3)), "\"\\u0000\\u001f\\u007f\"");
    EXPECT_EQ(tomlString("caf\xc3\xa9 \xc3"), "\"caf\xc3\xa9 \\ufffd\"");
}

namespace {
/// One text of each class of character a name may hold, as UTF-8.
struct Class {
    const char* what;
    std::string text;
    unsigned codePoint; ///< 0: not one code point
};
const Class kClasses[] = {
    {"ESC (C0 control)", "\x1b", 0x1b},
    {"BEL", "\x07", 0x07},
    {"CR", "\r", 0x0d},
    {"NUL", std::string(1, '\0'), 0},
    {"DEL", "\x7f", 0x7f},
    {"C1 control (NEL)", "\xc2\x85", 0x85},
    {"C1 control (CSI)", "\xc2\x9b", 0x9b},
    {"right-to-left override U+202E", "\xe2\x80\xae", 0x202e},
    {"left-to-right embedding U+202A", "\xe2\x80\xaa", 0x202a},
    {"first strong isolate U+2068", "\xe2\x81\xa8", 0x2068},
    {"left-to-right isolate U+2066", "\xe2\x81\xa6", 0x2066},
    {"pop directional isolate U+2069", "\xe2\x81\xa9", 0x2069},
    {"right-to-left mark U+200F", "\xe2\x80\x8f", 0x200f},
    {"Arabic letter mark U+061C", "\xd8\x9c", 0x061c},
    {"zero-width space U+200B", "\xe2\x80\x8b", 0x200b},
    {"zero-width joiner U+200D", "\xe2\x80\x8d", 0x200d},
    {"byte order mark U+FEFF", "\xef\xbb\xbf", 0xfeff},
    {"line separator U+2028", "\xe2\x80\xa8", 0x2028},
    {"paragraph separator U+2029", "\xe2\x80\xa9", 0x2029},
    {"interlinear annotation U+FFF9", "\xef\xbf\xb9", 0xfff9},
};
} // namespace

TEST(Escape, EveryClassOfControlAndBidirectionalCharacterIsEscapedWhereAReaderOrACompilerMeetsIt)
{
    for (const Class& c : kClasses) {
        const std::string name = "a" + c.text + "b";
        // C: ASCII only, in comments and in string literals
        for (const std::string& out : {cCommentText(name), cStringLiteral(name)})
            for (char ch : out)
                EXPECT_TRUE(ch >= 0x20 && ch < 0x7f) << c.what << ": " << out;
        // terminals, logs and labels: nothing of it stays raw
        const std::string shown = printable(name);
        EXPECT_EQ(shown.find(c.text), std::string::npos) << c.what;
        for (char ch : shown)
            EXPECT_TRUE(ch >= 0x20 && ch < 0x7f) << c.what << ": " << shown;
        EXPECT_EQ(shown.front(), 'a');
        EXPECT_EQ(shown.back(), 'b');
        // Markdown's code span shows it, escaped, or as a space (a control character)
        EXPECT_EQ(markdownCode(name).find(c.text), std::string::npos) << c.what;
        if (c.codePoint)
            EXPECT_TRUE(invisibleCodePoint(c.codePoint)) << c.what;
    }
    EXPECT_EQ(printable("\x1b]0;owned\x07\x1b[2J\x1b[8m"), "\\x1b]0;owned\\x07\\x1b[2J\\x1b[8m");
    EXPECT_EQ(printable("a\xe2\x80\xae"
                        "b"),
              "a\\u202eb");
    EXPECT_EQ(printable("caf\xc3\xa9 \xce\xb8 line\nnext\ttab"), "caf\xc3\xa9 \xce\xb8 line\nnext\ttab")
        << "letters beyond ASCII, a line break and a tab stay";
    EXPECT_EQ(printable("bad\xc3(\xff"), "bad\\xc3(\\xff");
    EXPECT_EQ(cCommentText("a\xe2\x80\xae"
                           "b"),
              "a\\u202eb");
    EXPECT_EQ(cCommentText("\xf0\x9f\x98\x80"), "\\U0001f600");
    EXPECT_FALSE(invisibleCodePoint(0xe9));
    EXPECT_FALSE(invisibleCodePoint(0x3b8));
}
