// The compiled PVTOL model: values by hand, derivatives against central finite differences.
#include "model/Model.h"
#include "problem/ProblemReader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

using namespace mpct;

namespace {
std::shared_ptr<const Model> load(const std::string& name)
{
    ReadResult r = readProblemFile(std::string(MPCT_SOURCE_DIR) + "/resources/examples/" + name);
    if (!r.problem)
        throw std::runtime_error(r.errors.at(0).str());
    return Model::compile(*r.problem);
}

/// Checks the row-major Jacobian block stored in `out` from `offset` ([rows x n]) against
/// central finite differences of outputs [rowBegin, rowBegin + rows) with respect to inputs
/// [inBegin, inBegin + n).
void checkJacobian(const Tape& t, const std::vector<double>& in, int rowBegin, int rows, int offset, int inBegin, int n,
                   const std::string& what)
{
    const double h = 1e-6;
    std::vector<double> out = t(in);
    for (int j = 0; j < n; ++j) {
        std::vector<double> ip = in, im = in;
        ip[static_cast<size_t>(inBegin + j)] += h;
        im[static_cast<size_t>(inBegin + j)] -= h;
        std::vector<double> op = t(ip), om = t(im);
        for (int i = 0; i < rows; ++i) {
            const size_t r = static_cast<size_t>(rowBegin + i);
            const double fd = (op[r] - om[r]) / (2 * h);
            EXPECT_NEAR(out[static_cast<size_t>(offset + i * n + j)], fd, 1e-5 * std::max(1.0, std::fabs(fd)))
                << what << " row " << i << " col " << j;
        }
    }
}
} // namespace

TEST(Model, PvtolDimensionsAndDynamicsByHand)
{
    auto m = load("pvtol.toml");
    EXPECT_EQ(m->nx(), 6);
    EXPECT_EQ(m->nu(), 2);
    EXPECT_EQ(m->np(), 2);
    EXPECT_EQ(m->nq(), 4);
    EXPECT_EQ(m->nc(), 4);
    // x = (y, z, theta, ydot, zdot, thetadot), u, p = (eps, gain), q
    const double th = 0.3;
    std::vector<double> in{0.1, -0.2, th, 0.4, 0.5, 0.6, 2.0, 3.0, 0.04, 1.5, 0.0, 0.0, 1.0, M_PI};
    std::vector<double> f = m->dynamics()(in);
    EXPECT_DOUBLE_EQ(f[0], 0.4);
    EXPECT_DOUBLE_EQ(f[2], 0.6);
    EXPECT_NEAR(f[3], -2.0 * std::sin(th) + 0.04 * 3.0 * std::cos(th), 1e-15);
    EXPECT_NEAR(f[4], 2.0 * std::cos(th) + 0.04 * 3.0 * std::sin(th) - 1.0, 1e-15);
    EXPECT_DOUBLE_EQ(f[5], 4.5);
    std::vector<double> c = m->constraints()(in);
    EXPECT_NEAR(c[0], 0.6 - 1, 1e-15);
    EXPECT_NEAR(c[3], -th / M_PI - 1, 1e-15);
    const double l = m->stageCost()(in)[0];
    const double expected = 1e3 * (0.01 + 0.04 + th * th) + 0.16 + 0.25 + 0.36 + 0.1 * 1.0 + 0.1 * 9.0;
    EXPECT_NEAR(l, expected, 1e-10);
}

TEST(Model, DerivativesMatchFiniteDifferences)
{
    for (const char* file : {"pvtol.toml", "cstr.toml"}) {
        auto m = load(file);
        const int nx = m->nx(), nu = m->nu(), nc = m->nc();
        std::mt19937_64 rng(3);
        std::uniform_real_distribution<double> U(-1.0, 1.0);
        for (int k = 0; k < 10; ++k) {
            std::vector<double> in(static_cast<size_t>(m->numInputs()));
            for (auto& v : in)
                v = U(rng);
            // keep parameters physical (positive gains, thresholds)
            for (int i = nx + nu; i < m->numInputs(); ++i)
                in[static_cast<size_t>(i)] = 0.5 + 0.5 * std::fabs(in[static_cast<size_t>(i)]);
            const std::string tag = std::string(file) + " point " + std::to_string(k);
            const int n = nx + nu;
            checkJacobian(m->dynamicsJacobian(), in, 0, nx, nx, 0, nx, tag + " df/dx");
            checkJacobian(m->dynamicsJacobian(), in, 0, nx, nx + nx * nx, nx, nu, tag + " df/du");
            checkJacobian(m->constraintsJacobian(), in, 0, nc, nc, 0, nx, tag + " dc/dx");
            checkJacobian(m->constraintsJacobian(), in, 0, nc, nc + nc * nx, nx, nu, tag + " dc/du");
            checkJacobian(m->stageCostDerivatives(), in, 0, 1, 1, 0, n, tag + " dl/d(x,u)");
            checkJacobian(m->stageCostDerivatives(), in, 1, n, 1 + n, 0, n, tag + " d2l/d(x,u)2");
            checkJacobian(m->terminalCostDerivatives(), in, 0, 1, 1, 0, nx, tag + " dPsi/dx");
            checkJacobian(m->terminalCostDerivatives(), in, 1, nx, 1 + nx, 0, nx, tag + " d2Psi/dx2");
        }
    }
}

namespace {
/// Every tape of two models, instruction by instruction.
void expectSameTapes(const Model& a, const Model& b, const std::string& what)
{
    auto tapes = [](const Model& m) {
        return std::vector<const Tape*>{
            &m.dynamics(),         &m.dynamicsJacobian(),     &m.constraints(),  &m.constraintsJacobian(),
            &m.stageCost(),        &m.stageCostDerivatives(), &m.terminalCost(), &m.terminalCostDerivatives(),
            &m.dynamicsHessians(), &m.constraintsHessians()};
    };
    const auto ta = tapes(a), tb = tapes(b);
    for (size_t k = 0; k < ta.size(); ++k) {
        EXPECT_EQ(ta[k]->constants(), tb[k]->constants()) << what << ", tape " << k;
        EXPECT_EQ(ta[k]->listing(), tb[k]->listing()) << what << ", tape " << k;
        ASSERT_EQ(ta[k]->numOutputs(), tb[k]->numOutputs());
        for (int i = 0; i < ta[k]->numOutputs(); ++i)
            EXPECT_EQ(ta[k]->outputRegister(i), tb[k]->outputRegister(i)) << what << ", tape " << k;
    }
    EXPECT_EQ(a.dynamicsHessianEntries(), b.dynamicsHessianEntries());
}
} // namespace

TEST(Model, ADocumentsTapesDoNotDependOnWhatWasCompiledBefore)
{
    // One document, then two others, then the first again, in one process: the tapes are a
    // function of the text alone (no state of a compilation outlives it).
    const auto first = load("pvtol.toml");
    const auto cstr = load("cstr.toml");
    const auto cartpole = load("cartpole.toml");
    const auto again = load("pvtol.toml");
    expectSameTapes(*first, *again, "pvtol, compiled again after cstr and cart-pole");
    expectSameTapes(*cstr, *load("cstr.toml"), "cstr, compiled again");
}

TEST(Model, TheDynamicsHessiansAreSparseAndMatchFiniteDifferences)
{
    // Each listed entry against central differences of the Jacobian tape; every entry not listed
    // is zero there too.
    for (const char* file : {"pvtol.toml", "cartpole.toml", "cstr.toml"}) {
        auto m = load(file);
        const int nx = m->nx(), nxu = m->nx() + m->nu();
        std::vector<double> in(static_cast<size_t>(m->numInputs()));
        for (size_t i = 0; i < in.size(); ++i)
            in[i] = 0.3 + 0.1 * std::sin(1.0 + static_cast<double>(i));
        const std::vector<double> hess = m->dynamicsHessians()(in);
        const auto& entries = m->dynamicsHessianEntries();
        ASSERT_EQ(hess.size(), entries.size());
        EXPECT_LT(entries.size(), static_cast<size_t>(nx * nxu * nxu)) << file;
        std::vector<double> dense(static_cast<size_t>(nx * nxu * nxu), 0.0);
        for (size_t k = 0; k < entries.size(); ++k)
            dense[static_cast<size_t>((entries[k].function * nxu + entries[k].row) * nxu + entries[k].col)] = hess[k];
        const double h = 1e-6;
        for (int b = 0; b < nxu; ++b) {
            std::vector<double> ip = in, im = in;
            ip[static_cast<size_t>(b)] += h;
            im[static_cast<size_t>(b)] -= h;
            const std::vector<double> jp = m->dynamicsJacobian()(ip), jm = m->dynamicsJacobian()(im);
            for (int i = 0; i < nx; ++i)
                for (int a = 0; a < nxu; ++a) {
                    // f_i's derivative in input a: df/dx block, then df/du
                    const size_t at = a < nx ? static_cast<size_t>(nx + i * nx + a)
                                             : static_cast<size_t>(nx + nx * nx + i * m->nu() + (a - nx));
                    const double fd = (jp[at] - jm[at]) / (2 * h);
                    EXPECT_NEAR(dense[static_cast<size_t>((i * nxu + a) * nxu + b)], fd,
                                1e-5 * std::max(1.0, std::fabs(fd)))
                        << file << " d2 f" << i << " / d" << a << " d" << b;
                }
        }
    }
}

TEST(Model, ASparseModelCompilesInItsNonZeros)
{
    // 1,000 states coupled to their neighbours: 3 non-zeros per row of df/dx, one non-linear term
    // per state, so about 1,000 Hessian entries where the dense layout had 10^9.
    const int n = 1000;
    std::ostringstream xs, ode, cost, x0;
    for (int i = 0; i < n; ++i) {
        xs << (i ? ", " : "") << "\"x" << i << "\"";
        ode << "x" << i << " = \"-x" << i << " + 0.1*sin(x" << i << ")";
        if (i > 0)
            ode << " + 0.5*x" << i - 1;
        if (i + 1 < n)
            ode << " + 0.1*x" << i + 1;
        if (i == 0)
            ode << " + u";
        ode << "\"\n";
        cost << (i ? " + " : "") << "x" << i << "^2";
        x0 << "x" << i << " = \"uniform(-1, 1)\"\n";
    }
    std::ostringstream doc;
    doc << "name = \"chain\"\ntau = 0.05\n[variables]\nx = [" << xs.str() << "]\nu = [\"u\"]\n[controls]\nmin = [-1]\n"
        << "max = [1]\n[ode]\n"
        << ode.str() << "[cost]\nstage = \"" << cost.str() << " + 0.1*u^2\"\n[scenario.x0]\n"
        << x0.str();
    const std::string text = doc.str();
    ReadResult r = readProblem(text, "chain.toml");
    ASSERT_TRUE(r.problem) << r.errors.at(0).str();
    const auto m = Model::compile(*r.problem);
    EXPECT_EQ(m->dynamicsHessianEntries().size(), static_cast<size_t>(n)); // d2 (0.1 sin x_i) / dx_i^2
    int nonzero = 0;
    for (int i = 0; i < m->dynamicsJacobian().numOutputs(); ++i)
        nonzero += !m->dynamicsJacobian().isZeroOutput(i);
    EXPECT_EQ(nonzero, n + 3 * n - 2 + 1); // f, df/dx's tridiagonal, df/du's one entry
    EXPECT_LT(m->dynamicsJacobian().numInstructions(), 20 * n);
}
