// libFuzzer harness: problem documents through the reader and, when they validate, through the
// model compiler (graph, derivatives, tapes), as `check` runs them.
#include "model/Model.h"
#include "problem/ProblemReader.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    const mpct::ReadResult r = mpct::readProblem(text, "fuzz.toml");
    if (r.problem && size < (64u << 10)) { // the corpus' sizes; larger ones are the document harness's
        try {
            mpct::Model::compile(*r.problem, "fuzz.toml");
        } catch (const mpct::CompileError&) {
        }
    }
    return 0;
}
