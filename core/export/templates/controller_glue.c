/* The controller of mpct_controller.c, after the model's sweeps, the fast solver and the setting's
   constants (mpct_dims, mpct_scalars, mpct_z_min, ...), which the export writes before it. */
/* ---- the controller: warm start by shifting, the solver on the sweeps (sim/Controller.cpp) ---- */

/* The model's parameter block pd [NP + ND]: p, then d (null: the nominal disturbances). */
static void mpct_parameters(const double* p, const double* d, double* pd)
{
    int i;
    for (i = 0; i < MPCT_NP; ++i)
        pd[i] = p[i];
    for (i = 0; i < MPCT_ND; ++i)
        pd[MPCT_NP + i] = d ? d[i] : mpct_d_nominal[i];
}

static double mpct_cb_evaluate(void* user, const double* z, double* grad, double* hess)
{
    mpct_controller* c = (mpct_controller*)user;
    const double J = mpct_evaluate(z, c->x_now, c->p_now, c->q_now, mpct_dims, mpct_scalars, grad, hess, c->x, c->stepP,
                                   c->stepq, c->stepQ, c->S0, c->S1);
#if MPCT_MOVES
    return J + mpct_moves(z, c->u_prev, MPCT_N_CTR, MPCT_NU, mpct_move_weight, mpct_move_limit, mpct_move_scalars[0],
                          mpct_move_scalars[1], grad, hess);
#else
    return J;
#endif
}

static double mpct_cb_cost(void* user, const double* z)
{
    mpct_controller* c = (mpct_controller*)user;
    const double J = mpct_cost(z, c->x_now, c->p_now, c->q_now, mpct_dims, mpct_scalars, c->x);
#if MPCT_MOVES
    return J + mpct_moves(z, c->u_prev, MPCT_N_CTR, MPCT_NU, mpct_move_weight, mpct_move_limit, mpct_move_scalars[0],
                          mpct_move_scalars[1], 0, 0);
#else
    return J;
#endif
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
    for (i = 0; i < MPCT_NU; ++i)
        c->u_prev[i] = mpct_u_prev_first[i];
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
    mpct_parameters(p ? p : c->p, 0, c->pd);
    c->p_now = c->pd;
    c->q_now = q ? q : c->q;
#if MPCT_DELAY == MPCT_DELAY_UPDATE
    /* u applies at the next instant: optimise from the state there, x one updating period ahead
       under the committed control, integrated as the prediction is (Ocp::predict: the values'
       sweep of one prediction step; its cost is not used) */
    mpct_cost(c->u_prev, x, c->p_now, c->q_now, mpct_predict_dims, mpct_scalars, c->x_pred);
    c->x_now = c->x_pred;
#else
    c->x_now = x;
#endif
    for (j = 0; j < MPCT_NZ; ++j)
        c->z[j] = c->warm[j];
    status = mpct_fast_solve(&problem, MPCT_NZ, mpct_z_min, mpct_z_max, c->z, &cost, MPCT_MAX_ITER, MPCT_TOL,
                             c->scratch, c->free_idx, &work, 0);
    for (j = 0; j < MPCT_NU; ++j)
        u[j] = c->u_prev[j] = c->z[j]; /* u_prev: the next update's first move is measured from it */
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

void mpct_controller_committed(const mpct_controller* c, double* u)
{
    int j;
    for (j = 0; j < MPCT_NU; ++j)
        u[j] = c->u_prev[j];
}

void mpct_model_dynamics(const double* x, const double* u, const double* p, const double* q, double* dxdt)
{
    mpct_plant_dynamics(x, u, p, 0, q, dxdt);
}

void mpct_plant_dynamics(const double* x, const double* u, const double* p, const double* d, const double* q,
                         double* dxdt)
{
    double pd[MPCT_NP + MPCT_ND > 0 ? MPCT_NP + MPCT_ND : 1];
    mpct_parameters(p, d, pd);
    stage_dynamics(x, u, pd, q, dxdt);
}
