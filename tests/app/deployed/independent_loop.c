/* A closed loop of an exported controller written apart from MPC Tuner Workbench, as a user would
   write one around the controller on a target: the plant integrated here (RK4 with ten sub-steps per
   plant period, not the tool's one), the state measured at each updating instant (with noise of its
   own generator when asked), and the control a step returns applied one updating period later, the
   committed one held meanwhile, as a real-time target applies it. Compiled by the tests with the
   exported mpct_controller.c (tests/app/DeployedLoopTest.cpp, bench/deployed_loop.py).

     independent_loop SCENARIOS T [NOISE_STD,...] [SEED]

   SCENARIOS: one scenario per line, x0, p and q comma-separated, then optionally events, each
   ";t,kind,index,value": from time t on, disturbance `index` (kind 0) or task parameter `index`
   (kind 1) has `value` (disturbances are 0 until an event sets them; a task parameter's change
   reaches the controller at the first updating instant at or after t). T: how long each loop runs,
   in the model's time unit. NOISE_STD: one standard deviation per state of additive Gaussian
   measurement noise (optional). Writes CSV: scenario, t, the state, at every updating instant and
   at the end. */
#include "mpct_controller.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define ONE(n) ((n) > 0 ? (n) : 1)
#define SUB 10 /* plant sub-steps per tau */
#define MAX_EVENTS 64

static void plant(double* x, const double* u, const double* p, const double* d, const double* q, double h)
{
    double k1[MPCT_NX], k2[MPCT_NX], k3[MPCT_NX], k4[MPCT_NX], y[MPCT_NX];
    int i;
    mpct_plant_dynamics(x, u, p, d, q, k1);
    for (i = 0; i < MPCT_NX; ++i)
        y[i] = x[i] + 0.5 * h * k1[i];
    mpct_plant_dynamics(y, u, p, d, q, k2);
    for (i = 0; i < MPCT_NX; ++i)
        y[i] = x[i] + 0.5 * h * k2[i];
    mpct_plant_dynamics(y, u, p, d, q, k3);
    for (i = 0; i < MPCT_NX; ++i)
        y[i] = x[i] + h * k3[i];
    mpct_plant_dynamics(y, u, p, d, q, k4);
    for (i = 0; i < MPCT_NX; ++i)
        x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

/* A linear congruential generator and Box-Muller: nothing shared with the tool's. */
static unsigned long long lcg = 88172645463325252ull;
static double uniform01(void)
{
    lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
    return ((double)(lcg >> 11) + 0.5) / 9007199254740992.0;
}
static double gauss(void) { return sqrt(-2.0 * log(uniform01())) * cos(6.283185307179586 * uniform01()); }

static int numbers(const char* line, double* v, int n)
{
    const char* s = line;
    int i;
    for (i = 0; i < n; ++i) {
        char* end;
        v[i] = strtod(s, &end);
        if (end == s)
            return 0;
        s = end + (*end == ',');
    }
    return 1;
}

typedef struct {
    double t, value;
    int kind, index;
} event;

/* The events after the first ';' of a scenario's line. */
static int read_events(const char* line, event* e)
{
    const char* s = strchr(line, ';');
    int n = 0;
    while (s && n < MAX_EVENTS) {
        double v[4];
        if (numbers(s + 1, v, 4)) {
            e[n].t = v[0];
            e[n].kind = (int)v[1];
            e[n].index = (int)v[2];
            e[n].value = v[3];
            ++n;
        }
        s = strchr(s + 1, ';');
    }
    return n;
}

/* The disturbances (kind 0) or task parameters (kind 1) at time t, from what they were. */
static void at_time(const event* e, int n, double t, int kind, double* values)
{
    int i;
    for (i = 0; i < n; ++i)
        if (e[i].kind == kind && e[i].t <= t + 1e-9)
            values[e[i].index] = e[i].value;
}

int main(int argc, char** argv)
{
    static mpct_controller c;
    double noise[MPCT_NX];
    char line[65536];
    FILE* f;
    int scenario = 0, i;
    if (argc < 3) {
        fprintf(stderr, "independent_loop SCENARIOS T [NOISE_STD,...] [SEED]\n");
        return 1;
    }
    for (i = 0; i < MPCT_NX; ++i)
        noise[i] = 0.0;
    if (argc > 3 && !numbers(argv[3], noise, MPCT_NX))
        return 1;
    if (argc > 4)
        lcg ^= strtoull(argv[4], 0, 10);
    f = fopen(argv[1], "r");
    if (!f)
        return 1;
    printf("scenario,t");
    for (i = 0; i < MPCT_NX; ++i)
        printf(",x%d", i);
    printf("\n");
    while (fgets(line, sizeof line, f)) {
        double v[MPCT_NX + ONE(MPCT_NP) + ONE(MPCT_NQ)], x[MPCT_NX], y[MPCT_NX], u[MPCT_NU], u_now[MPCT_NU];
        double d[ONE(MPCT_ND)], q[ONE(MPCT_NQ)];
        const double* p = v + MPCT_NX;
        const long updates = lround(atof(argv[2]) / MPCT_TAU_U);
        event e[MAX_EVENTS];
        long k;
        int j, s, n;
        if (!numbers(line, v, MPCT_NX + MPCT_NP + MPCT_NQ))
            continue;
        n = read_events(line, e);
        memcpy(x, v, sizeof x);
        for (i = 0; i < MPCT_NQ; ++i)
            q[i] = v[MPCT_NX + MPCT_NP + i];
        for (i = 0; i < MPCT_ND; ++i)
            d[i] = 0.0;
        mpct_controller_init(&c, MPCT_NOMINAL_MODEL ? 0 : p, q);
        mpct_controller_committed(&c, u_now);
        for (k = 0; k <= updates; ++k) {
            printf("%d,%.17g", scenario, (double)k * MPCT_TAU_U);
            for (i = 0; i < MPCT_NX; ++i)
                printf(",%.17g", x[i]);
            printf("\n");
            if (k == updates)
                break;
            for (i = 0; i < MPCT_NX; ++i)
                y[i] = x[i] + noise[i] * gauss();
            at_time(e, n, (double)k * MPCT_TAU_U, 1, q);
            if (mpct_controller_step(&c, y, 0, q, u, 0) >= MPCT_EVALUATION_ERROR)
                break;
            for (j = 0; j < MPCT_KAPPA; ++j) {
                at_time(e, n, (double)k * MPCT_TAU_U + j * MPCT_TAU, 0, d);
                for (s = 0; s < SUB; ++s)
                    plant(x, u_now, p, d, q, MPCT_TAU / SUB);
            }
            memcpy(u_now, u, sizeof u); /* the step's control applies from the next instant */
        }
        ++scenario;
    }
    fclose(f);
    return 0;
}
