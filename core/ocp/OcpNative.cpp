// The generated C mirrors Ocp::evaluateValues, Ocp::forwardSweep and the backward sweeps of
// Ocp::stagewise (OcpStagewise.cpp) statement for statement: same operations, same order, so
// that the results are bitwise equal. A change to one must be made to the other; the tests
// Ocp.NativeSweepsGiveTheInterpretersBits and ClosedLoop.NativeAndInterpretedSweeps... compare
// them with ==.
#include "ocp/OcpNative.h"

#include "base/NativeLibrary.h"
#include "expr/CSource.h"
#include "ocp/Ocp.h"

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
// The opening of a stage function's body. Not every stage function reads all of x, u, p and q:
// it says so (an unused parameter is a warning of -Wextra, and an exported controller builds with
// warnings as errors).
const char* const kStageBody = "\n{\n    (void)x;\n    (void)u;\n    (void)p;\n    (void)q;\n";

// Model-independent parts: the Hessian update and the sweeps. NX, NU, NC, W, PN, the row types
// and the stage functions are defined before this text.
const char* const kSweeps = R"(
/* Q (W x W) += v (a b' + b a') / (1 + same), as addSymmetric in OcpStagewise.cpp; a row
   operation is the interpreter's loop over the columns, element for element */
static inline void add_symmetric(row_t* Q, const row_t* a, const row_t* b, double v, int same)
{
    for (int i = 0; i < W; ++i) {
        const double ai = (*a)[i], bi = (*b)[i];
        if (same) {
            if (ai == 0.0)
                continue;
            const double w = v * ai;
            Q[i] += w * *a;
        } else {
            if (ai == 0.0 && bi == 0.0)
                continue;
            Q[i] += v * (ai * *b + bi * *a);
        }
    }
}

static const double kStage[4] = {0.0, 0.5, 0.5, 1.0};

/* The rows of P, its RK4 slopes and Q are whole vectors (row_t), held in registers where
   the machine has enough of them. */
static double mpct_forward(const double* z, const double* x0, const double* p, const double* q, const int* dims,
                    const double* scalars, double* x, double* stepP, double* stepq, double* stepQ)
{
    const int N = dims[0], n_ctr = dims[1], n_steps = dims[2], hess = dims[3];
    const double h = scalars[0], w = scalars[1], wc = scalars[2];
    row_t G[W], Ps[NX], KP[2][NX], Ksum[NX], qv, Q[W];
    double kv[4 * NX], xin[NX];
    row_t* P = G; /* the top NX rows of G = [P; 0 I] */
    for (int i = 0; i < W; ++i)
        G[i] = (row_t){0.0};
    for (int i = 0; i < NX; ++i) /* written at each sub-step's first stage before it is read; set here so */
        Ksum[i] = (row_t){0.0};  /* that no compiler takes it for uninitialised (GCC 12 at -O3 did) */
    for (int j = NX; j < NX + NU; ++j)
        G[j][j] = 1.0;
    for (int i = 0; i < NX; ++i)
        x[i] = x0[i];
    double J = 0.0;
    for (int k = 0; k < N; ++k) {
        const double* u = z + (k < n_ctr - 1 ? k : n_ctr - 1) * NU;
        for (int i = 0; i < NX; ++i) {
            P[i] = (row_t){0.0};
            P[i][i] = 1.0;
        }
        qv = (row_t){0.0};
        if (hess)
            for (int i = 0; i < W; ++i)
                Q[i] = (row_t){0.0};
        for (int s = 0; s < n_steps; ++s) {
            /* The slope of P at each stage is needed by the next stage only, and the weighted
               sum K0 + 2 K1 + 2 K2 + K3 is formed as it goes, left to right as the interpreter
               adds it: two slopes live at a time instead of four. */
            for (int st = 0; st < 4; ++st) {
                const double cs = kStage[st] * h;
                const row_t* Pin = P;
                row_t* K = KP[st & 1];
                if (st == 0) {
                    for (int i = 0; i < NX; ++i)
                        xin[i] = x[i];
                } else {
                    const row_t* Kprev = KP[(st - 1) & 1];
                    for (int i = 0; i < NX; ++i)
                        xin[i] = x[i] + cs * kv[(st - 1) * NX + i];
                    for (int i = 0; i < NX; ++i)
                        Ps[i] = P[i] + cs * Kprev[i];
                    Pin = Ps;
                }
                stage_jacobian(xin, u, p, q, Pin, kv + st * NX, K);
                for (int i = 0; i < NX; ++i)
                    Ksum[i] = st == 0 ? K[i] : Ksum[i] + (st == 3 ? K[i] : 2.0 * K[i]);
            }
            for (int i = 0; i < NX; ++i)
                x[i] += (h / 6.0) * (kv[i] + 2.0 * kv[NX + i] + 2.0 * kv[2 * NX + i] + kv[3 * NX + i]);
            for (int i = 0; i < NX; ++i)
                P[i] += (h / 6.0) * Ksum[i];
            J += w * stage_cost_derivatives(x, u, p, q, G, w, &qv, Q, hess);
            if (NC)
                constraints_derivatives(x, u, p, q, P, wc, &J, &qv, Q, hess);
        }
        memcpy(stepP + k * PN, P, sizeof(double) * PN);
        memcpy(stepq + k * W, &qv, sizeof(double) * W);
        if (hess)
            memcpy(stepQ + k * W * W, Q, sizeof(double) * W * W);
    }
    return J;
}

static double mpct_values(const double* z, const double* x0, const double* p, const double* q, const int* dims,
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

/* J(z) with the terminal penalty; scalars = {h, w, wc, rho_f} */
MPCT_API double mpct_cost(const double* z, const double* x0, const double* p, const double* q, const int* dims,
                 const double* scalars, double* x)
{
    static const double u0[NU > 0 ? NU : 1];
    const double J = mpct_values(z, x0, p, q, dims, scalars, x);
    return J + scalars[3] * terminal_cost(x, u0, p, q);
}

/* J(z), its gradient and, if hess, the condensed Gauss-Newton Hessian (column-major); the
   backward sweeps of Ocp::stagewise. dims = {N, n_ctr, n_steps, nz};
   scalars = {h, w, wc, rho_f}; buffers stepP [N PN], stepq [N W], stepQ [N W W], S0, S1 [NX nzp]. */
MPCT_API double mpct_evaluate(const double* z, const double* x0, const double* p, const double* q,
                              const int* dims, const double* scalars, double* grad, double* hess, double* x,
                              double* stepP, double* stepq, double* stepQ, double* S0, double* S1)
{
    static const double u0[NU > 0 ? NU : 1];
    const int N = dims[0], n_ctr = dims[1], nz = dims[3];
    const double rho_f = scalars[3];
    const int fdims[4] = {N, n_ctr, dims[2], hess != 0};
    double J = mpct_forward(z, x0, p, q, fdims, scalars, x, stepP, stepq, stepQ);
    double lam[NX], Wm[NX * NX], psix[NX], psixx[NX * NX];
    J += rho_f * terminal_derivatives(x, u0, p, q, psix, psixx);
    for (int i = 0; i < NX; ++i) {
        lam[i] = rho_f * psix[i];
        if (hess)
            for (int j = 0; j < NX; ++j)
                Wm[i * NX + j] = rho_f * psixx[i * NX + j];
    }

    for (int i = 0; i < nz; ++i)
        grad[i] = 0.0;
    /* the step buffers hold rows of W doubles: read and written as whole rows */
    for (int k = N - 1; k >= 0; --k) {
        const int bnu = (k < n_ctr - 1 ? k : n_ctr - 1) * NU;
        const row_u* Pk = (const row_u*)(stepP + k * PN);
        row_t vt = *(const row_u*)(stepq + k * W);
        for (int i = 0; i < NX; ++i)
            vt += Pk[i] * lam[i];
        for (int j = 0; j < NU; ++j)
            grad[bnu + j] += vt[NX + j];
        for (int i = 0; i < NX; ++i)
            lam[i] = vt[i];
        if (!hess)
            continue;
        row_u* Qk = (row_u*)(stepQ + k * W * W);
        row_t T[NX];
        for (int i = 0; i < NX; ++i) {
            T[i] = (row_t){0.0};
            for (int j = 0; j < NX; ++j)
                T[i] += Wm[i * NX + j] * Pk[j];
        }
        for (int i = 0; i < NX; ++i)
            for (int a = 0; a < W; ++a) {
                const double pa = Pk[i][a];
                if (pa == 0.0)
                    continue;
                Qk[a] += pa * T[i];
            }
        for (int i = 0; i < NX; ++i)
            for (int j = 0; j < NX; ++j)
                Wm[i * NX + j] = Qk[i][j];
    }
    if (!hess)
        return J;

    /* condensed Hessian from S_k = d x_k / dz, rows padded to nzp (a multiple of 8) so that the
       sums run over whole blocks of columns in registers; each sum in the order of the C++ code.
       Columns at and beyond ncol are structurally zero: computing them only writes zeros. */
    for (int e = 0; e < nz * nz; ++e)
        hess[e] = 0.0;
    const int nzp = (nz + 7) & ~7;
    double* S = S0;
    double* Sn = S1;
    for (int e = 0; e < NX * nzp; ++e) {
        S[e] = 0.0;
        Sn[e] = 0.0;
    }
    double sums[NU > 0 ? NU : 1][nzp]; /* a few hundred bytes: nz = n_ctr nu */
    for (int k = 0; k < N; ++k) {
        const int b = k < n_ctr - 1 ? k : n_ctr - 1, bnu = b * NU, ncol = (b + 1) * NU, ncolp = (ncol + 7) & ~7;
        const double* Pk = stepP + k * PN;
        const double* Qk = stepQ + k * W * W;
        if (k > 0) {
            for (int j = 0; j < NU; ++j)
                for (int c0 = 0; c0 < ncolp; c0 += 8) {
                    block_t acc = {0.0};
                    for (int i = 0; i < NX; ++i)
                        acc += *(const block_u*)(S + i * nzp + c0) * Qk[i * W + NX + j];
                    *(block_u*)(&sums[j][c0]) = acc;
                }
            for (int col = 0; col < ncol; ++col)
                for (int j = 0; j < NU; ++j) {
                    hess[col + (bnu + j) * nz] += sums[j][col];
                    hess[bnu + j + col * nz] += sums[j][col];
                }
        }
        for (int i = 0; i < NU; ++i)
            for (int j = 0; j < NU; ++j)
                hess[bnu + i + (bnu + j) * nz] += Qk[(NX + i) * W + NX + j];
        if (k == N - 1)
            break;
        for (int i = 0; i < NX; ++i) {
            double* Si = Sn + i * nzp;
            for (int c0 = 0; c0 < ncolp; c0 += 8) {
                block_t acc = {0.0};
                if (k > 0)
                    for (int l = 0; l < NX; ++l)
                        acc += Pk[i * W + l] * *(const block_u*)(S + l * nzp + c0);
                *(block_u*)(Si + c0) = acc;
            }
            for (int j = 0; j < NU; ++j)
                Si[bnu + j] += Pk[i * W + NX + j];
        }
        double* t = S;
        S = Sn;
        Sn = t;
    }
    return J;
}
)";

/// A row vector literal, zero but for the given (column, expression) entries. Adding it to a
/// row changes the other columns by + 0.0, which leaves every value as it was (the sweeps' rows
/// start at +0 and sums of doubles never give -0), and it avoids storing single lanes into a
/// vector that is loaded whole right after (a stall of the store forwarding).
std::string rowWith(int width, const std::vector<std::pair<int, std::string>>& entries)
{
    std::vector<std::string> lanes(static_cast<size_t>(width), "0.0");
    for (const auto& [c, v] : entries)
        lanes[static_cast<size_t>(c)] = v;
    std::string r = "(row_t){";
    for (int c = 0; c < width; ++c)
        r.append(c ? ", " : "").append(lanes[static_cast<size_t>(c)]);
    return r + "}";
}

} // namespace

namespace {

/// The C text of one model's stage functions, part by part (NativeKernels::source).
class StageText {
public:
    explicit StageText(const Model& m)
        : m(m), nx(m.nx()), nu(m.nu()), nc(m.nc()), W(stageStride(nx, nu)), sp(StageSparsity::of(m)), in(tapeInputs(m))
    {
    }
    void preamble(std::ostream& o) const;
    /// f and the slope of P at one RK4 stage: K = fx Pin + [0 fu]; f alone.
    void dynamics(std::ostream& o) const;
    /// l; q += w G' grad l; Q += w G' Hess(l) G; l alone.
    void stageCost(std::ostream& o) const;
    /// rho_cstr max(0, c_i)^2 and its row dc_i/d(x_k, u) = cx_i P + [0 cu_i]; the penalty alone.
    void constraints(std::ostream& o) const;
    /// Psi, and Psi with its gradient and Hessian.
    void terminal(std::ostream& o) const;

private:
    static std::string out(const CStatements& s, int i) { return "(" + s.outputs[static_cast<size_t>(i)] + ")"; }
    CStatements emit(const Tape& t) const { return emitC(t, in, "t"); }

    const Model& m;
    const int nx, nu, nc, W;
    const StageSparsity sp;
    const std::vector<std::string> in;
};

void StageText::preamble(std::ostream& o) const
{
    o << "/* Generated by MPC Tuner Workbench: the sweeps of ocp/OcpStagewise.cpp for one model\n"
      << "   (see ocp/OcpNative.h). Do not edit. */\n"
      << "#include <math.h>\n#include <string.h>\n\n"
      << "/* linkage of mpct_cost and mpct_evaluate: external in the tool's library, static in an\n"
      << "   exported controller */\n#ifndef MPCT_API\n#define MPCT_API\n#endif\n\n"
      << "@PRELUDE@"
      << "enum { NX = " << nx << ", NU = " << nu << ", NC = " << nc << ", W = " << W << ", PN = " << nx * W << " };\n"
      << "/* one row of the (x, u) matrices; W is a power of two, as vector types need */\n"
      << "typedef double row_t __attribute__((vector_size(" << 8 * W << ")));\n"
      << "/* the same, at any address of a double (the workspace's buffers) */\n"
      << "typedef double row_u __attribute__((vector_size(" << 8 * W << "), aligned(8), may_alias));\n"
      << "/* eight columns of d x / dz */\n"
      << "typedef double block_t __attribute__((vector_size(64)));\n"
      << "typedef double block_u __attribute__((vector_size(64), aligned(8), may_alias));\n\n";
}

void StageText::dynamics(std::ostream& o) const
{
    {
        const CStatements s = emit(m.dynamicsJacobian());
        o << "static inline void stage_jacobian(" << kStageArgs << ", const row_t* Pin, double* k, row_t* K)"
          << kStageBody << s.code;
        for (int i = 0; i < nx; ++i)
            o << "    k[" << i << "] = " << out(s, i) << ";\n";
        o << "    for (int i = 0; i < NX; ++i)\n        K[i] = (row_t){0.0};\n";
        for (const StageEntry& e : sp.fx)
            o << "    K[" << e.i << "] += " << out(s, e.output) << " * Pin[" << e.j << "];\n";
        for (int i = 0; i < nx; ++i) {
            std::vector<std::pair<int, std::string>> u;
            for (const StageEntry& e : sp.fu)
                if (e.i == i)
                    u.emplace_back(nx + e.j, out(s, e.output));
            if (!u.empty())
                o << "    K[" << i << "] += " << rowWith(W, u) << ";\n";
        }
        o << "}\n\n";
    }
    {
        const CStatements s = emit(m.dynamics());
        o << "static inline void stage_dynamics(" << kStageArgs << ", double* k)" << kStageBody << s.code;
        for (int i = 0; i < nx; ++i)
            o << "    k[" << i << "] = " << out(s, i) << ";\n";
        o << "}\n\n";
    }
}

void StageText::stageCost(std::ostream& o) const
{
    {
        const CStatements s = emit(m.stageCostDerivatives());
        o << "static inline double stage_cost_derivatives(" << kStageArgs
          << ", const row_t* G, double w, row_t* qv, row_t* Q, int hess)" << kStageBody << s.code;
        for (int i = 0; i < nx; ++i)
            o << "    {\n        const double v = w * " << out(s, 1 + i) << ";\n        *qv += v * G[" << i
              << "];\n    }\n";
        {
            std::vector<std::pair<int, std::string>> u;
            for (int j = 0; j < nu; ++j)
                u.emplace_back(nx + j, "w * " + out(s, 1 + nx + j));
            o << "    *qv += " << rowWith(W, u) << ";\n";
        }
        if (!sp.lzz.empty()) {
            o << "    if (hess) {\n";
            for (const StageEntry& e : sp.lzz)
                o << "        add_symmetric(Q, &G[" << e.i << "], &G[" << e.j << "], w * " << out(s, e.output) << ", "
                  << (e.i == e.j ? 1 : 0) << ");\n";
            o << "    }\n";
        }
        o << "    return " << out(s, 0) << ";\n}\n\n";
    }
    {
        const CStatements s = emit(m.stageCost());
        o << "static inline double stage_cost(" << kStageArgs << ")" << kStageBody << s.code << "    return "
          << out(s, 0) << ";\n}\n\n";
    }
}

void StageText::constraints(std::ostream& o) const
{
    {
        const CStatements s = emit(m.constraintsJacobian());
        o << "static inline void constraints_derivatives(" << kStageArgs
          << ", const row_t* P, double wc, double* J, row_t* qv, row_t* Q, int hess)" << kStageBody << s.code;
        if (nc == 0) // a problem without soft constraints: nothing to add, and no warning for it
            o << "    (void)P;\n    (void)wc;\n    (void)J;\n    (void)qv;\n    (void)Q;\n    (void)hess;\n";
        for (int ci = 0; ci < nc; ++ci) {
            o << "    {\n        const double v = " << out(s, ci) << ";\n        if (v > 0) {\n"
              << "            *J += wc * v * v;\n            row_t row = {0.0};\n";
            for (const StageEntry& e : sp.cx)
                if (e.i == ci)
                    o << "            row += " << out(s, e.output) << " * P[" << e.j << "];\n";
            std::vector<std::pair<int, std::string>> u;
            for (const StageEntry& e : sp.cu)
                if (e.i == ci)
                    u.emplace_back(nx + e.j, out(s, e.output));
            if (!u.empty())
                o << "            row += " << rowWith(W, u) << ";\n";
            o << "            *qv += 2.0 * wc * v * row;\n"
              << "            if (hess)\n                add_symmetric(Q, &row, &row, 2.0 * wc, 1);\n        }\n    "
                 "}\n";
        }
        o << "}\n\n";
    }
    {
        const CStatements s = emit(m.constraints());
        o << "static inline void constraints_penalty(" << kStageArgs << ", double wc, double* J)" << kStageBody
          << s.code;
        if (nc == 0)
            o << "    (void)wc;\n    (void)J;\n";
        for (int ci = 0; ci < nc; ++ci)
            o << "    {\n        const double v = " << out(s, ci)
              << ";\n        if (v > 0)\n            *J += wc * v * v;\n    }\n";
        o << "}\n";
    }
}

void StageText::terminal(std::ostream& o) const
{
    {
        const CStatements s = emit(m.terminalCost());
        o << "\nstatic inline double terminal_cost(" << kStageArgs << ")" << kStageBody << s.code << "    return "
          << out(s, 0) << ";\n}\n\n";
    }
    {
        const CStatements s = emit(m.terminalCostDerivatives());
        o << "static inline double terminal_derivatives(" << kStageArgs << ", double* psix, double* psixx)"
          << kStageBody << s.code;
        for (int i = 0; i < nx; ++i)
            o << "    psix[" << i << "] = " << out(s, 1 + i) << ";\n";
        for (int i = 0; i < nx * nx; ++i)
            o << "    psixx[" << i << "] = " << out(s, 1 + nx + i) << ";\n";
        o << "    return " << out(s, 0) << ";\n}\n";
    }
}

} // namespace

std::string NativeKernels::source(const Model& m)
{
    const StageText stage(m);
    std::ostringstream o;
    stage.preamble(o);
    stage.dynamics(o);
    stage.stageCost(o);
    stage.constraints(o);
    stage.terminal(o);
    // add_symmetric is used by the stage functions: declare it first.
    std::string text = o.str();
    const std::string decl =
        "static inline void add_symmetric(row_t* Q, const row_t* a, const row_t* b, double v, int same);\n\n";
    text.insert(text.find("static inline void stage_jacobian"), decl);
    // The prelude's helpers only when the model calls them (an unused static function is a
    // warning for some compilers, and the exported controller builds with -Werror).
    const size_t at = text.find("@PRELUDE@");
    const bool helpers = text.find("mpct_powi(") != std::string::npos || text.find("mpct_sin(") != std::string::npos ||
                         text.find("mpct_cos(") != std::string::npos || text.find("mpct_sincos(") != std::string::npos;
    text.replace(at, 9, helpers ? std::string(kCPrelude) + "\n" : "");
    return text + kSweeps;
}

std::string NativeKernels::modelIndependentSource() { return std::string(kCPrelude) + kSweeps; }

int NativeKernels::instructions(const Model& m)
{
    int n = 0;
    for (const Tape* t : {&m.dynamics(), &m.dynamicsJacobian(), &m.stageCost(), &m.stageCostDerivatives(),
                          &m.constraints(), &m.constraintsJacobian(), &m.terminalCost(), &m.terminalCostDerivatives()})
        n += t->numInstructions();
    return n;
}

std::shared_ptr<const NativeKernels> NativeKernels::build(const Model& model, std::string& error)
{
    if (const int n = instructions(model); n > kMaxInstructions) {
        error = "the model has " + std::to_string(n) + " instructions, more than the " +
                std::to_string(kMaxInstructions) +
                " compiled natively (the C compiler's time grows faster than the code)";
        return nullptr;
    }
    std::shared_ptr<const NativeLibrary> lib = NativeLibrary::compile(source(model), error);
    if (!lib)
        return nullptr;
    auto k = std::make_shared<NativeKernels>();
    k->evaluate = reinterpret_cast<Evaluate>(lib->symbol("mpct_evaluate"));
    k->cost = reinterpret_cast<Cost>(lib->symbol("mpct_cost"));
    if (!k->evaluate || !k->cost) {
        error = "the compiled library " + lib->path() + " lacks the sweep functions";
        return nullptr;
    }
    k->m_lib = std::move(lib);
    return k;
}

const std::string& NativeKernels::path() const { return m_lib->path(); }

} // namespace mpct
