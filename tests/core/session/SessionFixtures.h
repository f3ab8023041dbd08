#pragma once
// What the session tests share: a project path with nothing at it yet, and a PVTOL study small
// enough to run in a blink (the model clock, the paper's window).
#include "../TestProblems.h"
#include "design/StudyOptions.h"

#include <cstdint>
#include <filesystem>
#include <string>

namespace mpct::test {

/// tests/session_tmp/`name` in the build tree, its file and journals removed.
inline std::string freshProjectPath(const std::string& name)
{
    const std::string dir = std::string(MPCT_BINARY_DIR) + "/tests/session_tmp";
    std::filesystem::create_directories(dir);
    const std::string path = dir + "/" + name;
    for (const char* ext : {"", "-wal", "-shm"})
        std::filesystem::remove(path + ext);
    return path;
}

/// The defaults at the given sizes and seed, under the model clock and the paper's window.
inline StudyOptions smallStudy(int trials, int batches, int batchSize, std::uint64_t seed)
{
    StudyOptions o = recommendedStudyOptions();
    o.nTrials = trials;
    o.nBatches = batches;
    o.batchSize = batchSize;
    o.seed = seed;
    o.eval.clock = ClockKind::Model;
    o.eval.sim.horizon = Horizon::Window;
    return o;
}

} // namespace mpct::test
