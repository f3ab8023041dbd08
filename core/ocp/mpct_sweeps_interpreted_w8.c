/* ocp/mpct_sweeps_interpreted.c for rows of 8 doubles (ocp/Ocp.h's stageStride). */
#define MPCT_SWEEPS_WIDTH 8
#define MPCT_SWEEPS_NAME(n) mpct_interpreted_##n##_w8
#include "ocp/mpct_sweeps_interpreted.c"
