#include "Environment.h"

#include <cstdlib>
#include <string_view>

namespace mpct::app {

OcpBackend ocpBackendFromEnvironment()
{
    const char* v = std::getenv("MPCT_NATIVE");
    return v && std::string_view(v) == "0" ? OcpBackend::Interpreted : OcpBackend::Native;
}

bool noDialogsFromEnvironment() { return std::getenv("MPCT_NO_DIALOGS") != nullptr; }

MpiLaunch mpiLaunchFromEnvironment()
{
    MpiLaunch launch;
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
        if (const char* n = std::getenv(v)) {
            launch.ranks = std::atoi(n);
            break;
        }
    launch.started = launch.ranks > 0 || std::getenv("PMIX_RANK") != nullptr;
    return launch;
}

} // namespace mpct::app
