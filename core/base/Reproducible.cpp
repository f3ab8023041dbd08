#include "base/Reproducible.h"

#include <cstdlib>
#include <sys/personality.h>
#include <unistd.h>

namespace mpct {

void ensureReproducibleLayout(char** argv)
{
    const int current = ::personality(0xffffffff);
    if (current == -1 || (current & ADDR_NO_RANDOMIZE))
        return;
    if (std::getenv("MPCT_LAYOUT_REEXEC")) // tried once already: do not loop
        return;
    if (::personality(static_cast<unsigned long>(current) | ADDR_NO_RANDOMIZE) == -1)
        return;
    ::setenv("MPCT_LAYOUT_REEXEC", "1", 1);
    ::execv("/proc/self/exe", argv);
    // exec failed: carry on with the layout we have
    ::personality(static_cast<unsigned long>(current));
}

} // namespace mpct
