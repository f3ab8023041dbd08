#!/usr/bin/env python3
"""The constants of mpct_sincos (core/expr/mpct_math.h), computed with mpmath at 60 digits.

pi/2 = p1 + p2 + p3 for the Cody-Waite reduction: p1 and p2 keep 33 significant bits, so that
k * p1 and k * p2 are exact for |k| < 2^20; p3 is the rest, rounded. The polynomials are
Chebyshev fits (mpmath.chebyfit, near-minimax) of S(z) = (sin r - r) / r^3 and
C(z) = (cos r - 1 + z / 2) / z^2 in z = r^2 on [0, (pi/4)^2], six coefficients each. Prints the
fits' errors and the constants as C hexadecimal literals, in the order mpct_math.h uses them."""
import mpmath as mp

mp.mp.dps = 60


def truncated(v, bits):
    """v with its significand cut to `bits` bits (towards zero)."""
    m, e = mp.frexp(v)
    return mp.ldexp(mp.floor(m * 2**bits), e - bits)


def hexlit(v):
    return float(v).hex().replace("+", "")


half_pi = mp.pi / 2
p1 = truncated(half_pi, 33)
p2 = truncated(half_pi - p1, 33)
p3 = half_pi - p1 - p2
print("2/pi", hexlit(2 / mp.pi), " pi/4", hexlit(mp.pi / 4))
print("p1", hexlit(p1), " p2", hexlit(p2), " p3", hexlit(p3))


def S(z):
    if z == 0:
        return mp.mpf(-1) / 6
    r = mp.sqrt(z)
    return (mp.sin(r) - r) / (z * r)


def C(z):
    if z == 0:
        return mp.mpf(1) / 24
    r = mp.sqrt(z)
    return (mp.cos(r) - 1 + z / 2) / (z * z)


for name, f in (("S", S), ("C", C)):
    coefficients, error = mp.chebyfit(f, [0, (mp.pi / 4) ** 2], 6, error=True)
    print(name, "max error", mp.nstr(error, 3), ":", ", ".join(hexlit(c) for c in reversed(coefficients)))
