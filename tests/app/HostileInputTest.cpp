// Hostile input, second round: nesting and dotted keys toml11 would recurse on, documents past
// their limit, files that are not files, constants that are not finite, one range per field of a
// profile, degenerate options. Each is refused with a clear message, status 1 or 2, at once.
#include "CliSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sys/stat.h>

using namespace mpct::test;

namespace {
std::string slurp(const std::string& path)
{
    std::ifstream f(path, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}
std::string write(const std::string& name, const std::string& text)
{
    const std::string p = tmp(name);
    std::ofstream(p, std::ios::binary) << text;
    return p;
}
/// `mpctuner ARGS`, but killed after 30 s: a hang fails the test instead of stopping the suite.
Outcome bounded(const std::string& args)
{
    return shell("timeout 30 " + std::string(MPCT_BINARY_DIR) + "/app/mpctuner " + args);
}
const std::string kDevice = std::string(MPCT_SOURCE_DIR) + "/resources/devices/pvtol.fast.device.toml";
} // namespace

TEST(HostileInput, DeepNestingAndLongDottedKeysAreRefusedBeforeTomlSeesThem)
{
    const std::string pvtol = slurp(example("pvtol.toml"));
    const std::string profile = slurp(kDevice);
    const std::pair<std::string, std::string> cases[] = {
        {"z = " + std::string(7000, '[') + std::string(7000, ']'), "nested more than 32 deep"},
        {"z = " +
             [] {
                 std::string s;
                 for (int i = 0; i < 5000; ++i)
                     s += "{a=";
                 return s + "1" + std::string(5000, '}');
             }(),
         "nested more than 32 deep"},
        {[] {
             std::string k = "k";
             for (int i = 0; i < 100000; ++i)
                 k += ".k";
             return k + " = 1";
         }(),
         "a key with more than 32 dotted parts"},
    };
    for (const auto& [line, message] : cases) {
        // In a document, before its first table: check, study and simulate refuse it at its line.
        const std::string doc = write("nested.toml", line + "\n" + pvtol);
        for (const std::string& cmd : {"check " + doc, "study " + doc + " --trials 2 --clock model",
                                       "simulate " + doc +
                                           " --setting kappa=2,mu_d=0.5,N_pred=10,n_ctr=4,rho_f=10,"
                                           "rho_cstr=1e6,max_iter=10"}) {
            const Outcome r = bounded(cmd);
            EXPECT_EQ(r.code, 1) << cmd.substr(0, 40) << "\n" << r.out.substr(0, 300);
            EXPECT_NE(r.out.find(doc + ":1:"), std::string::npos) << r.out.substr(0, 300);
            EXPECT_NE(r.out.find(message), std::string::npos) << r.out.substr(0, 300);
        }
        // In a device profile.
        const std::string dev = write("nested.device.toml", line + "\n" + profile);
        const Outcome r = bounded("study " + example("pvtol.toml") + " --trials 2 --device " + dev);
        EXPECT_EQ(r.code, 1) << r.out.substr(0, 300);
        EXPECT_NE(r.out.find(message), std::string::npos) << r.out.substr(0, 300);
    }
}

TEST(HostileInput, ADocumentPastItsLimitIsRefusedNotTruncated)
{
    // 7 bytes over the limit, the last line being the one a truncation would cut.
    std::string text = slurp(example("pvtol.toml"));
    const std::string last = "# the end\n";
    const size_t padding = (16u << 20) + 7 - text.size() - 1 - last.size() - 1;
    text.append("#").append(std::string(padding, 'x')).append("\n").append(last);
    ASSERT_EQ(text.size(), (16u << 20) + 7);
    const std::string doc = write("big.toml", text);
    const Outcome r = bounded("check " + doc);
    EXPECT_EQ(r.code, 1) << r.out.substr(0, 300);
    EXPECT_NE(r.out.find("16777223 bytes; a problem document is at most 16 MiB"), std::string::npos)
        << r.out.substr(0, 300);
    EXPECT_NE(r.out.find(doc + ":1:1: "), std::string::npos) << "placed at the file's first place, not 0:0\n"
                                                             << r.out.substr(0, 300);
    text.resize(text.size() - 7 - last.size());
    text += last;
    ASSERT_LE(text.size(), 16u << 20);
    EXPECT_EQ(bounded("check " + write("limit.toml", text)).code, 0) << "at the limit it is read";
}

TEST(HostileInput, WhatIsNotARegularFileIsRefusedAtOnce)
{
    const std::string fifo = tmp("fifo");
    std::filesystem::remove(fifo);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const std::string zero = tmp("zero.json");
    std::filesystem::remove(zero);
    std::filesystem::create_symlink("/dev/zero", zero);
    const std::string dir = tmp("a-directory");
    std::filesystem::create_directories(dir);
    const std::pair<std::string, std::string> cases[] = {
        {"check " + fifo, "is a FIFO"},
        {"list " + fifo, "is a FIFO"},
        {"resume " + fifo, "is a FIFO"},
        {"export " + fifo + " --best --format json", "is a FIFO"},
        {"simulate --from " + fifo, "is a FIFO"},
        {"simulate --from " + zero, "is a device"},
        {"check " + zero, "is a device"},
        {"study " + fifo, "is a FIFO"},
        {"study " + example("pvtol.toml") + " --trials 2 --device " + fifo, "is a FIFO"},
        {"calibrate " + example("pvtol.toml") + " --from-times " + zero, "is a device"},
        {"check " + dir, "is a directory"},
    };
    for (const auto& [cmd, message] : cases) {
        const Outcome r = bounded(cmd);
        EXPECT_EQ(r.code, 1) << cmd << "\n" << r.out;
        EXPECT_NE(r.out.find(message), std::string::npos) << cmd << "\n" << r.out;
    }
    // A document, a device profile and a solve-time CSV are refused at their file's first place.
    for (const std::string& cmd : {"check " + fifo, "study " + example("pvtol.toml") + " --trials 2 --device " + fifo,
                                   "calibrate " + example("pvtol.toml") + " --from-times " + zero,
                                   "study " + example("pvtol.toml") + " --trials 2 --device " + tmp("missing.toml")}) {
        const Outcome r = bounded(cmd);
        EXPECT_NE(r.out.find(":1:1: "), std::string::npos) << cmd << "\n" << r.out;
    }
}

TEST(HostileInput, ConstantsThatAreNotFiniteAreRefusedWhereTheyAre)
{
    std::string text = slurp(example("pvtol.toml"));
    text.replace(text.find("[let]\n"), 6,
                 "[let]\nk1 = \"asin(2)\"\nk2 = \"(-8)^(1/3)\"\nk3 = \"1e300*1e300\"\nk4 = \"exp(1000)\"\n"
                 "k5 = \"9^9^9\"\nk6 = \"2^1000000000\"\nk7 = \"10^(10^10)\"\nk8 = \"y/0\"\n");
    const std::string doc = write("constants.toml", text);
    const Outcome r = bounded("check " + doc);
    EXPECT_EQ(r.code, 1);
    // The lines after [let], each at the operation whose value is not finite.
    const int let =
        static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(text.find("[let]")), '\n')) + 1;
    const std::pair<const char*, int> where[] = {{"k1", 7}, {"k2", 11}, {"k3", 12}, {"k4", 7},
                                                 {"k5", 8}, {"k6", 8},  {"k7", 9},  {"k8", 8}};
    for (size_t i = 0; i < std::size(where); ++i) {
        std::string expect = doc;
        expect.append(":").append(std::to_string(let + 1 + static_cast<int>(i))).append(":");
        expect.append(std::to_string(where[i].second)).append(": let.").append(where[i].first);
        expect.append(": this constant evaluates to ");
        EXPECT_NE(r.out.find(expect), std::string::npos) << expect << "\n" << r.out;
    }
}

TEST(HostileInput, EveryProfileFieldHasOneRangeFromTheFileToTheProject)
{
    const std::string profile = slurp(kDevice);
    auto with = [&](const std::string& key, const std::string& value) {
        std::string t = profile;
        const size_t at = t.find("\n" + key + " = ");
        EXPECT_NE(at, std::string::npos) << key;
        const size_t end = t.find('\n', at + 1);
        t.replace(at + 1, end - at - 1, key + " = " + value);
        return t;
    };
    // Outside the range: refused by the reader, at its place, with the range every reader uses.
    const std::string bad = write("coverage2.device.toml", with("coverage", "2"));
    Outcome r = bounded("study " + example("pvtol.toml") + " --trials 2 --device " + bad);
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_NE(r.out.find("validation.coverage: must be in [0, 1], got 2"), std::string::npos) << r.out;
    const std::string cost = write("cost.device.toml", with("per_solve", "1000.5"));
    r = bounded("study " + example("pvtol.toml") + " --trials 2 --device " + cost);
    EXPECT_NE(r.out.find("costs.per_solve: must be a time in [0, 1000] s, got 1000.5"), std::string::npos) << r.out;
    // At the edges of every range: the study runs, and every command reads its project after.
    std::string edge = with("coverage", "1");
    {
        const size_t at = edge.find("\nmargin = ");
        edge.replace(at + 1, edge.find('\n', at + 1) - at - 1, "margin = 1000");
    }
    const std::string ok = write("edge.device.toml", edge);
    const std::string project = tmp("edge.mpcproj");
    removeProject(project);
    r = bounded("study " + example("pvtol.toml") + " --trials 2 --batches 2 --batch-size 2 --device " + ok +
                " --project " + project);
    ASSERT_EQ(r.code, 0) << r.out;
    for (const std::string& cmd : {"list " + project, "resume " + project, "export " + project + " --format csv"})
        EXPECT_EQ(bounded(cmd).code, 0) << cmd;
}

TEST(HostileInput, AnAlphaPrecisionTheSearchCannotMeetIsRefused)
{
    const Outcome r = bounded("study " + example("pvtol.toml") + " --eps 1e-12 --alpha-search front --clock model");
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("eps (--eps) must be in [0.001, 1)"), std::string::npos) << r.out;
}

namespace {
/// `doc` with the line `key = ...` replaced by `key = value`.
std::string with(std::string doc, const std::string& key, const std::string& value)
{
    const size_t at = doc.find("\n" + key + " = ");
    const size_t end = doc.find('\n', at + 1);
    return doc.replace(at + 1, end - at - 1, key + " = " + value);
}
/// True when `out` holds a byte a terminal acts on (C0 but line break and tab, DEL, a C1 control
/// in UTF-8) or a bidirectional control.
bool actsOnATerminal(const std::string& out)
{
    for (size_t i = 0; i < out.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(out[i]);
        if ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7f)
            return true;
        if (c == 0xc2 && i + 1 < out.size() && static_cast<unsigned char>(out[i + 1]) >= 0x80 &&
            static_cast<unsigned char>(out[i + 1]) <= 0x9f)
            return true;
        if (out.compare(i, 3, "\xe2\x80\xae") == 0 || out.compare(i, 3, "\xe2\x81\xa6") == 0)
            return true;
    }
    return false;
}
} // namespace

TEST(HostileInput, TextThatWouldActOnATerminalIsPrintedEscaped)
{
    // ESC ] 0 ; owned BEL retitles a terminal, ESC [ 2 J clears it, ESC [ 8 m hides what follows;
    // U+202E reverses it; a CR and a NUL for good measure. In the name, a constraint's name, a
    // device profile's name and an unknown key.
    const std::string hostile = "\\u001b]0;owned\\u0007\\u001b[2J\\u001b[8m\\u202e\\r\\u0000x";
    std::string doc = with(slurp(example("pvtol.toml")), "name", "\"" + hostile + "\"");
    doc = doc.replace(doc.find("thetadot_upper ="), 14, "\"t" + hostile + "\"");
    const std::string file = write("hostile.toml", doc);
    const std::string project = tmp("hostile.mpcproj");
    removeProject(project);
    for (const std::string& cmd :
         {"check " + file,
          "study " + file + " --trials 2 --batches 1 --batch-size 2 --clock model --project " + project,
          "list " + project}) {
        const Outcome o = bounded(cmd);
        EXPECT_EQ(o.code, 0) << cmd << "\n" << o.out;
        EXPECT_FALSE(actsOnATerminal(o.out)) << cmd << "\n" << o.out;
        EXPECT_NE(o.out.find("\\x1b]0;owned\\x07\\x1b[2J\\x1b[8m\\u202e\\x0d\\x00x"), std::string::npos) << cmd << "\n"
                                                                                                         << o.out;
    }
    // In an unknown key: the error names it, escaped.
    const Outcome key =
        bounded("check " + write("key.toml", "\"k" + hostile + "\" = 1\n" + slurp(example("pvtol.toml"))));
    EXPECT_EQ(key.code, 1) << key.out;
    EXPECT_FALSE(actsOnATerminal(key.out)) << key.out;
    EXPECT_NE(key.out.find("unknown key"), std::string::npos) << key.out;
    // In a device profile's name: study reports it.
    const Outcome device =
        bounded("study " + example("pvtol.toml") + " --trials 2 --batches 1 --batch-size 2 --device " +
                write("hostile.device.toml", with(slurp(kDevice), "name", "\"" + hostile + "\"")));
    EXPECT_EQ(device.code, 0) << device.out;
    EXPECT_FALSE(actsOnATerminal(device.out)) << device.out;
    EXPECT_NE(device.out.find("\\x1b]0;owned"), std::string::npos) << device.out;
}
