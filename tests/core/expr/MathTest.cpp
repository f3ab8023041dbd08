// mpct_math.h's sin and cos against the exact values (long double's sinl and cosl carry 11 more
// bits than a double needs) and at the values where a reduction goes wrong if it can.
#include "expr/mpct_math.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace {

// |a - t| in units of the last place of t rounded to double.
double ulps(double a, long double t)
{
    const double td = static_cast<double>(t);
    const double ulp = std::nextafter(std::fabs(td), INFINITY) - std::fabs(td);
    return static_cast<double>(std::fabs(static_cast<long double>(a) - t) / ulp);
}

struct Worst {
    double sin = 0, cos = 0;
};

Worst worstOver(double range, int count, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> draw(-range, range);
    Worst w;
    for (int i = 0; i < count; ++i) {
        const double x = draw(rng);
        double s, c;
        mpct_sincos(x, &s, &c);
        w.sin = std::max(w.sin, ulps(s, sinl(x)));
        w.cos = std::max(w.cos, ulps(c, cosl(x)));
    }
    return w;
}

bool exactReferenceAvailable() { return std::numeric_limits<long double>::digits >= 64; }

} // namespace

TEST(Math, SinCosWithinTheirStatedErrors)
{
    if (!exactReferenceAvailable())
        GTEST_SKIP() << "long double is no wider than double here";
    // No reduction below pi/4: the polynomials' own error.
    const Worst small = worstOver(0.7853981633974483, 200000, 1);
    EXPECT_LE(small.sin, 1.0);
    EXPECT_LE(small.cos, 1.0);
    // With the reduction's rounding (measured: 1.58 up to 1000, 2.38 up to 1e5).
    const Worst mid = worstOver(1000, 200000, 2);
    EXPECT_LE(mid.sin, 2.0);
    EXPECT_LE(mid.cos, 2.0);
    const Worst large = worstOver(1e5, 200000, 3);
    EXPECT_LE(large.sin, 2.5);
    EXPECT_LE(large.cos, 2.5);
    // Not exact by accident: libm rounds differently in some of these cases.
    EXPECT_GT(mid.sin, 0.5);
}

TEST(Math, ReductionNearTheMultiplesOfHalfPi)
{
    if (!exactReferenceAvailable())
        GTEST_SKIP() << "long double is no wider than double here";
    // At the double nearest k pi/2 one of sin and cos is about 1e-17 k: a reduction that loses
    // bits of pi/2 (two parts instead of three, say) is wrong there by many ulp.
    const long double halfPi = 1.570796326794896619231321691639751442L;
    double worst = 0;
    for (int k = -20000; k <= 20000; ++k) {
        for (double x : {static_cast<double>(k * halfPi), std::nextafter(static_cast<double>(k * halfPi), 0.0)}) {
            double s, c;
            mpct_sincos(x, &s, &c);
            worst = std::max({worst, ulps(s, sinl(x)), ulps(c, cosl(x))});
        }
    }
    EXPECT_LE(worst, 2.5);
}

TEST(Math, SpecialValuesAndTheQuadrants)
{
    double s, c;
    mpct_sincos(0.0, &s, &c);
    EXPECT_EQ(s, 0.0);
    EXPECT_FALSE(std::signbit(s));
    EXPECT_EQ(c, 1.0);
    mpct_sincos(-0.0, &s, &c);
    EXPECT_TRUE(std::signbit(s)); // sin(-0) = -0
    EXPECT_EQ(c, 1.0);
    for (double bad : {std::nan(""), double(INFINITY), -double(INFINITY)}) {
        mpct_sincos(bad, &s, &c);
        EXPECT_TRUE(std::isnan(s));
        EXPECT_TRUE(std::isnan(c));
    }
    // Each quadrant's signs and which polynomial serves which function.
    const double quarter = 0.7853981633974483;
    for (int q = -8; q <= 8; ++q) {
        const double x = q * 2 * quarter + 0.3;
        mpct_sincos(x, &s, &c);
        EXPECT_NEAR(s, std::sin(x), 1e-15) << x;
        EXPECT_NEAR(c, std::cos(x), 1e-15) << x;
    }
    // Beyond the reduction's range, libm's values.
    mpct_sincos(3e5, &s, &c);
    EXPECT_EQ(s, std::sin(3e5));
    EXPECT_EQ(c, std::cos(3e5));
    // sin and cos alone give what they give together.
    for (double x : {0.1, -2.0, 7.5, 1e4}) {
        mpct_sincos(x, &s, &c);
        EXPECT_EQ(mpct_sin(x), s);
        EXPECT_EQ(mpct_cos(x), c);
    }
}
