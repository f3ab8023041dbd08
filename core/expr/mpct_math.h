/* \file mpct_math.h
   The elementary functions whose bits the tape interpreter (expr/Tape.cpp) and the generated C
   (the native sweeps, ocp/OcpNative.cpp, and so the exported controller) must share: the one copy
   of their arithmetic. C99 and C++, static inline, no state; the native sweeps carry this text
   verbatim (CSource.h's kCPrelude is generated from it). Rounded as written: compile without
   contraction (-ffp-contract=off), as both users are. */
#ifndef MPCT_MATH_H
#define MPCT_MATH_H

#include <math.h>

/* Not every user calls every function (an exported controller without integer powers): no
   warning for those it does not. */
#if defined(__GNUC__) || defined(__clang__)
#define MPCT_MATH_FN static inline __attribute__((unused))
#else
#define MPCT_MATH_FN static inline
#endif

/* x^n by square-and-multiply, so that x^n rounds the same wherever it is computed. */
MPCT_MATH_FN double mpct_powi(double x, int n)
{
    int inv = n < 0;
    unsigned k = (unsigned)(inv ? -n : n);
    double r = 1.0, b = x;
    while (k) {
        if (k & 1u)
            r *= b;
        b *= b;
        k >>= 1u;
    }
    return inv ? 1.0 / r : r;
}

/* sin x and cos x together: within 1 ulp of the exact values for |x| <= pi/4, 2 ulp up to 1000 and
   2.5 up to 1e5 (tests/core/expr/MathTest.cpp; libm's are within 0.52), libm's sin and cos
   beyond. Why not libm's sincos: it is a call the compiler cannot inline, with a reduction for
   the whole double range, and in the largest PVTOL cell of the solver grid (4 per RK4 sub-step,
   on the sweep's critical path) that call is a large share of the fast solver's time
   (bench/RESULTS.md). Inlined, an angle within pi/4 needs no reduction at all, and the bits are
   the same in the interpreter, the native sweeps and the exported controller, on any machine
   with IEEE double arithmetic (not x87 registers) for angles up to 1e5, where libm is not asked.
   Method: x = k pi/2 + r with |r| <= pi/4 (Cody and Waite: pi/2 in three parts, the first two of
   33 bits, so k p1 and k p2 are exact for |k| < 2^20), then near-minimax polynomials in r^2
   (Chebyshev fits of degree 13 and 14, tools/sincos_coefficients.py), evaluated by Estrin's scheme
   for a short dependency chain; cos as 1 - r^2/2 with the rounding error of that difference
   added back, since 1 - r^2/2 carries most of the value. */
MPCT_MATH_FN void mpct_sincos(double x, double* s, double* c)
{
    double k = 0.0, r = x, z, z2, z4, sp, cp, sr, cr, hz, w;
    int q = 0;
    if (!(fabs(x) <= 1e5)) { /* also NaN and infinities */
        *s = sin(x);
        *c = cos(x);
        return;
    }
    if (fabs(x) < 0x1p-27) { /* sin x rounds to x and cos x to 1; keeps the sign of -0 */
        *s = x;
        *c = 1.0;
        return;
    }
    if (!(fabs(x) <= 0x1.921fb54442d18p-1)) { /* pi/4 */
        /* k = round(x 2/pi): adding and subtracting 1.5 2^52 rounds to an integer */
        k = (x * 0x1.45f306dc9c883p-1 + 0x1.8p52) - 0x1.8p52;
        q = (int)k & 3;
        r = ((x - k * 0x1.921fb544p0) - k * 0x1.0b4611a6p-34) - k * 0x1.3198a2e037073p-69;
    }
    z = r * r;
    z2 = z * z;
    z4 = z2 * z2;
    /* sin r = r + r^3 S(z), cos r = 1 - z/2 + z^2 C(z) */
    sp = (-0x1.5555555555555p-3 + z * 0x1.1111111110bb2p-7) + z2 * (-0x1.a01a019e83aaep-13 + z * 0x1.71de37968a1p-19) +
         z4 * (-0x1.ae600b02b6262p-26 + z * 0x1.5e0b19f8b1451p-33);
    cp = (0x1.5555555555555p-5 + z * -0x1.6c16c16c16967p-10) +
         z2 * (0x1.a01a019f4eb01p-16 + z * -0x1.27e4fa17da09ep-22) +
         z4 * (0x1.1eeb68e93b64cp-29 + z * -0x1.907da367a37cbp-37);
    sr = r + (r * z) * sp;
    hz = 0.5 * z;
    w = 1.0 - hz;
    cr = w + (((1.0 - w) - hz) + z2 * cp);
    switch (q) {
    case 0:
        *s = sr;
        *c = cr;
        break;
    case 1:
        *s = cr;
        *c = -sr;
        break;
    case 2:
        *s = -sr;
        *c = -cr;
        break;
    default:
        *s = -cr;
        *c = sr;
        break;
    }
}

/* Alone, as computed together (a model's sin x gives the same bits whether or not it also has
   cos x); the compiler drops the unused half. */
MPCT_MATH_FN double mpct_sin(double x)
{
    double s, c;
    mpct_sincos(x, &s, &c);
    return s;
}

MPCT_MATH_FN double mpct_cos(double x)
{
    double s, c;
    mpct_sincos(x, &s, &c);
    return c;
}

#endif
