// libFuzzer harness: project files through what list, export, resume and the workbench read
// (the header, SQLite's own checks, every payload, the checks against the problem). Refusals
// are the expected outcome; anything else (a crash, a sanitizer report) is a bug.
#include "store/StudyRecord.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const std::string path = "/tmp/mpct-fuzz-" + std::to_string(::getpid()) + ".mpcproj";
    for (const char* ext : {"", "-wal", "-shm"})
        std::remove((path + ext).c_str());
    {
        std::ofstream f(path, std::ios::binary);
        f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    try {
        auto store = mpct::ProjectStore::open(path, mpct::ProjectStore::Mode::ReadOnly);
        store->problems();
        for (const auto& s : store->studies()) {
            try {
                const mpct::StudyRecord record = mpct::loadStudy(*store, s.id);
                mpct::loadEvaluations(*store, record);
                for (const auto& c : record.candidates)
                    mpct::loadTrajectories(*store, record, c.index);
            } catch (const mpct::StoreError&) {
            }
        }
    } catch (const mpct::StoreError&) {
    }
    return 0;
}
