// The compiled PVTOL model: values by hand, derivatives against central finite differences.
#include "model/Model.h"
#include "problem/ProblemReader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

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
