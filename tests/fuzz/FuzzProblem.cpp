// libFuzzer harness: problem documents through the reader and, when they validate (and are
// small enough to keep the harness fast), through the symbolic compiler.
#include "model/Model.h"
#include "problem/ProblemReader.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    const mpct::ReadResult r = mpct::readProblem(text, "fuzz.toml");
    if (r.problem && size < 4096) {
        try {
            mpct::Model::compile(*r.problem, "fuzz.toml");
        } catch (const mpct::CompileError&) {
        }
    }
    return 0;
}
