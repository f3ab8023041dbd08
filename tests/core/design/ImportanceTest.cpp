// The components' importance from a study's outcomes, on cases worked by hand.
#include "design/Importance.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace mpct;

namespace {

Candidate decided(int kappa, double rhoF, bool admissible, double cost = 0)
{
    Candidate c;
    c.pi.kappa = kappa;
    c.pi.rho_f = rhoF;
    c.pi.mu_d = 0.5;
    c.status = admissible ? Candidate::Status::Admissible : Candidate::Status::Excluded;
    c.scenariosPassed = admissible ? 2 : 0;
    c.cumulatedCost = 2 * cost;
    return c;
}

} // namespace

TEST(Importance, PositionsAreBetweenTheBoundsPenaltiesOnALogScale)
{
    const DesignBounds b; // kappa 1..10, rho_f 1..1e3
    DesignVector pi;
    pi.kappa = 4;
    pi.rho_f = 10;
    EXPECT_DOUBLE_EQ(componentPosition(pi, kKappa, b), 3.0 / 9.0);
    EXPECT_NEAR(componentPosition(pi, kRhoF, b), 1.0 / 3.0, 1e-15);
    pi.kappa = 50; // beyond the bound: at its end
    EXPECT_EQ(componentPosition(pi, kKappa, b), 1.0);
}

TEST(Importance, AdmissionAndCostOnAHandWorkedStudy)
{
    const DesignBounds b;
    // Admitted: kappa 1, 1, 4 (positions 0, 0, 1/3); excluded: kappa 10, 7 (1, 2/3).
    // admission(kappa) = 1/9 - 5/6 = -13/18. Costs 3, 1, 2 against kappa 1, 1, 4: kappa's ranks
    // 1.5, 1.5, 3 and the costs' 3, 1, 2 give a Pearson correlation of the ranks of 0.
    // rho_f 1, 10, 1000 (positions 0, 1/3, 1) with costs 3, 1, 2: ranks 1, 2, 3 against 3, 1, 2:
    // correlation -0.5.
    const std::vector<Candidate> cs{decided(1, 1, true, 3), decided(1, 10, true, 1), decided(4, 1000, true, 2),
                                    decided(10, 1, false),  decided(7, 1, false),    Candidate{}};
    const auto imp = componentImportance(cs, b);
    EXPECT_NEAR(imp[kKappa].admission, 1.0 / 9.0 - 5.0 / 6.0, 1e-15);
    EXPECT_NEAR(imp[kKappa].cost, 0.0, 1e-15);
    EXPECT_NEAR(imp[kRhoF].admission, (0 + 1.0 / 3 + 1) / 3 - 0, 1e-15);
    EXPECT_NEAR(imp[kRhoF].cost, -0.5, 1e-15);
    // mu_d is 0.5 everywhere: no difference, and no correlation to speak of.
    EXPECT_EQ(imp[kMu].admission, 0.0);
    EXPECT_TRUE(std::isnan(imp[kMu].cost));
    // Without excluded settings there is nothing to compare admission with; with two admissible
    // ones, no correlation.
    const auto few = componentImportance({cs[0], cs[1]}, b);
    EXPECT_TRUE(std::isnan(few[kKappa].admission));
    EXPECT_TRUE(std::isnan(few[kKappa].cost));
}
