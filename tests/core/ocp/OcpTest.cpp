// The single-shooting OCP: RK4 order, exact gradient against finite differences, Gauss-Newton
// Hessian against finite differences where it is exact, and block structure.
#include "ocp/Ocp.h"
#include "../TestProblems.h"
#include "base/NativeLibrary.h"
#include "ocp/OcpNative.h"
#include "ocp/Rk4.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <random>
#include <set>
#include <unistd.h>

using namespace mpct;

namespace {

// A damped pendulum with a soft speed limit: nonlinear dynamics, active constraints.
const std::string kPendulum = test::document(R"~(
[variables]
x = ["th", "om"]
u = ["T"]
p = ["g"]
q = ["th_ref"]
[controls]
min = [-3]
max = [3]
[ode]
th = "om"
om = "-g*sin(th) - 0.1*om + T"
[constraints]
speed = "om/0.8 - 1"
[cost]
stage = "(th - th_ref)^2 + 0.1*om^2 + 0.01*T^2"
terminal = "10*(th - th_ref)^2 + om^2"
[scenario.x0]
th = "uniform(-1, 1)"
om = 0
[scenario.p]
g = 9.81
[scenario.q]
th_ref = 0
)~");

// Linear dynamics, quadratic cost, linear constraint: Gauss-Newton is the exact Hessian.
const std::string kLinear = test::document(R"~(
[variables]
x = ["a", "b"]
u = ["v"]
[controls]
min = [-5]
max = [5]
[ode]
a = "b"
b = "-0.5*a + v"
[constraints]
cap = "b/0.3 - 1"
[cost]
stage = "a^2 + 2*b^2 + 0.5*v^2 + a*v"
terminal = "3*a^2 + b^2"
[scenario.x0]
a = 1
b = 0.5
)~");

struct Fixture {
    std::shared_ptr<const OcpModel> model;
    std::vector<double> x0, p, q;
    OcpContext ctx() const { return OcpContext{x0.data(), p.data(), q.data()}; }
};

std::vector<double> randomZ(const Ocp& ocp, std::mt19937_64& rng)
{
    std::vector<double> z(static_cast<size_t>(ocp.nz()));
    for (size_t i = 0; i < z.size(); ++i) {
        std::uniform_real_distribution<double> U(ocp.zMin()[i] * 0.6, ocp.zMax()[i] * 0.6);
        z[i] = U(rng);
    }
    return z;
}

/// Every entry of the Hessian `H` [n x n] at z against central differences of the exact
/// gradient; `tol(fd)` is the allowed error for an entry whose difference quotient is fd.
void expectHessianMatchesGradientDifferences(const Ocp& ocp, const OcpContext& ctx, OcpWorkspace& ws,
                                             const std::vector<double>& z, const Eigen::MatrixXd& H,
                                             const std::function<double(double)>& tol, const std::string& what)
{
    const int n = ocp.nz();
    const double h = 1e-6;
    std::vector<double> gp(z.size()), gm(z.size());
    for (int j = 0; j < n; ++j) {
        auto zp = z, zm = z;
        zp[static_cast<size_t>(j)] += h;
        zm[static_cast<size_t>(j)] -= h;
        ocp.costGradient(zp.data(), ctx, ws, gp.data());
        ocp.costGradient(zm.data(), ctx, ws, gm.data());
        for (int i = 0; i < n; ++i) {
            const double fd = (gp[static_cast<size_t>(i)] - gm[static_cast<size_t>(i)]) / (2 * h);
            EXPECT_NEAR(H(i, j), fd, tol(fd)) << what << " H(" << i << "," << j << ")";
        }
    }
}

} // namespace

TEST(Rk4, FourthOrderConvergence)
{
    auto m = test::compileText(kPendulum);
    Rk4Workspace ws(m->model());
    const double u = 0.5, g = 9.81;
    auto integrate = [&](int steps) {
        std::vector<double> x{0.7, 0.0};
        for (int i = 0; i < steps; ++i)
            rk4Step(m->model(), x.data(), &u, &g, 1.0 / steps, ws);
        return x;
    };
    const auto ref = integrate(4096);
    auto err = [&](int n) {
        auto x = integrate(n);
        return std::hypot(x[0] - ref[0], x[1] - ref[1]);
    };
    const double e1 = err(16), e2 = err(32), e3 = err(64);
    EXPECT_NEAR(e1 / e2, 16.0, 1.5);
    EXPECT_NEAR(e2 / e3, 16.0, 1.5);
}

TEST(Ocp, BlocksBoundsAndShift)
{
    auto m = test::compileText(kPendulum);
    DesignVector pi;
    pi.kappa = 3;
    pi.mu_d = 0.5;
    pi.N_pred = 6;
    pi.n_ctr = 3;
    Ocp ocp(m, pi);
    EXPECT_EQ(ocp.nz(), 3);
    EXPECT_EQ(ocp.nSteps(), 2); // ceil(1 + 0.5 * 2)
    EXPECT_DOUBLE_EQ(ocp.h(), 0.15 / 2);
    EXPECT_EQ(ocp.zMin(), (std::vector<double>{-3, -3, -3}));
    EXPECT_EQ(ocp.initialGuess(), (std::vector<double>{0, 0, 0})); // middle of the bounds
    std::vector<double> z{1, 2, 3}, s(3);
    ocp.shift(z.data(), s.data());
    EXPECT_EQ(s, (std::vector<double>{2, 3, 3}));
}

TEST(Ocp, CostMatchesAHandRolledPrediction)
{
    // Recompute J by integrating the prediction separately with rk4Step.
    auto m = test::compileText(kPendulum);
    DesignVector pi;
    pi.kappa = 2;
    pi.mu_d = 1.0;
    pi.N_pred = 5;
    pi.n_ctr = 2;
    pi.rho_f = 7;
    pi.rho_cstr = 100;
    Ocp ocp(m, pi);
    auto ws = ocp.makeWorkspace();
    std::vector<double> x0{0.4, 0.7}, p{9.81}, q{0.1}, z{2.0, -1.0};
    const double J = ocp.cost(z.data(), OcpContext{x0.data(), p.data(), q.data()}, *ws);

    Rk4Workspace rk(m->model());
    std::vector<double> x = x0;
    double sum = 0;
    const double h = ocp.h();
    for (int k = 0; k < 5; ++k) {
        const double u = z[static_cast<size_t>(std::min(k, 1))];
        for (int s = 0; s < ocp.nSteps(); ++s) {
            rk4Step(m->model(), x.data(), &u, p.data(), h, rk);
            const double l = std::pow(x[0] - 0.1, 2) + 0.1 * x[1] * x[1] + 0.01 * u * u;
            const double c = x[1] / 0.8 - 1;
            sum += l * h + 100 * (c > 0 ? c * c : 0.0);
        }
    }
    const double expected = sum / 5 + 7 * (10 * std::pow(x[0] - 0.1, 2) + x[1] * x[1]);
    EXPECT_NEAR(J, expected, 1e-12 * std::max(1.0, std::fabs(expected)));
}

TEST(Ocp, GradientMatchesFiniteDifferences)
{
    std::mt19937_64 rng(5);
    struct Setup {
        std::string doc;
        std::vector<double> x0, p, q;
    };
    const Setup setups[] = {
        {kPendulum, {0.9, 0.5}, {9.81}, {0.2}},
        {kLinear, {1.0, 0.5}, {}, {}},
    };
    for (const auto& s : setups) {
        auto m = test::compileText(s.doc);
        for (int trial = 0; trial < 8; ++trial) {
            DesignVector pi;
            pi.kappa = 1 + static_cast<int>(rng() % 4);
            pi.mu_d = (rng() % 3) / 2.0;
            pi.N_pred = 3 + static_cast<int>(rng() % 8);
            pi.n_ctr = 1 + static_cast<int>(rng() % static_cast<unsigned>(pi.N_pred));
            pi.rho_f = 5;
            pi.rho_cstr = 1e3;
            Ocp ocp(m, pi);
            auto ws = ocp.makeWorkspace();
            OcpContext ctx{s.x0.data(), s.p.data(), s.q.data()};
            std::vector<double> z = randomZ(ocp, rng), g(z.size());
            const double J = ocp.costGradient(z.data(), ctx, *ws, g.data());
            EXPECT_NEAR(J, ocp.cost(z.data(), ctx, *ws), 1e-12 * std::max(1.0, std::fabs(J)));
            for (size_t i = 0; i < z.size(); ++i) {
                const double h = 1e-6;
                auto zp = z, zm = z;
                zp[i] += h;
                zm[i] -= h;
                const double fd = (ocp.cost(zp.data(), ctx, *ws) - ocp.cost(zm.data(), ctx, *ws)) / (2 * h);
                EXPECT_NEAR(g[i], fd, 1e-5 * std::max(1.0, std::fabs(fd))) << pi.str() << " z[" << i << "]";
            }
        }
    }
}

TEST(Ocp, GaussNewtonIsExactForLinearQuadraticProblems)
{
    auto m = test::compileText(kLinear);
    std::mt19937_64 rng(9);
    std::vector<double> x0{1.0, 0.5};
    OcpContext ctx{x0.data(), nullptr, nullptr};
    for (int trial = 0; trial < 5; ++trial) {
        DesignVector pi;
        pi.kappa = 2;
        pi.mu_d = 1;
        pi.N_pred = 6;
        pi.n_ctr = 3 + trial % 3;
        pi.rho_f = 2;
        pi.rho_cstr = 50;
        Ocp ocp(m, pi);
        auto ws = ocp.makeWorkspace();
        const int n = ocp.nz();
        std::vector<double> z = randomZ(ocp, rng), g(static_cast<size_t>(n)), H(static_cast<size_t>(n * n));
        ocp.gaussNewton(z.data(), ctx, *ws, g.data(), H.data());
        Eigen::Map<Eigen::MatrixXd> Hm(H.data(), n, n);
        EXPECT_LE((Hm - Hm.transpose()).norm(), 1e-10 * Hm.norm());
        expectHessianMatchesGradientDifferences(
            ocp, ctx, *ws, z, Hm, [](double fd) { return 1e-5 * std::max(1.0, std::fabs(fd)); }, pi.str());
    }
}

TEST(Ocp, GaussNewtonIsPositiveSemidefiniteForConvexCosts)
{
    auto m = test::example("pvtol.toml");
    std::mt19937_64 rng(2);
    std::vector<double> x0{1, -1, 0.3, 0, 0, 0}, p{0.04, 1.0}, q{0, 0, 1, M_PI};
    OcpContext ctx{x0.data(), p.data(), q.data()};
    DesignVector pi;
    pi.kappa = 3;
    pi.mu_d = 0.5;
    pi.N_pred = 12;
    pi.n_ctr = 5;
    pi.rho_f = 10;
    pi.rho_cstr = 1e5;
    Ocp ocp(m, pi);
    auto ws = ocp.makeWorkspace();
    const int n = ocp.nz();
    std::vector<double> z = randomZ(ocp, rng), g(static_cast<size_t>(n)), H(static_cast<size_t>(n * n));
    ocp.gaussNewton(z.data(), ctx, *ws, g.data(), H.data());
    Eigen::Map<Eigen::MatrixXd> Hm(H.data(), n, n);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Hm);
    EXPECT_GE(es.eigenvalues().minCoeff(), -1e-8 * es.eigenvalues().maxCoeff());
    EXPECT_GT(es.eigenvalues().maxCoeff(), 0.0);
}

// Every function of the expression language, in the dynamics, the costs and the constraints:
// each instruction kind the C emitter writes.
const std::string kEveryFunction = test::document(R"~(
[variables]
x = ["a", "b", "c"]
u = ["v", "w"]
p = ["k"]
q = ["r"]
[controls]
min = [-1, -1]
max = [1, 1]
[ode]
a = "b + tanh(v) - 0.2*sinh(a)/cosh(a) + 0.1*atan(c)"
b = "-k*sin(a) + 0.3*cos(a)*w + 0.05*exp(-c^2) + 0.1*sqrt(1 + b^2)"
c = "0.2*atan2(a, 1 + b^2) + 0.1*log(2 + cos(c)) + 0.1*min(a, b) + 0.1*max(b, c) + 0.05*abs(w)*a + 0.02*sign(v)*c"
[constraints]
ca = "a^3/0.5 - 1"
cb = "pow(1 + b^2, 0.7) - 1.3"
cc = "tan(0.5*c)/0.3 - 1 + 0.01*asin(0.5*sin(a)) + 0.01*acos(0.5*cos(b))"
[cost]
stage = "(a - r)^2 + b^2/(1 + c^2) + 0.1*v^2 + 0.1*w^2 + 0.01*a^(-2)*0 + 0.5*b^4 + 0.01*(1 + a^2)^(-2)"
terminal = "3*(a - r)^2 + b^2 + c^2"
[scenario.x0]
a = 0.7
b = -0.4
c = 0.3
[scenario.p]
k = 2
[scenario.q]
r = 0.1
)~");

// A chain of nx states driven by nu inputs: nonlinear couplings, a stage cost with cross terms
// (off-diagonal Hessian entries) and one soft bound per state, in any size: nx + nu <= 8, <= 16
// and above exercise the three row widths of the stage-wise evaluation.
std::string chain(int nx, int nu)
{
    auto X = [](int i) { return std::string("x") + std::to_string(i); };
    auto U = [](int j) { return std::string("u") + std::to_string(j); };
    std::string xs, us, ode, cstr, stage, terminal, x0;
    for (int i = 0; i < nx; ++i) {
        xs += std::string(i ? ", \"" : "\"") + X(i) + "\"";
        const std::string next = X((i + 1) % nx);
        ode += X(i) + " = \"" + next + " - 0.3*sin(" + X(i) + ") + 0.5*" + U(i % nu) +
               (i % 2 ? std::string("*") + X(i) : std::string()) + "\"\n";
        cstr += std::string("c") + std::to_string(i) + " = \"" + X(i) + "/0.4 - 1\"\n";
        stage +=
            std::string(i ? " + " : "") + std::to_string(i + 1) + "*" + X(i) + "^2 + 0.2*" + X(i) + "*" + U(i % nu);
        terminal += std::string(i ? " + " : "") + X(i) + "^2 + 0.1*" + X(i) + "*" + X((i + 1) % nx);
        x0 += X(i) + " = " + std::to_string(0.8 - 0.2 * i) + "\n";
    }
    for (int j = 0; j < nu; ++j) {
        us += std::string(j ? ", \"" : "\"") + U(j) + "\"";
        stage += " + 0.1*" + U(j) + "^2";
    }
    std::string mins, maxs;
    for (int j = 0; j < nu; ++j) {
        mins += std::string(j ? ", " : "") + "-2";
        maxs += std::string(j ? ", " : "") + "2";
    }
    return test::document("[variables]\nx = [" + xs + "]\nu = [" + us + "]\n[controls]\nmin = [" + mins + "]\nmax = [" +
                          maxs + "]\n[ode]\n" + ode + "[constraints]\n" + cstr + "[cost]\nstage = \"" + stage +
                          "\"\nterminal = \"" + terminal + "\"\n[scenario.x0]\n" + x0);
}

/// The problems the stage-wise comparisons run on (every row width, active soft constraints);
/// with `everyFunction`, also the model that uses every instruction kind.
std::vector<Fixture> comparisonSet(bool everyFunction)
{
    std::vector<Fixture> setups{
        {test::compileText(kPendulum), {0.9, 0.7}, {9.81}, {0.2}},
        {test::example("pvtol.toml"), {1, -1, 2.0, 0, 0, 0.9}, {0.04, 1.0}, {0, 0, 0.5, 1.0}},
        {test::example("cstr.toml"), {0.5, 1.5}, {0.072, 8}, {0.5, 1.6}},
    };
    if (everyFunction)
        setups.push_back({test::compileText(kEveryFunction), {0.7, -0.4, 0.3}, {2}, {0.1}});
    for (int n : {7, 15}) {
        Fixture f{test::compileText(chain(n, 3)), {}, {}, {}};
        for (int i = 0; i < n; ++i)
            f.x0.push_back(0.8 - 0.2 * i);
        setups.push_back(f);
    }
    return setups;
}

/// A short random setting: kappa in 1..maxKappa, mu_d in {0, 0.5, 1}, N_pred in 3..10.
DesignVector randomSetting(std::mt19937_64& rng, int maxKappa)
{
    DesignVector pi;
    pi.kappa = 1 + static_cast<int>(rng() % static_cast<unsigned>(maxKappa));
    pi.mu_d = (rng() % 3) / 2.0;
    pi.N_pred = 3 + static_cast<int>(rng() % 8);
    pi.n_ctr = 1 + static_cast<int>(rng() % static_cast<unsigned>(pi.N_pred));
    pi.rho_f = 4;
    pi.rho_cstr = 1e4;
    return pi;
}

TEST(Ocp, StagewiseDerivativesMatchTheDirectSensitivitySums)
{
    // The condensed gradient and Gauss-Newton matrix (adjoint and cost-to-go recursions) against
    // the same quantities summed from dx/dz at every sub-step, with active soft constraints.
    std::mt19937_64 rng(21);
    int active = 0;
    for (const auto& s : comparisonSet(false)) {
        for (int trial = 0; trial < 4; ++trial) {
            const DesignVector pi = randomSetting(rng, 3);
            // Both backends: the native one is also compared bit for bit with the interpreter
            // below, but this way a fault in either shows here with its size.
            const OcpBackend backend = trial % 2 ? OcpBackend::Interpreted : OcpBackend::Native;
            Ocp ocp(OcpModel::make(s.model->sharedModel(), backend), pi);
            auto ws = ocp.makeWorkspace();
            const OcpContext ctx = s.ctx();
            const int n = ocp.nz();
            std::vector<double> z = randomZ(ocp, rng), g(static_cast<size_t>(n)), gRef(g),
                                H(static_cast<size_t>(n * n)), HRef(H);
            const double J = ocp.gaussNewton(z.data(), ctx, *ws, g.data(), H.data());
            const double JRef = ocp.gaussNewtonBySensitivities(z.data(), ctx, *ws, gRef.data(), HRef.data());
            EXPECT_NEAR(J, JRef, 1e-12 * std::max(1.0, std::fabs(JRef))) << pi.str();
            EXPECT_NEAR(J, ocp.cost(z.data(), ctx, *ws), 1e-12 * std::max(1.0, std::fabs(J)));
            std::vector<double> gOnly(g.size());
            EXPECT_NEAR(ocp.costGradient(z.data(), ctx, *ws, gOnly.data()), J, 1e-12 * std::max(1.0, std::fabs(J)));
            Eigen::Map<Eigen::VectorXd> gm(g.data(), n), gr(gRef.data(), n), go(gOnly.data(), n);
            Eigen::Map<Eigen::MatrixXd> Hm(H.data(), n, n), Hr(HRef.data(), n, n);
            EXPECT_LE((gm - gr).norm(), 1e-10 * std::max(1.0, gr.norm())) << pi.str();
            EXPECT_EQ(gm, go);
            EXPECT_LE((Hm - Hr).norm(), 1e-10 * std::max(1.0, Hr.norm())) << pi.str() << "\n" << Hm << "\n\n" << Hr;
            EXPECT_LE((Hm - Hm.transpose()).norm(), 1e-12 * std::max(1.0, Hm.norm()));
            // Soft constraints active somewhere: the penalty rows are part of what is compared.
            DesignVector doubled = pi;
            doubled.rho_cstr = 2 * pi.rho_cstr;
            Ocp stiffer(s.model, doubled);
            active += stiffer.cost(z.data(), ctx, *stiffer.makeWorkspace()) > J + 1e-9;
        }
    }
    EXPECT_GE(active, 8);
}

TEST(Ocp, ExactHessianMatchesFiniteDifferencesOfTheGradient)
{
    std::mt19937_64 rng(13);
    const Fixture setups[] = {
        {test::compileText(kPendulum), {0.9, 0.5}, {9.81}, {0.2}},
        {test::example("pvtol.toml"), {1, -1, 2.0, 0, 0, 0.5}, {0.04, 1.0}, {0, 0, 0.5, 1.0}},
        {test::example("cstr.toml"), {0.5, 1.5}, {0.072, 8}, {0.5, 1.6}},
    };
    int checked = 0;
    for (const auto& s : setups) {
        for (int trial = 0; trial < 4; ++trial) {
            DesignVector pi;
            pi.kappa = 1 + static_cast<int>(rng() % 3);
            pi.mu_d = 1.0;
            pi.N_pred = 4 + static_cast<int>(rng() % 5);
            pi.n_ctr = 1 + static_cast<int>(rng() % static_cast<unsigned>(pi.N_pred));
            pi.rho_f = 3;
            pi.rho_cstr = 100;
            Ocp ocp(s.model, pi);
            auto ws = ocp.makeWorkspace();
            const OcpContext ctx = s.ctx();
            const int n = ocp.nz();
            std::vector<double> z = randomZ(ocp, rng), g(static_cast<size_t>(n)), H(static_cast<size_t>(n * n)),
                                gn(static_cast<size_t>(n * n));
            const double J = ocp.exactHessian(z.data(), ctx, *ws, g.data(), H.data());
            EXPECT_NEAR(J, ocp.cost(z.data(), ctx, *ws), 1e-12 * std::max(1.0, std::fabs(J)));
            ocp.gaussNewton(z.data(), ctx, *ws, g.data(), gn.data());
            Eigen::Map<Eigen::MatrixXd> Hm(H.data(), n, n), Gm(gn.data(), n, n);
            EXPECT_LE((Hm - Hm.transpose()).norm(), 1e-9 * std::max(1.0, Hm.norm()));
            double scale = 1.0;
            for (double v : H)
                scale = std::max(scale, std::fabs(v));
            expectHessianMatchesGradientDifferences(
                ocp, ctx, *ws, z, Hm, [scale](double) { return 1e-5 * scale; }, pi.str());
            // On these nonlinear problems the exact matrix differs from the Gauss-Newton one.
            checked += (Hm - Gm).norm() > 1e-6 * Hm.norm();
        }
    }
    EXPECT_GE(checked, 8);
}

TEST(Ocp, EveryInstructionKindIsInTheNativeTestModel)
{
    // So that NativeSweepsGiveTheInterpretersBits exercises the whole C emitter.
    auto om = test::compileText(kEveryFunction);
    const Model* m = &om->model();
    std::set<Op> seen;
    bool negativePower = false, otherPower = false;
    for (const Tape* t : {&m->dynamics(), &m->dynamicsJacobian(), &m->constraints(), &m->constraintsJacobian(),
                          &m->stageCost(), &m->stageCostDerivatives()})
        for (const Instruction& I : t->code()) {
            seen.insert(I.op);
            negativePower |= I.op == Op::Powi && I.n < 0;
            otherPower |= I.op == Op::Powi && I.n > 2;
        }
    for (int op = 0; op <= static_cast<int>(Op::SinCos); ++op)
        EXPECT_TRUE(seen.count(static_cast<Op>(op))) << "instruction kind " << op << " missing";
    EXPECT_TRUE(negativePower);
    EXPECT_TRUE(otherPower);
}

TEST(Ocp, NativeSweepsGiveTheInterpretersBits)
{
    // The generated C performs the interpreter's operations in its order, without contraction:
    // cost, gradient and Gauss-Newton matrix must agree exactly, not just to a tolerance.
    std::mt19937_64 rng(5);
    for (const auto& s : comparisonSet(true)) {
        ASSERT_NE(s.model->native(), nullptr) << s.model->nativeStatus();
        const auto interpretedModel = OcpModel::make(s.model->sharedModel(), OcpBackend::Interpreted);
        for (int trial = 0; trial < 12; ++trial) {
            const DesignVector pi = randomSetting(rng, 5);
            Ocp native(s.model, pi), interpreted(interpretedModel, pi);
            ASSERT_TRUE(native.isNative());
            ASSERT_FALSE(interpreted.isNative());
            auto wsN = native.makeWorkspace(), wsI = interpreted.makeWorkspace();
            const OcpContext ctx = s.ctx();
            const size_t n = static_cast<size_t>(native.nz());
            // Half of the trials anywhere in the bounds (large controls, saturated constraints).
            std::vector<double> z = randomZ(native, rng);
            if (trial % 2)
                for (size_t i = 0; i < z.size(); ++i)
                    z[i] = native.zMin()[i] +
                           (native.zMax()[i] - native.zMin()[i]) * std::uniform_real_distribution<double>(0, 1)(rng);
            std::vector<double> gN(n), gI(n), HN(n * n), HI(n * n);
            EXPECT_EQ(native.cost(z.data(), ctx, *wsN), interpreted.cost(z.data(), ctx, *wsI)) << pi.str();
            EXPECT_EQ(native.costGradient(z.data(), ctx, *wsN, gN.data()),
                      interpreted.costGradient(z.data(), ctx, *wsI, gI.data()));
            EXPECT_EQ(gN, gI) << pi.str();
            EXPECT_EQ(native.gaussNewton(z.data(), ctx, *wsN, gN.data(), HN.data()),
                      interpreted.gaussNewton(z.data(), ctx, *wsI, gI.data(), HI.data()));
            EXPECT_EQ(gN, gI) << pi.str();
            EXPECT_EQ(HN, HI) << pi.str();
            EXPECT_TRUE(std::isfinite(native.cost(z.data(), ctx, *wsN)));
        }
    }
}

TEST(Ocp, WithoutACompilerTheInterpreterRunsAndSaysWhy)
{
    // A machine without a C compiler (or a broken one) still evaluates, with the same bits.
    const std::string dir = ::testing::TempDir() + "/mpct-native-" + std::to_string(::getpid());
    setenv("MPCT_CACHE_DIR", dir.c_str(), 1);
    setenv("MPCT_CC", "/nonexistent/cc", 1);
    auto broken = test::compileText(kPendulum);
    EXPECT_EQ(broken->native(), nullptr);
    EXPECT_NE(broken->nativeStatus().find("interpreted: cannot run the C compiler '/nonexistent/cc'"),
              std::string::npos)
        << broken->nativeStatus();
    unsetenv("MPCT_CC");

    auto good = test::compileText(kPendulum);
    ASSERT_NE(good->native(), nullptr) << good->nativeStatus();
    const std::string so = good->native()->path();
    EXPECT_EQ(so.rfind(dir, 0), 0u) << so;
    const DesignVector pi = DesignVector::parse("kappa=2,mu_d=0.5,N_pred=6,n_ctr=3,rho_f=4,rho_cstr=1e4,max_iter=10");
    Ocp a(broken, pi), b(good, pi);
    EXPECT_FALSE(a.isNative());
    EXPECT_TRUE(b.isNative());
    const std::vector<double> x0{0.9, 0.7}, p{9.81}, q{0.2}, z{0.5, -1.0, 2.0};
    const OcpContext ctx{x0.data(), p.data(), q.data()};
    EXPECT_EQ(a.cost(z.data(), ctx, *a.makeWorkspace()), b.cost(z.data(), ctx, *b.makeWorkspace()));

    // A cache that cannot be created (here: under a regular file) falls back to the temporary
    // directory.
    setenv("MPCT_CACHE_DIR", (so + "/below-a-file").c_str(), 1);
    auto elsewhere = test::compileText(kEveryFunction);
    ASSERT_NE(elsewhere->native(), nullptr) << elsewhere->nativeStatus();
    EXPECT_NE(elsewhere->native()->path().find("/mpctuner-"), std::string::npos) << elsewhere->native()->path();
    setenv("MPCT_CACHE_DIR", dir.c_str(), 1);

    // A corrupt library in the cache (for a model not loaded yet) is compiled again.
    auto linear = test::compileText(kLinear);
    {
        std::ofstream(NativeLibrary::cachePath(NativeKernels::source(linear->model()))) << "not an ELF file";
    }
    EXPECT_NE(linear->native(), nullptr) << linear->nativeStatus();
    unsetenv("MPCT_CACHE_DIR");
}
