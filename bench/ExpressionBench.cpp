// Evaluation speed of the compiled PVTOL model (tapes), and of one OCP evaluation.
#include "model/Model.h"
#include "ocp/Ocp.h"
#include "problem/ProblemReader.h"

#include <benchmark/benchmark.h>

#include <cmath>

using namespace mpct;

namespace {
std::shared_ptr<const Model> pvtol()
{
    static std::shared_ptr<const Model> m = [] {
        ReadResult r = readProblemFile(std::string(MPCT_SOURCE_DIR) + "/resources/examples/pvtol.toml");
        return Model::compile(*r.problem);
    }();
    return m;
}
std::vector<double> input() { return {0.1, -0.2, 0.3, 0.4, 0.5, 0.6, 2.0, 3.0, 0.04, 1.0, 0, 0, 1, M_PI}; }
} // namespace

static void BM_PvtolDynamics(benchmark::State& state)
{
    auto m = pvtol();
    auto in = input();
    std::vector<double> out(6), work(static_cast<size_t>(m->workSize()));
    for (auto _ : state) {
        m->dynamics().eval(in.data(), out.data(), work.data());
        benchmark::DoNotOptimize(out.data());
    }
}
BENCHMARK(BM_PvtolDynamics);

static void BM_PvtolDynamicsAndJacobian(benchmark::State& state)
{
    auto m = pvtol();
    auto in = input();
    std::vector<double> out(static_cast<size_t>(m->dynamicsJacobian().numOutputs())),
        work(static_cast<size_t>(m->workSize()));
    for (auto _ : state) {
        m->dynamicsJacobian().eval(in.data(), out.data(), work.data());
        benchmark::DoNotOptimize(out.data());
    }
}
BENCHMARK(BM_PvtolDynamicsAndJacobian);

static void BM_PvtolOcp(benchmark::State& state)
{
    auto m = pvtol();
    // range(1) = 0: a mid-size setting; 1: the largest cell of the solver grid (N_pred 25, n_ctr 10, n_steps 5)
    DesignVector pi = DesignVector::parse(state.range(1) == 0
                                              ? "kappa=2,mu_d=0.5,N_pred=10,n_ctr=4,rho_f=10,rho_cstr=1e6,max_iter=10"
                                              : "kappa=5,mu_d=1,N_pred=25,n_ctr=10,rho_f=10,rho_cstr=1e5,max_iter=10");
    Ocp ocp(OcpModel::make(m, state.range(2) == 0 ? OcpBackend::Native : OcpBackend::Interpreted), pi);
    auto ws = ocp.makeWorkspace();
    std::vector<double> x0{1, -1, 0.3, 0, 0, 0}, p{0.04, 1}, q{0, 0, 1, M_PI};
    OcpContext ctx{x0.data(), p.data(), q.data()};
    std::vector<double> z = ocp.initialGuess(), g(z.size()), H(z.size() * z.size());
    const int mode = static_cast<int>(state.range(0));
    for (auto _ : state) {
        double J = mode == 0   ? ocp.cost(z.data(), ctx, *ws)
                   : mode == 1 ? ocp.costGradient(z.data(), ctx, *ws, g.data())
                               : ocp.gaussNewton(z.data(), ctx, *ws, g.data(), H.data());
        benchmark::DoNotOptimize(J);
    }
    state.SetLabel(std::string(mode == 0   ? "cost"
                               : mode == 1 ? "cost+gradient"
                                           : "cost+gradient+GN Hessian") +
                   (state.range(1) == 0 ? ", N_pred 10 n_steps 2 n_ctr 4" : ", N_pred 25 n_steps 5 n_ctr 10") +
                   (ocp.isNative() ? ", native" : ", interpreted"));
}
BENCHMARK(BM_PvtolOcp)->ArgsProduct({{0, 1, 2}, {0, 1}, {0, 1}});
