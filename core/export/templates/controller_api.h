/* The fixed part of mpct_controller.h, after the problem's and the setting's #defines, which the
   export writes before it (and the include guard's #endif after it). */
typedef enum mpct_status {
    MPCT_CONVERGED = 0,
    MPCT_MAX_ITERATIONS = 1,       /* stopped at MPCT_MAX_ITER: the normal case of a certified setting */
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
    double pd[MPCT_NP + MPCT_ND > 0 ? MPCT_NP + MPCT_ND : 1]; /* the model's parameters: p, then the nominal d */
    double warm[MPCT_NZ], z[MPCT_NZ], u_prev[MPCT_NU];
    double scratch[MPCT_SCRATCH];
    int free_idx[MPCT_NZ];
    double x[MPCT_NX], x_pred[MPCT_NX], stepP[MPCT_N_PRED * MPCT_NX * MPCT_W], stepq[MPCT_N_PRED * MPCT_W];
    double stepQ[MPCT_N_PRED * MPCT_W * MPCT_W], S0[MPCT_NX * MPCT_NZP], S1[MPCT_NX * MPCT_NZP];
    const double *x_now, *p_now, *q_now;
    mpct_budget_hook budget;
    void* budget_user;
} mpct_controller;

/* Clears c; p [NP] and q [NQ] become step's defaults (null: the problem's nominal values); the
   first solve starts from the problem's first guess. */
void mpct_controller_init(mpct_controller* c, const double* p, const double* q);
/* Forgets the warm start and the last control (the next first move is measured from the
   problem's first u_prev again, which is also the control committed before the first step). */
void mpct_controller_reset(mpct_controller* c);
/* An optional time budget (null: none), e.g. a check of a hardware timer. */
void mpct_controller_set_budget(mpct_controller* c, mpct_budget_hook hook, void* user);
/* One update, at an updating instant t_k: solves for the state x [NX] measured at t_k with model
   parameters p [NP] and task q [NQ] (null: init's), writes the control into u [NU], the work into
   *stats (may be null), and keeps the solution shifted by one block as the next warm start.
   MPCT_DELAY says when u applies, as the study certified it:
   - MPCT_DELAY_UPDATE (the real-time scheme): from the next instant t_k+1, for tau_u; until then
     the control committed at the last step applies (mpct_controller_committed). The controller
     optimises from the state it predicts at t_k+1 from x and that committed control.
   - MPCT_DELAY_UPDATE_UNCOMPENSATED: from t_k+1 too, optimised from x itself.
   - MPCT_DELAY_NONE: at once, from t_k (a solve that takes no time). */
mpct_status mpct_controller_step(mpct_controller* c, const double* x, const double* p, const double* q, double* u,
                                 mpct_stats* stats);
/* u [NU]: the control the last step computed, the one applied now with a delay (before the first
   step: the problem's first u_prev). */
void mpct_controller_committed(const mpct_controller* c, double* u);
/* dx/dt = f(x, u, p, d, q): the model the controller predicts with, the disturbances d at their
   nominal values. */
void mpct_model_dynamics(const double* x, const double* u, const double* p, const double* q, double* dxdt);
/* dx/dt with the disturbances d [ND] the plant meets (to simulate a plant; null: nominal). */
void mpct_plant_dynamics(const double* x, const double* u, const double* p, const double* d, const double* q,
                         double* dxdt);
