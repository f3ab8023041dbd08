#pragma once
// Running the real `mpctuner` binary from a test, and files of the running test's own.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/wait.h>

namespace mpct::test {

struct Outcome {
    int code = -1;
    std::string out; ///< stdout and stderr together
};

inline Outcome run(const std::string& args)
{
    const std::string cmd = std::string(MPCT_BINARY_DIR) + "/app/mpctuner " + args + " 2>&1";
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
