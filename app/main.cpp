// mpctuner: the headless command line of MPC Tuner Workbench. A thin client of core/.
#include "Commands.h"
#include "Environment.h"
#include "PrintableOutput.h"

#ifdef MPCT_HAVE_MPI
#include "cluster/MpiCluster.h"
#endif

#include <iostream>
#include <memory>

namespace {

std::string versionText()
{
    std::string v = "mpctuner " MPCT_VERSION;
#ifdef MPCT_HAVE_MPI
    v += "\nMPI: built in (" + mpct::mpiLibraryVersion() +
         "); under mpirun or srun, rank 0 runs the study and "
         "the other ranks evaluate";
#else
    v += "\nMPI: not built in (install libopenmpi-dev and build again)";
#endif
    return v;
}

} // namespace

int main(int argc, char** argv)
{
    mpct::cli::Launch launch;
    launch.backend = mpct::app::ocpBackendFromEnvironment();
#ifdef MPCT_HAVE_MPI
    // Under an MPI launcher every rank starts here; ranks other than 0 only evaluate.
    std::unique_ptr<mpct::MpiCluster> cluster;
    if (const mpct::app::MpiLaunch mpi = mpct::app::mpiLaunchFromEnvironment(); mpi.started) {
        try {
            cluster = std::make_unique<mpct::MpiCluster>(&argc, &argv, mpi.ranks);
        } catch (const std::exception& e) {
            std::cerr << "mpctuner: " << e.what() << "\n";
            return 1;
        }
        if (cluster->rank() > 0)
            return cluster->serve();
        if (cluster->size() > 1)
            launch.cluster = cluster.get();
    }
#endif
    // Everything printed for a person is made printable; a worker's protocol lines are JSON,
    // escaped as JSON is, and go out as they are.
    const bool worker = argc > 1 && std::string(argv[1]) == "worker";
    std::unique_ptr<mpct::cli::PrintableOutput> out, err;
    if (!worker) {
        out = std::make_unique<mpct::cli::PrintableOutput>(std::cout);
        err = std::make_unique<mpct::cli::PrintableOutput>(std::cerr);
    }
    CLI::App app{"mpctuner - real-time NMPC tuning (Alamir's method): check problems, simulate a "
                 "setting, run and certify a design study"};
    app.set_version_flag("--version", versionText());
    app.require_subcommand(1);
    int exitCode = 0;
    mpct::cli::addCheckCommand(app, exitCode, launch);
    mpct::cli::addSimulateCommand(app, exitCode, launch);
    mpct::cli::addCalibrateCommand(app, exitCode, launch);
    mpct::cli::addStudyCommand(app, exitCode, launch);
    mpct::cli::addCertifyCommand(app, exitCode);
    mpct::cli::addProjectCommands(app, exitCode, launch);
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
