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

} // namespace mpct::app
