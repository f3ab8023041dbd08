/* ocp/mpct_sweeps_interpreted.c for rows of 16 doubles (ocp/Ocp.h's stageStride). */
#define MPCT_SWEEPS_WIDTH 16
#define MPCT_SWEEPS_NAME(n) mpct_interpreted_##n##_w16
#include "ocp/mpct_sweeps_interpreted.c"
