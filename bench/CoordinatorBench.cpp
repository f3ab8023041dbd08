// What rank 0 of an MPI study (and the parent of worker processes) spends per request: the
// request's line, the outcome's decoding and its row in the project file. The inputs of the
// README's scaling model, measured without MPI; the MPI run's own figure is in its JSON report.
#include "CannedOutcome.h"
#include "exec/Protocol.h"
#include "store/ProjectStore.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace mpct;

namespace {

EvalRequest request(int k)
{
    return EvalRequest{DesignVector::parse("kappa=2,mu_d=0.5,N_pred=" + std::to_string(4 + k) +
                                           ",n_ctr=3,rho_f=10.25,rho_cstr=1.5e6,max_iter=8"),
                       1, EvalMode::All, SolverKind::Fast};
}

std::string problemText()
{
    std::ifstream f(std::string(MPCT_SOURCE_DIR) + "/resources/examples/pvtol.toml");
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

} // namespace

static void BM_EncodeRequest(benchmark::State& state)
{
    const EvalRequest r = request(3);
    long id = 0;
    for (auto _ : state)
        benchmark::DoNotOptimize(protocol::encodeRequest(id++, r));
}
BENCHMARK(BM_EncodeRequest);

static void BM_DecodeOutcome(benchmark::State& state)
{
    const std::string line = protocol::encodeResult(7, bench::cannedOutcome());
    state.counters["bytes"] = static_cast<double>(line.size());
    for (auto _ : state) {
        long id = 0;
        benchmark::DoNotOptimize(protocol::decodeResult(line, id));
    }
}
BENCHMARK(BM_DecodeOutcome);

static void BM_StoreEvaluation(benchmark::State& state)
{
    const std::string path = std::filesystem::temp_directory_path() / "mpct_bench_store.mpcproj";
    for (const char* ext : {"", "-wal", "-shm"})
        std::filesystem::remove(path + ext);
    auto store = ProjectStore::open(path, ProjectStore::Mode::Create);
    StudyOptions o;
    const long sid = store->addStudy(store->addProblem(problemText(), "pvtol.toml", "PVTOL"), o, {});
    // Rows per transaction: 1 (one commit each), 64 (what EvaluationWriter groups under load).
    const int group = static_cast<int>(state.range(0));
    std::vector<ProjectStore::EvaluationRow> rows;
    for (int k = 0; k < group; ++k)
        rows.push_back({request(k % 40), bench::cannedOutcome()});
    for (auto _ : state)
        store->addEvaluations(sid, rows);
    state.SetItemsProcessed(state.iterations() * group);
}
BENCHMARK(BM_StoreEvaluation)->Arg(1)->Arg(64);
