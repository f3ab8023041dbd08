// The generated C mirrors Ocp::forwardSweep and Ocp::evaluateValues (OcpStagewise.cpp)
// statement for statement: same operations, same order, so that the results are bitwise
// equal. A change to one must be made to the other; OcpNativeTest compares them with ==.
#include "ocp/OcpNative.h"

#include "exec/NativeLibrary.h"
#include "expr/CSource.h"
#include "ocp/Ocp.h"

#include <cstdlib>
#include <sstream>

namespace mpct {

namespace {

/// The tape inputs [x | u | p | q] as the C parameters of a stage function.
std::vector<std::string> tapeInputs(const Model& m)
{
    std::vector<std::string> in;
    auto add = [&](const char* name, int n) {
        for (int i = 0; i < n; ++i)
            in.push_back(std::string(name) + "[" + std::to_string(i) + "]");
    };
    add("x", m.nx());
    add("u", m.nu());
    add("p", m.np());
    add("q", m.nq());
    return in;
}

const char* const kStageArgs = "const double* x, const double* u, const double* p, const double* q";

// Model-independent parts: the Hessian update and the two sweeps. NX, NU, NC, W, PN and the
// stage functions are defined before this text.
const char* const kSweeps = R"(
/* Q (W x W) += v (a b' + b a') / (1 + same), as addSymmetric in OcpStagewise.cpp */
static inline void add_symmetric(double* Q, const double* a, const double* b, double v, int same)
{
    for (int i = 0; i < W; ++i) {
        const double ai = a[i], bi = b[i];
        if (same) {
            if (ai == 0.0)
                continue;
            const double w = v * ai;
            for (int j = 0; j < W; ++j)
                Q[i * W + j] += w * a[j];
        } else {
            if (ai == 0.0 && bi == 0.0)
                continue;
            for (int j = 0; j < W; ++j)
                Q[i * W + j] += v * (ai * b[j] + bi * a[j]);
        }
    }
}

static const double kStage[4] = {0.0, 0.5, 0.5, 1.0};

double mpct_forward(const double* z, const double* x0, const double* p, const double* q, const int* dims,
                    const double* scalars, double* x, double* stepP, double* stepq, double* stepQ)
{
    const int N = dims[0], n_ctr = dims[1], n_steps = dims[2], hess = dims[3];
    const double h = scalars[0], w = scalars[1], wc = scalars[2];
    double G[W * W], Ps[PN], KP[4 * PN], kv[4 * NX], xin[NX], qv[W], Q[W * W];
    double* P = G; /* the top NX rows of G = [P; 0 I] */
    for (int e = 0; e < W * W; ++e)
        G[e] = 0.0;
    for (int j = NX; j < NX + NU; ++j)
        G[j * W + j] = 1.0;
    for (int i = 0; i < NX; ++i)
        x[i] = x0[i];
    double J = 0.0;
    for (int k = 0; k < N; ++k) {
        const double* u = z + (k < n_ctr - 1 ? k : n_ctr - 1) * NU;
        for (int e = 0; e < PN; ++e)
            P[e] = 0.0;
        for (int i = 0; i < NX; ++i)
            P[i * W + i] = 1.0;
        for (int c = 0; c < W; ++c)
            qv[c] = 0.0;
        if (hess)
            for (int e = 0; e < W * W; ++e)
                Q[e] = 0.0;
        for (int s = 0; s < n_steps; ++s) {
            for (int st = 0; st < 4; ++st) {
                const double cs = kStage[st] * h;
                const double* Pin = P;
                if (st == 0) {
                    for (int i = 0; i < NX; ++i)
                        xin[i] = x[i];
                } else {
                    const double* kPrev = KP + (st - 1) * PN;
                    for (int i = 0; i < NX; ++i)
                        xin[i] = x[i] + cs * kv[(st - 1) * NX + i];
                    for (int e = 0; e < PN; ++e)
                        Ps[e] = P[e] + cs * kPrev[e];
                    Pin = Ps;
                }
                stage_jacobian(xin, u, p, q, Pin, kv + st * NX, KP + st * PN);
            }
            for (int i = 0; i < NX; ++i)
                x[i] += (h / 6.0) * (kv[i] + 2.0 * kv[NX + i] + 2.0 * kv[2 * NX + i] + kv[3 * NX + i]);
            for (int e = 0; e < PN; ++e)
                P[e] += (h / 6.0) * (KP[e] + 2.0 * KP[PN + e] + 2.0 * KP[2 * PN + e] + KP[3 * PN + e]);
            J += w * stage_cost_derivatives(x, u, p, q, G, w, qv, Q, hess);
            if (NC)
                constraints_derivatives(x, u, p, q, P, wc, &J, qv, Q, hess);
        }
        for (int e = 0; e < PN; ++e)
            stepP[k * PN + e] = P[e];
        for (int c = 0; c < W; ++c)
            stepq[k * W + c] = qv[c];
        if (hess)
            for (int e = 0; e < W * W; ++e)
                stepQ[k * W * W + e] = Q[e];
    }
    return J;
}

double mpct_values(const double* z, const double* x0, const double* p, const double* q, const int* dims,
                   const double* scalars, double* x)
{
    const int N = dims[0], n_ctr = dims[1], n_steps = dims[2];
    const double h = scalars[0], w = scalars[1], wc = scalars[2];
    double kv[4 * NX], xin[NX];
    for (int i = 0; i < NX; ++i)
        x[i] = x0[i];
    double J = 0.0;
    for (int k = 0; k < N; ++k) {
        const double* u = z + (k < n_ctr - 1 ? k : n_ctr - 1) * NU;
        for (int s = 0; s < n_steps; ++s) {
            for (int st = 0; st < 4; ++st) {
                const double cs = kStage[st] * h;
                for (int i = 0; i < NX; ++i)
                    xin[i] = st == 0 ? x[i] : x[i] + cs * kv[(st - 1) * NX + i];
                stage_dynamics(xin, u, p, q, kv + st * NX);
            }
            for (int i = 0; i < NX; ++i)
                x[i] += (h / 6.0) * (kv[i] + 2.0 * kv[NX + i] + 2.0 * kv[2 * NX + i] + kv[3 * NX + i]);
            J += w * stage_cost(x, u, p, q);
            if (NC)
                constraints_penalty(x, u, p, q, wc, &J);
        }
    }
    return J;
}
)";

std::string rowLoop(const std::string& dst, const std::string& v, const std::string& src)
{
    return "    for (int c = 0; c < W; ++c)\n        " + dst + "[c] += " + v + " * " + src + "[c];\n";
}

} // namespace

std::string NativeKernels::source(const Model& m)
{
    const int nx = m.nx(), nu = m.nu(), nc = m.nc(), W = stageStride(nx, nu);
    const StageSparsity sp = StageSparsity::of(m);
    const std::vector<std::string> in = tapeInputs(m);
    auto num = [](int v) { return std::to_string(v); };
    auto at = [&](const char* base, int offset) { return std::string("(").append(base).append(" + ").append(num(offset)).append(")"); };
    auto out = [](const CStatements& s, int i) { return "(" + s.outputs[static_cast<size_t>(i)] + ")"; };
    std::ostringstream o;
    o << "/* Generated by MPC Tuner Workbench: the forward sweeps of ocp/OcpStagewise.cpp for one model\n"
      << "   (see ocp/OcpNative.h). Do not edit. */\n"
      << "#define _GNU_SOURCE\n#include <math.h>\n\n"
      << kCPrelude << "\n"
      << "enum { NX = " << nx << ", NU = " << nu << ", NC = " << nc << ", W = " << W << ", PN = " << nx * W << " };\n\n";

    // f and the slope of P at one RK4 stage: K = fx Pin + [0 fu]
    {
        const CStatements s = emitC(m.dynamicsJacobian(), in, "t");
        o << "static inline void stage_jacobian(" << kStageArgs << ", const double* Pin, double* k, double* K)\n{\n" << s.code;
        for (int i = 0; i < nx; ++i)
            o << "    k[" << i << "] = " << out(s, i) << ";\n";
        o << "    for (int e = 0; e < PN; ++e)\n        K[e] = 0.0;\n";
        for (const StageEntry& e : sp.fx)
            o << rowLoop(at("K", e.i * W), out(s, e.output), at("Pin", e.j * W));
        for (const StageEntry& e : sp.fu)
            o << "    K[" << e.i * W + nx + e.j << "] += " << out(s, e.output) << ";\n";
        o << "}\n\n";
    }
    {
        const CStatements s = emitC(m.dynamics(), in, "t");
        o << "static inline void stage_dynamics(" << kStageArgs << ", double* k)\n{\n" << s.code;
        for (int i = 0; i < nx; ++i)
            o << "    k[" << i << "] = " << out(s, i) << ";\n";
        o << "}\n\n";
    }
    // l; q += w G' grad l; Q += w G' Hess(l) G
    {
        const CStatements s = emitC(m.stageCostDerivatives(), in, "t");
        o << "static inline double stage_cost_derivatives(" << kStageArgs
          << ", const double* G, double w, double* qv, double* Q, int hess)\n{\n" << s.code;
        for (int i = 0; i < nx; ++i) {
            o << "    {\n        const double v = w * " << out(s, 1 + i) << ";\n";
            o << "        for (int c = 0; c < W; ++c)\n            qv[c] += v * G[" << i * W << " + c];\n    }\n";
        }
        for (int j = 0; j < nu; ++j)
            o << "    qv[" << nx + j << "] += w * " << out(s, 1 + nx + j) << ";\n";
        if (!sp.lzz.empty()) {
            o << "    if (hess) {\n";
            for (const StageEntry& e : sp.lzz)
                o << "        add_symmetric(Q, " << at("G", e.i * W) << ", " << at("G", e.j * W) << ", w * " << out(s, e.output)
                  << ", " << (e.i == e.j ? 1 : 0) << ");\n";
            o << "    }\n";
        }
        o << "    return " << out(s, 0) << ";\n}\n\n";
    }
    {
        const CStatements s = emitC(m.stageCost(), in, "t");
        o << "static inline double stage_cost(" << kStageArgs << ")\n{\n" << s.code << "    return " << out(s, 0) << ";\n}\n\n";
    }
    // soft constraints: rho_cstr max(0, c_i)^2, its row dc_i/d(x_k, u) = cx_i P + [0 cu_i]
    {
        const CStatements s = emitC(m.constraintsJacobian(), in, "t");
        o << "static inline void constraints_derivatives(" << kStageArgs
          << ", const double* P, double wc, double* J, double* qv, double* Q, int hess)\n{\n" << s.code
          << "    double row[W];\n    (void)row;\n";
        for (int ci = 0; ci < nc; ++ci) {
            o << "    {\n        const double v = " << out(s, ci) << ";\n        if (v > 0) {\n"
              << "            *J += wc * v * v;\n"
              << "            for (int c = 0; c < W; ++c)\n                row[c] = 0.0;\n";
            for (const StageEntry& e : sp.cx)
                if (e.i == ci)
                    o << "            {\n                const double a = " << out(s, e.output) << ";\n"
                      << "                for (int c = 0; c < W; ++c)\n                    row[c] += a * P[" << e.j * W
                      << " + c];\n            }\n";
            for (const StageEntry& e : sp.cu)
                if (e.i == ci)
                    o << "            row[" << nx + e.j << "] += " << out(s, e.output) << ";\n";
            o << "            for (int c = 0; c < W; ++c)\n                qv[c] += 2.0 * wc * v * row[c];\n"
              << "            if (hess)\n                add_symmetric(Q, row, row, 2.0 * wc, 1);\n        }\n    }\n";
        }
        o << "}\n\n";
    }
    {
        const CStatements s = emitC(m.constraints(), in, "t");
        o << "static inline void constraints_penalty(" << kStageArgs << ", double wc, double* J)\n{\n" << s.code;
        for (int ci = 0; ci < nc; ++ci)
            o << "    {\n        const double v = " << out(s, ci) << ";\n        if (v > 0)\n            *J += wc * v * v;\n    }\n";
        o << "}\n";
    }
    // add_symmetric is used by the stage functions: declare it first.
    std::string text = o.str();
    const std::string decl = "static inline void add_symmetric(double* Q, const double* a, const double* b, double v, int same);\n\n";
    text.insert(text.find("static inline void stage_jacobian"), decl);
    return text + kSweeps;
}

std::shared_ptr<const NativeKernels> NativeKernels::build(const Model& model, std::string& error)
{
    std::shared_ptr<const NativeLibrary> lib = NativeLibrary::compile(source(model), error);
    if (!lib)
        return nullptr;
    auto k = std::make_shared<NativeKernels>();
    k->forward = reinterpret_cast<Forward>(lib->symbol("mpct_forward"));
    k->values = reinterpret_cast<Values>(lib->symbol("mpct_values"));
    if (!k->forward || !k->values) {
        error = "the compiled library " + lib->path() + " lacks the sweep functions";
        return nullptr;
    }
    k->m_lib = std::move(lib);
    return k;
}

const std::string& NativeKernels::path() const { return m_lib->path(); }

// Model's lazily built kernels live here, with the code they run.
void Model::ensureNative() const
{
    std::call_once(m_nativeOnce, [this] {
        const char* env = std::getenv("MPCT_NATIVE");
        if (env && std::string(env) == "0") {
            m_nativeStatus = "interpreted (MPCT_NATIVE=0)";
            return;
        }
        std::string error;
        m_native = NativeKernels::build(*this, error);
        m_nativeStatus = m_native ? "native (" + m_native->path() + ")" : "interpreted: " + error;
    });
}

const NativeKernels* Model::nativeKernels() const
{
    ensureNative();
    return m_native.get();
}

const std::string& Model::nativeStatus() const
{
    ensureNative();
    return m_nativeStatus;
}

} // namespace mpct
