// mpctuner: the headless command line of MPC Tuner Workbench. A thin client of core/.
#include "Commands.h"

#include "base/Reproducible.h"

#include <iostream>

int main(int argc, char** argv)
{
    mpct::ensureReproducibleLayout(argv); // bit-identical results in every run and worker
    CLI::App app{"mpctuner - real-time NMPC tuning (Alamir's method): check problems, simulate a "
                 "setting, run and certify a design study"};
    app.require_subcommand(1);
    int exitCode = 0;
    mpct::cli::addCheckCommand(app, exitCode);
    mpct::cli::addSimulateCommand(app, exitCode);
    mpct::cli::addCalibrateCommand(app, exitCode);
    mpct::cli::addStudyCommand(app, exitCode);
    mpct::cli::addCertifyCommand(app, exitCode);
    mpct::cli::addProjectCommands(app, exitCode);
    mpct::cli::addWorkerCommand(app, exitCode);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const std::exception& e) {
        std::cerr << "mpctuner: " << e.what() << "\n";
        return 1;
    }
    return exitCode;
}
