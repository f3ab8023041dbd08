// Paper Table I exactly (K rounded down to three decimals), the conservative default and the
// exact binomial condition.
#include "design/Certification.h"

#include <gtest/gtest.h>

using namespace mpct;

TEST(Certification, PaperTableOneExactly)
{
    const int trials[] = {1, 5, 10, 100, 1000};
    const double etas[] = {0.1, 0.05, 0.01, 0.001};
    const long table[5][4] = {
        {132, 264, 1317, 13164}, {154, 308, 1536, 15354}, {163, 326, 1628, 16280},
        {193, 386, 1930, 19299}, {223, 445, 2225, 22249},
    };
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 4; ++j)
            EXPECT_EQ(scenariosNeeded(trials[i], etas[j], 1e-3, 1, CertificationBound::Paper), table[i][j])
                << "N_trials = " << trials[i] << ", eta = " << etas[j];
}

TEST(Certification, ConservativeDiffersFromThePaperOnlyByRounding)
{
    EXPECT_EQ(scenariosNeeded(1, 0.001, 1e-3, 1, CertificationBound::Conservative), 13165);
    EXPECT_EQ(scenariosNeeded(1, 0.1, 1e-3, 1, CertificationBound::Conservative), 132);
    int differ = 0;
    for (int t : {1, 5, 10, 100, 1000})
        for (double e : {0.1, 0.05, 0.01, 0.001}) {
            const long p = scenariosNeeded(t, e, 1e-3, 1, CertificationBound::Paper);
            const long c = scenariosNeeded(t, e, 1e-3, 1, CertificationBound::Conservative);
            EXPECT_GE(c, p);
            EXPECT_LE(c, p + 1);
            differ += c != p;
        }
    EXPECT_EQ(differ, 6);
}

TEST(Certification, ExactBinomial)
{
    EXPECT_EQ(scenariosNeeded(1, 0.1, 1e-3, 1, CertificationBound::Exact), 89);
    // r = 0: N_trials (1 - eta)^N <= delta  ->  N = ceil(ln(delta / N_trials) / ln(1 - eta))
    EXPECT_EQ(scenariosNeeded(1, 0.1, 1e-3, 0, CertificationBound::Exact), 66);
    for (int t : {1, 10, 100})
        for (double e : {0.1, 0.01})
            EXPECT_LT(scenariosNeeded(t, e, 1e-3, 1, CertificationBound::Exact),
                      scenariosNeeded(t, e, 1e-3, 1, CertificationBound::Conservative));
}

TEST(Certification, CertifiedEtaInvertsScenariosNeeded)
{
    for (auto b : {CertificationBound::Conservative, CertificationBound::Exact}) {
        for (long n : {100L, 300L, 5000L}) {
            const double eta = certifiedEta(n, 100, 1e-3, 0, b);
            EXPECT_LE(scenariosNeeded(100, eta * (1 + 1e-9), 1e-3, 0, b), n) << toString(b);
            EXPECT_GT(scenariosNeeded(100, eta * 0.99, 1e-3, 0, b), n) << toString(b);
        }
    }
    EXPECT_THROW(scenariosNeeded(0, 0.1, 1e-3, 1, CertificationBound::Exact), std::invalid_argument);
    EXPECT_THROW(scenariosNeeded(1, 1.5, 1e-3, 1, CertificationBound::Exact), std::invalid_argument);
}
