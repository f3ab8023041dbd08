// Rank 0 of an MPI study at saturation: evaluator ranks that answer at once (a canned outcome of
// the paper's batch size), so that rank 0 never waits and its time per request is all there is.
// Each outcome is handled as a study does: cached, and stored in a project file.
//
//   mpirun --oversubscribe -n 3 build/bench/mpct_mpi_coordinator [requests] [round size] [--no-store]
//
// Prints rank 0's time per request; the README's scaling model divides a request's evaluation
// time by it to find where rank 0 saturates.
#include "CannedOutcome.h"
#include "cluster/MpiCluster.h"
#include "store/EvaluationWriter.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace mpct;

namespace {

/// The outcome of every request: 10 scenarios with full-precision figures.
class Canned final : public Evaluator {
public:
    BatchEvaluation evaluate(const EvalRequest&, const std::function<bool()>& = {}) override
    {
        return bench::cannedOutcome();
    }
};

std::string slurp(const std::string& path)
{
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

} // namespace

int main(int argc, char** argv)
{
    // mpirun -n N (how this program runs) announces N; MPI must count the same.
    const char* announced = std::getenv("OMPI_COMM_WORLD_SIZE");
    MpiCluster cluster(&argc, &argv, announced ? std::atoi(announced) : 0);
    if (cluster.rank() > 0)
        return cluster.serve([](const std::string&, std::string&) {
            return std::make_unique<RemoteEvaluator>(std::make_unique<Canned>());
        });
    if (cluster.size() < 2) {
        std::fprintf(stderr, "run it under mpirun with 2 ranks or more\n");
        return 2;
    }
    const int total = argc > 1 ? std::atoi(argv[1]) : 20000;
    const int round = argc > 2 ? std::atoi(argv[2]) : 1000;
    const bool store_ = !(argc > 3 && std::string(argv[3]) == "--no-store"); // the MPI path alone
    const std::string path = std::filesystem::temp_directory_path() / "mpct_mpi_coordinator.mpcproj";
    for (const char* ext : {"", "-wal", "-shm"})
        std::filesystem::remove(path + ext);
    auto store = ProjectStore::open(path, ProjectStore::Mode::Create);
    const std::string text = slurp(std::string(MPCT_SOURCE_DIR) + "/resources/examples/pvtol.toml");
    const long sid = store->addStudy(store->addProblem(text, "pvtol.toml", "PVTOL"), StudyOptions{}, {});
    EvaluationCache cache;
    auto writer = std::make_unique<EvaluationWriter>(*store, sid); // as a study writes
    WorkerSetup setup;
    setup.problemText = text;
    auto executor = cluster.executor(setup);
    const auto t0 = std::chrono::steady_clock::now();
    for (int done = 0; done < total;) {
        std::vector<EvalRequest> reqs;
        for (int k = 0; k < round && done + k < total; ++k)
            reqs.push_back(EvalRequest{
                DesignVector::parse("kappa=2,mu_d=0.5,N_pred=" + std::to_string(4 + (done + k) % 97) +
                                    ",n_ctr=3,rho_f=" + std::to_string(done + k) + ",rho_cstr=1.5e6,max_iter=8"),
                1, EvalMode::All, SolverKind::Fast});
        executor->run(reqs,
                      [&](size_t i, const BatchEvaluation& e) {
                          cache.insert(reqs[i], e);
                          if (store_)
                              writer->add(reqs[i], e);
                      },
                      {});
        done += static_cast<int>(reqs.size());
    }
    writer->flush();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const MpiTraffic& t = cluster.traffic();
    std::printf("%d requests on %d evaluator ranks in %.2f s (%.1f us each); rank 0 busy %.1f us per request "
                "(handling it: not waiting for outcomes); %.0f bytes per request, %.0f per outcome\n",
                total, cluster.size() - 1, wall, 1e6 * wall / total, 1e6 * t.coordinatorSeconds / t.requests,
                t.requestBytes / t.requests, t.outcomeBytes / t.requests);
    return 0;
}
