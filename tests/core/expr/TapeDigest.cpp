// Prints a digest of every compiled tape's outputs at fixed inputs, for each document given, in
// one process: TapeTest runs it in fresh processes (address-space layouts differ) and with other
// documents compiled before, and the tapes must not change.
#include "model/Model.h"
#include "problem/ProblemReader.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>

int main(int argc, char** argv)
{
    using namespace mpct;
    std::uint64_t h = 0xCBF29CE484222325ull;
    for (int a = 1; a < argc; ++a) {
        ReadResult r = readProblemFile(argv[a]);
        if (!r.problem)
            return 1;
        auto m = Model::compile(*r.problem);
        std::vector<double> in(static_cast<size_t>(m->numInputs()));
        for (size_t i = 0; i < in.size(); ++i)
            in[i] = 0.3 + 0.1 * std::sin(1.0 + static_cast<double>(i));
        for (const Tape* t :
             {&m->dynamics(), &m->dynamicsJacobian(), &m->constraints(), &m->constraintsJacobian(), &m->stageCost(),
              &m->stageCostDerivatives(), &m->terminalCost(), &m->terminalCostDerivatives()})
            for (double v : (*t)(in)) {
                std::uint64_t bits;
                std::memcpy(&bits, &v, sizeof bits);
                h = (h ^ bits) * 0x100000001B3ull;
            }
    }
    std::printf("%016llx\n", static_cast<unsigned long long>(h));
    return 0;
}
