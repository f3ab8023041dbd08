#include "store/ControllerExport.h"

#include "base/Machine.h"
#include "expr/CSource.h"
#include "ocp/Ocp.h"
#include "ocp/OcpModel.h"
#include "ocp/OcpNative.h"
#include "solver/FastSolverSource.h"
#include "solver/mpct_fast_solver.h"
#include "store/ProjectStore.h"
#include "store/StoreError.h"
#include "store/StudyRecord.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace mpct {

namespace {

/// A C initialiser {a, b, ...} of exact literals; {0} for an empty list (C99 has no empty arrays).
std::string initialiser(const std::vector<double>& v)
{
    if (v.empty())
        return "{0.0}";
    std::string s = "{";
    for (size_t i = 0; i < v.size(); ++i)
        s.append(i ? ", " : "").append(cLiteral(v[i]));
    return s + "}";
}

/// The solver's C text without its include of itself (the controller holds both parts).
std::string solverText()
{
    std::string header = fastSolverHeaderText(), source = fastSolverSourceText();
    const std::string self = "#include \"solver/mpct_fast_solver.h\"\n";
    if (const size_t at = source.find(self); at != std::string::npos)
        source.erase(at, self.size());
    return header + "\n" + source;
}

/// The sweeps as the study's native library is compiled from them; where the C library lacks
/// the GNU sincos, sin and cos (glibc computes sincos as it computes them).
std::string sweepsText(const Model& model)
{
    std::string text = NativeKernels::source(model);
    if (text.find("sincos(") == std::string::npos)
        return text;
    const std::string after = "#include <string.h>\n";
    const size_t at = text.find(after);
    if (at != std::string::npos)
        text.insert(at + after.size(), "#if !defined(__GLIBC__)\n"
                                       "/* sincos is a GNU extension: elsewhere, sin and cos */\n"
                                       "#define sincos mpct_sincos\n"
                                       "static void mpct_sincos(double x, double* s, double* c)\n"
                                       "{\n    *s = sin(x);\n    *c = cos(x);\n}\n#endif\n");
    return text;
}

// The controller's own code, after the sweeps and the solver; the constants come before it.
const char* const kControllerGlue = R"(
/* ---- the controller: warm start by shifting, the solver on the sweeps (sim/Controller.cpp) ---- */

static double mpct_cb_evaluate(void* user, const double* z, double* grad, double* hess)
{
    mpct_controller* c = (mpct_controller*)user;
    return mpct_evaluate(z, c->x_now, c->p_now, c->q_now, mpct_dims, mpct_scalars, grad, hess, c->x, c->stepP,
                         c->stepq, c->stepQ, c->S0, c->S1);
}

static double mpct_cb_cost(void* user, const double* z)
{
    mpct_controller* c = (mpct_controller*)user;
    return mpct_cost(z, c->x_now, c->p_now, c->q_now, mpct_dims, mpct_scalars, c->x);
}

static void mpct_fill_stats(const mpct_fast_work* w, double cost, mpct_stats* s)
{
    s->iterations = w->iterations;
    s->cost_evaluations = w->cost_evaluations;
    s->gradient_evaluations = 0;
    s->hessian_evaluations = w->hessian_evaluations;
    s->sub_steps = MPCT_N_PRED * MPCT_N_STEPS;
    s->steps = MPCT_N_PRED;
    s->nz = MPCT_NZ;
    s->factorisations = w->factorisations;
    s->qp_steps = w->qp_steps;
    s->cost = cost;
}

static int mpct_cb_stop(void* user, const mpct_fast_work* w)
{
    mpct_controller* c = (mpct_controller*)user;
    mpct_stats s;
    mpct_fill_stats(w, 0.0, &s);
    return c->budget(c->budget_user, &s);
}

void mpct_controller_init(mpct_controller* c, const double* p, const double* q)
{
    int i;
    memset(c, 0, sizeof *c);
    for (i = 0; i < MPCT_NP; ++i)
        c->p[i] = p ? p[i] : mpct_p_nominal[i];
    for (i = 0; i < MPCT_NQ; ++i)
        c->q[i] = q ? q[i] : mpct_q_nominal[i];
    mpct_controller_reset(c);
}

void mpct_controller_reset(mpct_controller* c)
{
    int i;
    for (i = 0; i < MPCT_NZ; ++i)
        c->warm[i] = mpct_z_first[i];
}

void mpct_controller_set_budget(mpct_controller* c, mpct_budget_hook hook, void* user)
{
    c->budget = hook;
    c->budget_user = user;
}

mpct_status mpct_controller_step(mpct_controller* c, const double* x, const double* p, const double* q, double* u,
                                 mpct_stats* stats)
{
    mpct_fast_problem problem;
    mpct_fast_work work;
    mpct_fast_status status;
    double cost = 0.0;
    int b, j;
    problem.evaluate = mpct_cb_evaluate;
    problem.cost = mpct_cb_cost;
    problem.stop = c->budget ? mpct_cb_stop : 0;
    problem.user = c;
    c->x_now = x;
    c->p_now = p ? p : c->p;
    c->q_now = q ? q : c->q;
    for (j = 0; j < MPCT_NZ; ++j)
        c->z[j] = c->warm[j];
    status = mpct_fast_solve(&problem, MPCT_NZ, mpct_z_min, mpct_z_max, c->z, &cost, MPCT_MAX_ITER, MPCT_TOL,
                             c->scratch, c->free_idx, &work, 0);
    for (j = 0; j < MPCT_NU; ++j)
        u[j] = c->z[j];
    /* the next warm start: the solution shifted by one block, the last block repeated */
    for (b = 0; b < MPCT_N_CTR; ++b) {
        const int src = b + 1 < MPCT_N_CTR ? b + 1 : MPCT_N_CTR - 1;
        for (j = 0; j < MPCT_NU; ++j)
            c->warm[b * MPCT_NU + j] = c->z[src * MPCT_NU + j];
    }
    if (stats)
        mpct_fill_stats(&work, cost, stats);
    c->x_now = c->p_now = c->q_now = 0;
    return (mpct_status)status;
}

void mpct_model_dynamics(const double* x, const double* u, const double* p, const double* q, double* dxdt)
{
    stage_dynamics(x, u, p, q, dxdt);
}
)";

const char* const kReplay = R"(/* replay.c: the closed loop the study simulated, with the exported controller.
   Generated by MPC Tuner Workbench; see README.md.

     replay [--x0 V,...] [--p V,...] [--q V,...] [--T SECONDS] [--loop N]   plant simulated by RK4
     replay --states FILE [--p V,...] [--q V,...] [--loop N]                 measured states

   Values are comma-separated, as many as the problem has. Without --states the plant starts at
   x0 with parameters p (default: nominal) and runs for T (default: the certified T) exactly as
   in the study: kappa plant steps of RK4 at tau per controller update; the controller assumes
   the nominal parameters if the study's did (MPCT_NOMINAL_MODEL), else the plant's. With
   --states, each line of FILE is one measured state (a header line is skipped) and the
   controller steps once per line. Writes CSV on stdout: one row per update with the state, u(k),
   the work counters and the solve's thread CPU time in seconds, the columns
   `mpctuner calibrate --from-times` reads. */
#define _POSIX_C_SOURCE 199309L
#include "mpct_controller.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define ONE(n) ((n) > 0 ? (n) : 1)

static double cpu_seconds(void)
{
#ifdef CLOCK_THREAD_CPUTIME_ID
    struct timespec ts;
    if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) == 0)
        return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
#endif
    return (double)clock() / CLOCKS_PER_SEC;
}

/* n comma-separated numbers; 0 and a message if the text is not that */
static int parse_values(const char* what, const char* text, double* v, int n)
{
    const char* s = text;
    int i;
    for (i = 0; i < n; ++i) {
        char* end;
        v[i] = strtod(s, &end);
        if (end == s || (i + 1 < n && *end != ',') || (i + 1 == n && *end != '\0' && *end != '\n' && *end != '\r')) {
            fprintf(stderr, "replay: %s needs %d comma-separated numbers, got \"%s\"\n", what, n, text);
            return 0;
        }
        s = end + 1;
    }
    return 1;
}

/* The study's plant step (core/ocp/Rk4.cpp): one RK4 step of length h; task parameters do not
   enter the plant (they are zero there). */
static void plant_step(double* x, const double* u, const double* p, double h)
{
    static const double q0[ONE(MPCT_NQ)];
    double x0[MPCT_NX], in[MPCT_NX], k[4][MPCT_NX];
    const double c[4] = {0.0, 0.5 * h, 0.5 * h, h};
    int s, i;
    for (i = 0; i < MPCT_NX; ++i)
        x0[i] = x[i];
    for (s = 0; s < 4; ++s) {
        for (i = 0; i < MPCT_NX; ++i)
            in[i] = x0[i] + (s ? c[s] * k[s - 1][i] : 0.0);
        mpct_model_dynamics(in, u, p, q0, k[s]);
    }
    for (i = 0; i < MPCT_NX; ++i)
        x[i] = x0[i] + h / 6.0 * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
}

static void header(void)
{
    int i;
    printf("loop,k,t");
    for (i = 0; i < MPCT_NX; ++i)
        printf(",x%d", i);
    for (i = 0; i < MPCT_NU; ++i)
        printf(",u%d", i);
    printf(",iterations,cost_evaluations,gradient_evaluations,hessian_evaluations,sub_steps,steps,nz,"
           "factorisations,qp_steps,seconds,status,cost\n");
}

static void row(int loop, int k, double t, const double* x, const double* u, const mpct_stats* s, double seconds,
                mpct_status status)
{
    int i;
    printf("%d,%d,%.17g", loop, k, t);
    for (i = 0; i < MPCT_NX; ++i)
        printf(",%.17g", x[i]);
    for (i = 0; i < MPCT_NU; ++i)
        printf(",%.17g", u[i]);
    printf(",%d,%d,%d,%d,%d,%d,%d,%d,%d,%.9g,%d,%.17g\n", s->iterations, s->cost_evaluations, s->gradient_evaluations,
           s->hessian_evaluations, s->sub_steps, s->steps, s->nz, s->factorisations, s->qp_steps, seconds, (int)status,
           s->cost);
}

static int failed(mpct_status s, const mpct_stats* st, const double* u, double t)
{
    int i, bad = s == MPCT_EVALUATION_ERROR || s == MPCT_FAILED || !isfinite(st->cost);
    for (i = 0; i < MPCT_NU; ++i)
        bad = bad || !isfinite(u[i]);
    if (bad)
        fprintf(stderr, "replay: the solve failed (status %d) at t = %g s\n", (int)s, t);
    return bad;
}

int main(int argc, char** argv)
{
    static mpct_controller ctrl; /* about sizeof(mpct_controller) bytes: too large for some stacks */
    double x[MPCT_NX], p[ONE(MPCT_NP)], q[ONE(MPCT_NQ)], u[MPCT_NU], T = MPCT_T;
    const char* states = 0;
    int have_x0 = 0, loop = 0, i, k;
    mpct_stats st;
    mpct_controller_init(&ctrl, 0, 0);
    for (i = 0; i < MPCT_NX; ++i)
        x[i] = 0.0;
    for (i = 0; i < MPCT_NP; ++i)
        p[i] = ctrl.p[i];
    for (i = 0; i < MPCT_NQ; ++i)
        q[i] = ctrl.q[i];
    for (i = 1; i < argc; ++i) {
        const char* a = argv[i];
        const char* v = i + 1 < argc ? argv[i + 1] : 0;
        if (!v) {
            fprintf(stderr, "replay: %s needs a value (see the top of replay.c)\n", a);
            return 1;
        }
        ++i;
        if (!strcmp(a, "--x0")) {
            if (!parse_values(a, v, x, MPCT_NX))
                return 1;
            have_x0 = 1;
        } else if (!strcmp(a, "--p")) {
            if (!parse_values(a, v, p, MPCT_NP))
                return 1;
        } else if (!strcmp(a, "--q")) {
            if (!parse_values(a, v, q, MPCT_NQ))
                return 1;
        } else if (!strcmp(a, "--T")) {
            if (!parse_values(a, v, &T, 1) || !(T > 0)) {
                fprintf(stderr, "replay: --T must be positive\n");
                return 1;
            }
        } else if (!strcmp(a, "--loop")) {
            loop = atoi(v);
        } else if (!strcmp(a, "--states")) {
            states = v;
        } else {
            fprintf(stderr, "replay: unknown option %s (see the top of replay.c)\n", a);
            return 1;
        }
    }
    header();
    if (states) {
        char line[65536];
        FILE* f = fopen(states, "r");
        int first = 1;
        if (!f) {
            fprintf(stderr, "replay: cannot open %s\n", states);
            return 1;
        }
        for (k = 0; fgets(line, sizeof line, f); first = 0) {
            double t0, seconds;
            mpct_status s;
            if (line[0] == '\n' || line[0] == '\r' || line[0] == '\0')
                continue;
            if (first && !(line[0] == '-' || line[0] == '+' || line[0] == '.' || (line[0] >= '0' && line[0] <= '9')))
                continue; /* a header */
            if (!parse_values(states, line, x, MPCT_NX)) {
                fclose(f);
                return 1;
            }
            t0 = cpu_seconds();
            s = mpct_controller_step(&ctrl, x, p, q, u, &st);
            seconds = cpu_seconds() - t0;
            row(loop, k, k * MPCT_TAU_U, x, u, &st, seconds, s);
            if (failed(s, &st, u, k * MPCT_TAU_U)) {
                fclose(f);
                return 2;
            }
            ++k;
        }
        fclose(f);
        return 0;
    }
    if (!have_x0) {
        fprintf(stderr, "replay: give --x0 (or --states FILE)\n");
        return 1;
    }
    {
        const int m = (int)lround(T / MPCT_TAU_U) > 1 ? (int)lround(T / MPCT_TAU_U) : 1;
        const double* pc = MPCT_NOMINAL_MODEL ? ctrl.p : p;
        double t = 0.0;
        for (k = 0; k < m; ++k) {
            double t0, seconds;
            mpct_status s;
            int j;
            for (j = 0; j < MPCT_NX; ++j)
                if (!isfinite(x[j])) {
                    fprintf(stderr, "replay: non-finite state at t = %g s\n", t);
                    return 2;
                }
            t0 = cpu_seconds();
            s = mpct_controller_step(&ctrl, x, pc, q, u, &st);
            seconds = cpu_seconds() - t0;
            row(loop, k, t, x, u, &st, seconds, s);
            if (failed(s, &st, u, t))
                return 2;
            for (j = 0; j < MPCT_KAPPA; ++j) {
                plant_step(x, u, p, MPCT_TAU);
                t += MPCT_TAU;
            }
        }
    }
    return 0;
}
)";

const char* const kMakefile = R"(# Builds the exported controller and its replay in C99 with GCC or Clang (their vector
# extensions) and libm.
# -ffp-contract=off keeps every operation rounded as written (no fused multiply-adds) and
# -fno-tree-slp-vectorize stops GCC from forming fused add-subtracts all the same: the study's code
# was compiled so, and the results are then the study's, bit for bit (README.md). Never -ffast-math.
CC ?= cc
# the target's instruction set, e.g. ARCH=-march=native when building on the target itself
ARCH ?=
CFLAGS ?= -std=c99 -O3 $(ARCH) -ffp-contract=off -fno-tree-slp-vectorize -fno-math-errno -fno-trapping-math \
  -Wall -pedantic

replay: replay.c mpct_controller.c mpct_controller.h
	$(CC) $(CFLAGS) -o $@ replay.c mpct_controller.c -lm

mpct_controller.o: mpct_controller.c mpct_controller.h
	$(CC) $(CFLAGS) -c mpct_controller.c

clean:
	rm -f replay mpct_controller.o
)";

} // namespace

std::vector<ExportedFile> exportController(const ExportContext& x, const Candidate& c, const Model& model)
{
    if (c.solver != SolverKind::Fast)
        throw StoreError("candidate " + std::to_string(c.index) +
                         " was certified with Ipopt, which cannot be exported as dependency-free code: certify the "
                         "setting with the fast solver (mpctuner recertify PROJECT --study " +
                         std::to_string(x.studyId) + " --candidate " + std::to_string(c.index) +
                         " --solver fast) and export that");
    if (x.options.eval.solver.hessian == HessianMode::Exact)
        throw StoreError("candidate " + std::to_string(c.index) +
                         " was certified with exact Hessians; the exported controller uses Gauss-Newton: certify the "
                         "setting with the Gauss-Newton Hessian and export that");
    const Problem& prob = x.problem;
    // The Ocp the study built for this setting: its bounds, first guess and scalars, as computed there.
    const Ocp ocp(OcpModel::make(std::shared_ptr<const Model>(&model, [](const Model*) {}), OcpBackend::Interpreted),
                  c.pi);
    const DesignVector& pi = c.pi;
    const int nx = model.nx(), nu = model.nu(), np = model.np(), nq = model.nq(), nz = ocp.nz();
    const int W = stageStride(nx, nu), N = pi.N_pred, nzp = (nz + 7) / 8 * 8;
    const long scratchDoubles = static_cast<long>(MPCT_FAST_MEMORY_DOUBLES(nz));
    std::vector<double> qNominal;
    for (const Distribution& d : prob.qDist)
        qNominal.push_back(d.nominal());
    const SimOptions& sim = x.options.eval.sim;

    std::ostringstream h;
    h << "/* mpct_controller.h: the NMPC controller MPC Tuner Workbench certified for '" << prob.name << "'\n"
      << "   (study " << x.studyId << ", candidate " << c.index << "; README.md states the certificate).\n"
      << "   Generated; do not edit: export again from the project file. */\n"
      << "#ifndef MPCT_CONTROLLER_H\n#define MPCT_CONTROLLER_H\n\n"
      << "/* the problem */\n"
      << "#define MPCT_NX " << nx << " /* states */\n#define MPCT_NU " << nu << " /* controls */\n"
      << "#define MPCT_NP " << np << " /* model parameters */\n#define MPCT_NQ " << nq << " /* task parameters */\n"
      << "#define MPCT_TAU " << cLiteral(prob.tau) << " /* plant sampling period [s]: " << shortNumber(prob.tau)
      << " */\n\n/* the certified setting */\n"
      << "#define MPCT_KAPPA " << pi.kappa << " /* plant periods per update */\n"
      << "#define MPCT_TAU_U " << cLiteral(ocp.tauU())
      << " /* updating period kappa tau [s]: " << shortNumber(ocp.tauU()) << " */\n"
      << "#define MPCT_N_PRED " << N << " /* prediction steps of tau_u */\n"
      << "#define MPCT_N_CTR " << pi.n_ctr << " /* control blocks: block k acts on update k, the last one after */\n"
      << "#define MPCT_N_STEPS " << ocp.nSteps() << " /* RK4 sub-steps per prediction step (mu_d "
      << shortNumber(pi.mu_d) << ") */\n"
      << "#define MPCT_MAX_ITER " << pi.max_iter << " /* solver iteration limit */\n"
      << "#define MPCT_NZ " << nz << " /* decision variables n_ctr nu */\n"
      << "#define MPCT_T " << cLiteral(sim.T) << " /* certified scenario duration [s]: " << shortNumber(sim.T)
      << " */\n"
      << "#define MPCT_NOMINAL_MODEL " << (sim.nominalModel ? 1 : 0)
      << " /* 1: the certified controller assumed the nominal p */\n\n"
      << "/* scratch sizes (the sweeps' and the solver's) */\n"
      << "#define MPCT_W " << W << "\n#define MPCT_NZP " << nzp << "\n#define MPCT_SCRATCH " << scratchDoubles
      << " /* the solver's: MPCT_FAST_MEMORY_DOUBLES(MPCT_NZ) */\n\n"
      << R"(typedef enum mpct_status {
    MPCT_CONVERGED = 0,
    MPCT_MAX_ITERATIONS = 1,      /* stopped at MPCT_MAX_ITER: the normal case of a certified setting */
    MPCT_TIME_BUDGET_EXCEEDED = 2, /* the budget hook stopped it; u is the best point so far */
    MPCT_EVALUATION_ERROR = 3,     /* J or its gradient not finite */
    MPCT_FAILED = 4                /* no descent step found */
} mpct_status;

/* What one step did: the work counters of the device profile, and J_ol. */
typedef struct mpct_stats {
    int iterations, cost_evaluations, gradient_evaluations, hessian_evaluations, sub_steps, steps, nz, factorisations,
        qp_steps;
    double cost;
} mpct_stats;

/* Called after every solver iteration with the work so far: nonzero stops the solve. */
typedef int (*mpct_budget_hook)(void* user, const mpct_stats* work);

/* All of a controller's state: allocate it where you like (static, stack, a pool); several run
   side by side. Fields are private. */
typedef struct mpct_controller {
    double p[MPCT_NP > 0 ? MPCT_NP : 1], q[MPCT_NQ > 0 ? MPCT_NQ : 1]; /* defaults of step */
    double warm[MPCT_NZ], z[MPCT_NZ];
    double scratch[MPCT_SCRATCH];
    int free_idx[MPCT_NZ];
    double x[MPCT_NX], stepP[MPCT_N_PRED * MPCT_NX * MPCT_W], stepq[MPCT_N_PRED * MPCT_W];
    double stepQ[MPCT_N_PRED * MPCT_W * MPCT_W], S0[MPCT_NX * MPCT_NZP], S1[MPCT_NX * MPCT_NZP];
    const double *x_now, *p_now, *q_now;
    mpct_budget_hook budget;
    void* budget_user;
} mpct_controller;

/* Clears c; p [NP] and q [NQ] become step's defaults (null: the problem's nominal values); the
   first solve starts from the problem's first guess. */
void mpct_controller_init(mpct_controller* c, const double* p, const double* q);
/* Forgets the warm start. */
void mpct_controller_reset(mpct_controller* c);
/* An optional time budget (null: none), e.g. a check of a hardware timer. */
void mpct_controller_set_budget(mpct_controller* c, mpct_budget_hook hook, void* user);
/* One update: solves at the measured state x [NX] with model parameters p [NP] and task q [NQ]
   (null: init's), writes the control to apply for the next tau_u into u [NU], the work into
   *stats (may be null), and keeps the solution shifted by one block as the next warm start. */
mpct_status mpct_controller_step(mpct_controller* c, const double* x, const double* p, const double* q, double* u,
                                 mpct_stats* stats);
/* dx/dt = f(x, u, p, q): the model (to simulate a plant). */
void mpct_model_dynamics(const double* x, const double* u, const double* p, const double* q, double* dxdt);

#endif
)";

    std::ostringstream cs;
    cs << "/* mpct_controller.c: see mpct_controller.h. Generated; do not edit.\n"
       << "   Three parts: the model's sweeps (the study's native code, ocp/OcpNative.cpp), the fast solver's\n"
       << "   iteration (solver/mpct_fast_solver.c), and the controller. Compile without contraction\n"
       << "   (-ffp-contract=off) to compute what the study simulated. */\n"
       << "#define MPCT_API static\n#define MPCT_FAST_API static\n"
       << sweepsText(model) << "\n"
       << "/* ---- the fast solver (solver/mpct_fast_solver.h and .c, verbatim) ---- */\n"
       << solverText() << "\n"
       << "/* ---- the setting ---- */\n#include \"mpct_controller.h\"\n\n"
       << "#define MPCT_TOL " << cLiteral(x.options.eval.solver.tol) << "\n"
       << "static const int mpct_dims[4] = {" << N << ", " << pi.n_ctr << ", " << ocp.nSteps() << ", " << nz << "};\n"
       << "/* h, h / N_pred, rho_cstr / N_pred, rho_f (rho_f " << shortNumber(pi.rho_f) << ", rho_cstr "
       << shortNumber(pi.rho_cstr) << ") */\n"
       << "static const double mpct_scalars[4] = " << initialiser({ocp.h(), ocp.h() / N, pi.rho_cstr / N, pi.rho_f})
       << ";\n"
       << "static const double mpct_z_min[MPCT_NZ] = " << initialiser(ocp.zMin()) << ";\n"
       << "static const double mpct_z_max[MPCT_NZ] = " << initialiser(ocp.zMax()) << ";\n"
       << "static const double mpct_z_first[MPCT_NZ] = " << initialiser(ocp.initialGuess()) << ";\n"
       << "static const double mpct_p_nominal[MPCT_NP > 0 ? MPCT_NP : 1] = " << initialiser(prob.nominalP()) << ";\n"
       << "static const double mpct_q_nominal[MPCT_NQ > 0 ? MPCT_NQ : 1] = " << initialiser(qNominal) << ";\n"
       << kControllerGlue;

    // sizeof(mpct_controller) with 8-byte doubles and pointers, 4-byte ints
    const long doubles = std::max(np, 1) + std::max(nq, 1) + 2L * nz + scratchDoubles + nx +
                         static_cast<long>(N) * nx * W + static_cast<long>(N) * W + static_cast<long>(N) * W * W +
                         2L * nx * nzp;
    const long bytes = 8 * doubles + (4L * nz + 7) / 8 * 8 + 5 * 8;

    std::ostringstream r;
    const ExportedController d = describeController(x, c);
    r << "# The certified NMPC controller of " << prob.name << "\n\n"
      << "Generated by MPC Tuner Workbench from study " << x.studyId << ", candidate " << c.index
      << " (problem text hash " << x.problemHash << "). This directory is the controller the study certified: "
      << "the model, the transcription, the solver and the setting below, in C99 (GCC or Clang: the sweeps use their "
         "vector extensions) with libm and nothing else. "
      << "Do not edit it; export it again from the project file.\n\n";
    if (!x.options.recertified.empty())
        r << "The study re-certified, with the fast solver and on the same scenarios, candidate "
          << x.options.recertified.front().index << " of an earlier study certified with "
          << toString(x.options.recertified.front().solver) << " (mpctuner recertify).\n\n";
    r << "## The setting\n\n"
      << "| component | value |\n|---|---|\n"
      << "| updating period tau_u = kappa tau | " << shortNumber(ocp.tauU()) << " s (kappa " << pi.kappa << ", tau "
      << shortNumber(prob.tau) << " s) |\n"
      << "| transcription | " << d.integration << " (T_pred " << shortNumber(pi.tPred(prob.tau)) << " s, mu_d "
      << shortNumber(pi.mu_d) << ") |\n"
      << "| control parameterisation | " << d.parameterisation << " |\n"
      << "| cost | " << d.penalty << " |\n"
      << "| penalties | rho_f = " << shortNumber(pi.rho_f) << " (terminal), rho_cstr = " << shortNumber(pi.rho_cstr)
      << " (soft constraints) |\n"
      << "| solver | the fast solver (projected Gauss-Newton / Levenberg-Marquardt on the control box), max_iter = "
      << pi.max_iter << ", tolerance " << shortNumber(d.tol) << ", " << toString(d.hessian) << " Hessian |\n\n"
      << "Control bounds:";
    for (int j = 0; j < nu; ++j)
        r << (j ? "," : "") << " " << prob.u[static_cast<size_t>(j)] << " in ["
          << shortNumber(prob.uMin[static_cast<size_t>(j)]) << ", " << shortNumber(prob.uMax[static_cast<size_t>(j)])
          << "]";
    r << ".\n\n## The certificate\n\n"
      << "With confidence " << shortNumber(1 - x.options.delta) << ", the probability that a scenario drawn as below "
      << "fails one of the three conditions is at most eta = " << shortNumber(x.certifiedEta) << " ("
      << toString(x.options.certification) << " bound, " << x.scenariosPerSurvivor
      << " scenarios, N_trials = " << x.certificateTrials << ", r = " << x.options.admittedFailures
      << "). Over the scenarios of the study this setting had a mean closed-loop cost of " << shortNumber(c.meanCost())
      << " and worst indicators C_RT = " << shortNumber(c.worstCRT) << ", C_gamma = " << shortNumber(c.worstCGamma)
      << ", C_cstr = " << shortNumber(c.worstCCstr) << ". The conditions, over T = " << shortNumber(sim.T)
      << " s of closed loop:\n\n"
      << "- real time: every solve within dev_acc tau_u = " << shortNumber(sim.devAcc * ocp.tauU()) << " s on ";
    if (!d.device.empty())
        r << "the device of the profile " << d.device << " (the modelled worst solve times its margin)";
    else
        r << (x.options.eval.clock == ClockKind::Model
                  ? std::string("the reference machine of the model clock's built-in costs")
                  : std::string("the design machine, as its ") + toString(x.options.eval.clock) + " clock measured it")
          << ", with dev_acc = " << shortNumber(sim.devAcc) << " (the target that much faster)";
    r << ";\n- constraints: the largest violation max(0, c_i) at the plant samples <= c_max = " << shortNumber(sim.cMax)
      << ";\n- contraction: J_ol(m) <= gamma J_ol(1), gamma = " << shortNumber(sim.gamma) << ".\n\n"
      << "It holds under the conditions of the study: the plant is the model with its parameters drawn from the "
         "problem's distributions, the state is measured exactly at each update, ";
    r << (sim.nominalModel ? "the controller assumes the nominal parameters p"
                           : "the controller is given the plant's parameters p");
    r << ", and the code is compiled without contraction of floating-point operations (`-ffp-contract=off`; "
         "`-ffast-math` breaks it). The scenarios:\n\n";
    auto dists = [&](const char* what, const std::vector<std::string>& names, const std::vector<Distribution>& d) {
        for (size_t i = 0; i < d.size() && i < names.size(); ++i)
            r << "- " << what << " " << names[i] << ": " << d[i].text << "\n";
    };
    dists("state", prob.x, prob.x0);
    dists("parameter", prob.p, prob.pDist);
    dists("task", prob.q, prob.qDist);
    r << "\n## Build and use\n\n"
      << "    make [ARCH=-march=native]   # replay, with cc -std=c99 -O3 -ffp-contract=off ... (see the Makefile)\n"
      << "    ./replay --x0 V,... [--p V,...] [--q V,...] [--T SECONDS] > loop.csv\n"
      << "    ./replay --states measured.csv > steps.csv\n"
      << "    mpctuner calibrate PROBLEM --from-times loop.csv ...   # a device profile from the target's times\n\n"
      << "In your code (`mpct_controller.h` documents each call):\n\n"
      << "    static mpct_controller c;          /* " << bytes << " bytes (8-byte doubles and pointers) */\n"
      << "    mpct_controller_init(&c, NULL, NULL);   /* nominal p and q */\n"
      << "    /* every tau_u = " << shortNumber(ocp.tauU()) << " s: */\n"
      << "    mpct_status s = mpct_controller_step(&c, x_measured, NULL, NULL, u, &stats);\n\n"
      << "The step performs no allocation and no I/O, and touches nothing outside `c`: controllers run side by "
         "side. `mpct_controller_set_budget` installs an optional time-budget hook that may stop a solve after any "
         "iteration (the certified setting never needed it on the study's device).\n";

    std::vector<ExportedFile> files;
    files.push_back({"README.md", r.str()});
    files.push_back({"mpct_controller.h", h.str()});
    files.push_back({"mpct_controller.c", cs.str()});
    files.push_back({"replay.c", kReplay});
    files.push_back({"Makefile", kMakefile});
    return files;
}

std::vector<ExportedFile> exportControllerFromProject(const ProjectStore& store, long sid, int candidate)
{
    const StudyRecord record = loadStudy(store, sid);
    requireFinished(store, record, sid);
    const Candidate& c = chooseCandidate(record, sid, candidate);
    const std::shared_ptr<const Model> model = Model::compile(record.problem, store.path());
    return exportController(exportContext(record, sid), c, *model);
}

void exportToPath(const ProjectStore& store, long sid, ExportFormat format, int candidate, const std::string& path)
{
    if (format == ExportFormat::Controller) {
        writeExportedFiles(path, exportControllerFromProject(store, sid, candidate));
        return;
    }
    const std::string text = exportFromProject(store, sid, format, candidate);
    if (!writeFileAtomically(path, text))
        throw StoreError("cannot write " + path);
}

void writeExportedFiles(const std::string& dir, const std::vector<ExportedFile>& files)
{
    if (!makeDirectories(dir))
        throw StoreError("cannot create the directory " + dir);
    for (const ExportedFile& f : files)
        if (!writeFileAtomically(dir + "/" + f.name, f.text))
            throw StoreError("cannot write " + dir + "/" + f.name);
}

} // namespace mpct
