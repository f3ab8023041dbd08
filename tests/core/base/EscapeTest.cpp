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
    EXPECT_EQ(cCommentText("caf\xc3\xa9"), "caf\xc3\xa9");     // valid UTF-8 stays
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
