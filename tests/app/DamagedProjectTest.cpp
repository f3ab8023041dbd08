// Project files damaged the ways an unlucky user or an attacker would (a payload edited or
// garbled, a table dropped, a problem text replaced, absurd sizes, a truncated file, a kill
// while the file is being created): resume, export and list refuse each with a message naming
// the file, the table and the row, exit with status 1, and leave the file exactly as it was,
// with no journal files beside it.
#include "CliSupport.h"

#include <sqlite3.h>

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdint>
#include <fcntl.h>
#include <fstream>
#include <spawn.h>
#include <sstream>
#include <thread>

using namespace mpct::test;

namespace {

std::string slurp(const std::string& path)
{
    std::ifstream f(path, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

/// ProjectStore::hashText (fnv1a64, 16 hex digits), to edit a problem text together with its hash.
std::string fnv(const std::string& text)
{
    std::uint64_t h = 0xCBF29CE484222325ull;
    for (unsigned char c : text)
        h = (h ^ c) * 0x100000001B3ull;
    char b[17];
    std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
    return b;
}

bool exists(const std::string& p) { return std::filesystem::exists(p); }

/// Runs `sql` on `path` and leaves it a single file (no write-ahead log).
void edit(const std::string& path, const std::string& sql)
{
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    char* err = nullptr;
    ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err), SQLITE_OK) << (err ? err : "") << " in " << sql;
    sqlite3_exec(db, "PRAGMA journal_mode = DELETE", nullptr, nullptr, nullptr);
    sqlite3_close(db);
}

/// A finished small study (model clock, fast solver) with trajectories, as a single file.
std::string goodProject()
{
    const std::string p = tmp("good.mpcproj");
    removeProject(p);
    const Outcome r = run("study " + example("pvtol.toml") +
                          " --trials 12 --batches 3 --batch-size 2 --clock model --solver fast "
                          "--alpha-search admissible --seed 2 --project " +
                          p);
    EXPECT_EQ(r.code, 0) << r.out;
    edit(p, "SELECT 1");
    return p;
}

/// `command` (with the project's path at {}) on `path` is refused: status 1, the message, the
/// file unchanged, no journal left beside it.
void expectRefused(const std::string& path, const std::string& command, const std::string& message,
                   const std::string& what)
{
    const std::string before = fnv(slurp(path));
    std::string cmd = command;
    cmd.replace(cmd.find("{}"), 2, path);
    const Outcome r = run(cmd);
    EXPECT_EQ(r.code, 1) << what << ": " << cmd << "\n" << r.out;
    EXPECT_NE(r.out.find(path + ": "), std::string::npos) << what << ": the message names the file\n" << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << what << ": " << cmd << "\n" << r.out;
    EXPECT_TRUE(fnv(slurp(path)) == before) << what << ": " << cmd << " modified the file";
    EXPECT_FALSE(exists(path + "-wal")) << what << ": " << cmd << " left a -wal";
    EXPECT_FALSE(exists(path + "-shm")) << what << ": " << cmd << " left a -shm";
}

} // namespace

TEST(DamagedProject, EveryDamageIsRefusedNamingTheTableAndTheRow)
{
    const std::string good = goodProject();
    ASSERT_FALSE(exists(good + "-wal"));
    std::string x32 = "[";
    for (int i = 0; i < 32; ++i) {
        if (i)
            x32 += ",";
        x32 += std::to_string(i);
    }
    x32 += "]";
    const std::string pvtol = slurp(example("pvtol.toml"));
    const std::string nested = std::string(5000, '(') + "y" + std::string(5000, ')');
    std::string deepText = pvtol;
    deepText.replace(deepText.find("stage = \""), 9, "stage = \"" + nested + " + ");
    std::string oneState = pvtol; // a problem that no longer matches the stored scenarios
    oneState.replace(oneState.find("x = ["), 5, "x = [\"extra\", ");
    oneState.replace(oneState.find("[ode]\n"), 6, "[ode]\nextra = \"0\"\n");
    oneState.replace(oneState.find("[scenario.x0]\n"), 14, "[scenario.x0]\nextra = 0\n");
    const std::string deepArrays = "z = " + std::string(7000, '[') + std::string(7000, ']') + "\n" + pvtol;
    const std::string hugeText = pvtol + "#" + std::string(20u << 20, 'x') + "\n";
    std::string finerTau = pvtol; // a consistent edit: valid, its hash right, its study impossible
    finerTau.replace(finerTau.find("tau = 0.02"), 10, "tau = 0.0001");
    auto quote = [](const std::string& s) {
        std::string q = "'";
        for (char c : s)
            q += c == '\'' ? std::string("''") : std::string(1, c);
        return q + "'";
    };
    struct Damage {
        const char* name;
        std::string sql;
        std::string message;     ///< what resume says
        bool exportReads = true; ///< export --best reads what is damaged
    } damages[] = {
        {"32 states", "UPDATE scenarios SET x0 = '" + x32 + "' WHERE batch = 0 AND idx = 0",
         "table scenarios, study 1, batch 0, idx 0: x0 has 32 values, the problem has 6 states"},
        {"1 state", "UPDATE scenarios SET x0 = '[1]' WHERE batch = 1 AND idx = 1",
         "table scenarios, study 1, batch 1, idx 1: x0 has 1 values"},
        {"text replaced", "UPDATE problems SET text = text || ' # edited'",
         "table problems, id 1: the text does not match its hash"},
        {"problem of another shape",
         "UPDATE problems SET text = " + quote(oneState) + ", hash = '" + fnv(oneState) + "'",
         "table scenarios, study 1, batch 0, idx 0: x0 has 6 values, the problem has 7 states"},
        {"5000 nested parentheses",
         "UPDATE problems SET text = " + quote(deepText) + ", hash = '" + fnv(deepText) + "'",
         "table problems, id 1: the stored problem does not validate"},
        {"garbled candidate", "UPDATE candidates SET data = '{\"index\": 0, ' WHERE idx = 0",
         "table candidates, study 1, idx 0: data: not valid JSON"},
        {"unknown certification", "UPDATE studies SET options = json_set(options, '$.certification', 'lenient')",
         "table studies, id 1: options.certification: unknown certification bound 'lenient'"},
        {"a billion trials", "UPDATE studies SET options = json_set(options, '$.trials', 1000000000)",
         "table studies, id 1: options: trials (--trials) must be in [1, 1000000]"},
        {"a billion batches", "UPDATE studies SET options = json_set(options, '$.batches', 1000000000)",
         "table studies, id 1: options: batches (--batches) must be in [1, 100000]"},
        {"N_pred out of range", "UPDATE candidates SET data = json_set(data, '$.pi.N_pred', -2147483648) WHERE idx = 0",
         "table candidates, study 1, idx 0: data.pi: setting: N_pred must be >= 1"},
        {"alpha out of range", "UPDATE candidates SET data = json_set(data, '$.alpha_hat', 1e308) WHERE idx = 1",
         "table candidates, study 1, idx 1: data.alpha_hat: 1e+308 is out of range [0, 1]"},
        {"garbled outcomes", "UPDATE evaluations SET outcomes = '[{\"rt\": 1}]' WHERE seq = 1",
         "table evaluations, study 1, seq 1: outcomes[0].rt: expected true or false", false},
        {"evaluation of a batch the study does not have", "UPDATE evaluations SET batch = 7 WHERE seq = 2",
         "table evaluations, study 1, seq 2: batch 7 of 3", false},
        {"dropped table", "DROP TABLE exclusions", "is damaged: its table 'exclusions' is missing"},
        {"dropped column", "ALTER TABLE candidates DROP COLUMN cost",
         "is damaged: its table 'candidates' has no column 'cost'"},
        {"7,000 nested arrays in the stored problem",
         "UPDATE problems SET text = " + quote(deepArrays) + ", hash = '" + fnv(deepArrays) + "'",
         "table problems, id 1: the stored problem does not validate"},
        {"a 20 MiB stored problem",
         "UPDATE problems SET text = " + quote(hugeText) + ", hash = '" + fnv(hugeText) + "'",
         "table problems, id 1: the stored problem does not validate"},
        {"an alpha precision of 1e-300", "UPDATE studies SET options = json_set(options, '$.eps', 1e-300)",
         "table studies, id 1: options: eps (--eps) must be in [0.001, 1)"},
        // values that lie, each within its type: one range per stored field, for every reader
        {"a problem edited with its hash into one its study cannot run on",
         "UPDATE problems SET text = " + quote(finerTau) + ", hash = '" + fnv(finerTau) + "'",
         "table studies, id 1: the study cannot run on its problem: the loop could never settle"},
        {"a settling time beyond any loop",
         "UPDATE evaluations SET outcomes = json_set(outcomes, '$[0].t_settle', 1e308) WHERE seq = 1",
         "table evaluations, study 1, seq 1: t_settle ", false},
        {"a negative settling time",
         "UPDATE evaluations SET outcomes = json_set(outcomes, '$[0].t_settle', -5) WHERE seq = 1",
         "table evaluations, study 1, seq 1: t_settle -5", false},
    };
    for (const Damage& d : damages) {
        const std::string p = tmp("damaged.mpcproj");
        removeProject(p);
        std::filesystem::copy_file(good, p);
        edit(p, d.sql);
        expectRefused(p, "resume {}", d.message, d.name);
        if (d.exportReads) {
            expectRefused(p, "export {} --best --format json", d.message, d.name);
            expectRefused(p, "list {}", d.message, d.name);
        }
        if (std::string(d.name) == "dropped column") { // found by the statement that needs it, before
            expectRefused(p, "recertify {} --candidate 0", d.message, d.name);
            expectRefused(p, "simulate --from {}", d.message, d.name);
        }
    }
}

TEST(DamagedProject, ATruncatedFileIsRefused)
{
    const std::string good = goodProject();
    const std::string bytes = slurp(good);
    const std::string p = tmp("truncated.mpcproj");
    for (size_t cut : {size_t{1}, size_t{4096}}) {
        removeProject(p);
        std::ofstream(p, std::ios::binary) << bytes.substr(0, bytes.size() - cut);
        expectRefused(p, "resume {}", "is corrupted (truncated", "cut by " + std::to_string(cut));
        expectRefused(p, "list {}", "is corrupted (truncated", "cut by " + std::to_string(cut));
    }
}

TEST(DamagedProject, AKillWhileTheFileIsCreatedLeavesNoHalfProject)
{
    // Killed at any instant of its first milliseconds, `study --project` leaves either no file
    // or a complete project that the next `study --project` takes, and nothing beside it: the
    // empty project is written to an unnamed file and linked into place whole.
    const std::string exe = std::string(MPCT_BINARY_DIR) + "/app/mpctuner";
    const std::string p = tmp("killed.mpcproj");
    int complete = 0, none = 0;
    for (int i = 0; i < 24; ++i) {
        removeProject(p);
        std::vector<std::string> argv{exe,
                                      "study",
                                      example("pvtol.toml"),
                                      "--trials",
                                      "4",
                                      "--batches",
                                      "2",
                                      "--batch-size",
                                      "2",
                                      "--clock",
                                      "model",
                                      "--solver",
                                      "fast",
                                      "--project",
                                      p};
        std::vector<char*> cargv;
        for (auto& a : argv)
            cargv.push_back(a.data());
        cargv.push_back(nullptr);
        posix_spawn_file_actions_t fa;
        posix_spawn_file_actions_init(&fa);
        posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
        posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
        pid_t pid = 0;
        ASSERT_EQ(posix_spawn(&pid, exe.c_str(), &fa, nullptr, cargv.data(), environ), 0);
        posix_spawn_file_actions_destroy(&fa);
        // Half the kills come 0 to 44 ms after the start (before the file can be there), the others
        // once the file (or a temporary sibling) is seen, at once or a few ms later.
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
        if (i % 2 == 0)
            std::this_thread::sleep_for(std::chrono::milliseconds(4 * (i / 2)));
        while (i % 2 == 1 && std::chrono::steady_clock::now() < deadline) {
            bool seen = exists(p);
            for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(p).parent_path()))
                seen = seen || e.path().filename().string().find("killed.mpcproj.creating") == 0;
            if (seen)
                break;
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        }
        std::this_thread::sleep_for(std::chrono::microseconds(400 * (i % 8)));
        ::kill(pid, SIGKILL);
        int status = 0;
        ::waitpid(pid, &status, 0);
        for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(p).parent_path()))
            EXPECT_EQ(e.path().filename().string().find("killed.mpcproj.creating"), std::string::npos)
                << "kill " << i << " left " << e.path();
        EXPECT_FALSE(exists(p + "-journal")) << "kill " << i;
        if (!exists(p)) {
            ++none;
        } else {
            const Outcome l = run("list " + p);
            EXPECT_EQ(l.code, 0) << "killed project " << i << " is refused: " << l.out;
            ++complete;
        }
        const Outcome again = run("study " + example("pvtol.toml") +
                                  " --trials 2 --batches 1 --batch-size 1 --clock model --solver fast --project " + p);
        EXPECT_EQ(again.code, 0) << "after kill " << i << ": " << again.out;
        // What the killed process left beside the project is gone with the next that writes it.
        for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(p).parent_path()))
            EXPECT_NE(e.path().filename().string().find("killed.mpcproj.creating"), 0u)
                << "after kill " << i << ": " << e.path() << " is left";
    }
    EXPECT_GT(complete + none, 0);
}
