#include "Commands.h"
namespace mpct::cli {
void addSimulateCommand(CLI::App&, int&) {}
}
