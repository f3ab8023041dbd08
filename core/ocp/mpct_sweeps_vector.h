/* The row operations of the sweeps (ocp/mpct_sweeps.c) for the native code (ocp/OcpNative.h):
   a row of the (x, u) matrices is one row_t, a GCC vector type of W doubles held in registers
   where the machine has enough of them, and the scratch is on the stack. Embedded in every
   model's source after the sizes and the row types. */
#define SWEEP_CTX
#define SWEEP_ARG
#define ROWP row_t*
#define CROWP const row_t*
#define ROWU row_u*
#define CROWU const row_u*
#define ROW(M, i) ((M) + (i))
#define ROWS_AT(b) ((row_u*)(b))
#define CROWS_AT(b) ((const row_u*)(b))
#define LANE(r, c) ((*(r))[c])
#define ROW_BUFFER(name, n, member) row_t name[n]
#define DOUBLE_BUFFER(name, n, member) double name[n]
#define ZERO_CONTROLS(name) static const double name[NU > 0 ? NU : 1]
#define row_zero(y) (*(y) = (row_t){0.0})
#define row_copy(y, x) (*(y) = *(x))
#define row_add(y, x) (*(y) += *(x))
#define row_axpy(y, s, x) (*(y) += (s) * *(x))
#define row_sum_axpy(y, x, s, z) (*(y) = *(x) + (s) * *(z))
#define row_add_sym(y, v, s, b, t, a) (*(y) += (v) * ((s) * *(b) + (t) * *(a)))
#define BLOCK(acc) block_t acc = {0.0}
#define block_axpy(acc, src, s) ((acc) += *(const block_u*)(src) * (s))
#define block_store(dst, acc) (*(block_u*)(dst) = (acc))
