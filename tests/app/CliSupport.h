#pragma once
// Running the real `mpctuner` binary from a test, and files of the running test's own.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

namespace mpct::test {

struct Outcome {
    int code = -1;
    std::string out; ///< stdout and stderr together
};

/// A shell command line, its standard error with its output.
inline Outcome shell(const std::string& command)
{
    const std::string cmd = command + " 2>&1";
    Outcome r;
    FILE* p = ::popen(cmd.c_str(), "r");
    if (!p)
        return r;
    std::array<char, 4096> buf{};
    size_t n;
    while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0)
        r.out.append(buf.data(), n);
    const int status = ::pclose(p);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

/// `mpctuner ARGS`.
inline Outcome run(const std::string& args) { return shell(std::string(MPCT_BINARY_DIR) + "/app/mpctuner " + args); }

inline nlohmann::json readJson(const std::string& path)
{
    std::ifstream f(path);
    return nlohmann::json::parse(f);
}

/// Evaluations in `project` so far, read while a study may be writing it (WAL allows that).
inline int storedEvaluations(const std::string& project)
{
    sqlite3* db = nullptr;
    int n = 0;
    if (sqlite3_open_v2(project.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
        sqlite3_stmt* q = nullptr;
        if (sqlite3_prepare_v2(db, "SELECT COUNT(*) FROM evaluations", -1, &q, nullptr) == SQLITE_OK &&
            sqlite3_step(q) == SQLITE_ROW)
            n = sqlite3_column_int(q, 0);
        sqlite3_finalize(q);
    }
    sqlite3_close(db);
    return n;
}

/// A project file and its WAL companions.
inline void removeProject(const std::string& p)
{
    for (const char* ext : {"", "-wal", "-shm"})
        std::filesystem::remove(p + ext);
}

inline std::string example(const char* name) { return std::string(MPCT_SOURCE_DIR) + "/resources/examples/" + name; }

/// A file in a directory of the running test's own: ctest -j runs tests side by side.
inline std::string tmp(const std::string& name)
{
    const std::string dir =
        std::string(MPCT_BINARY_DIR) + "/tests/cli/" + ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::create_directories(dir);
    return dir + "/" + name;
}

} // namespace mpct::test
