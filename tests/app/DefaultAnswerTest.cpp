// The default answer on a problem the project had not seen (#42): the front search certifies at
// least as good a setting as the admissible search, and a choice of them.
#include "CliSupport.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>
#include <sstream>
#include <string>

using namespace mpct::test;

namespace {

/// The best admissible setting's cost and the distinct settings, as the report states them.
struct Answer {
    double best = 0;
    int distinct = 0;
};

Answer answerOf(const Outcome& o)
{
    Answer a;
    std::smatch m;
    // "admissible settings: 215 of 216 (100%), 151 distinct, best first", then the table's first row
    if (std::regex_search(o.out, m, std::regex(R"(admissible settings: \d+ of \d+ \(\d+%\), (\d+) distinct)")))
        a.distinct = std::stoi(m[1]);
    else if (std::regex_search(o.out, m, std::regex(R"(admissible settings: (\d+) of)")))
        a.distinct = std::stoi(m[1]); // said "distinct" only when settings repeat
    const size_t header = o.out.find("C_cstr");
    const size_t row = o.out.find('\n', header) + 1;
    const std::string first = o.out.substr(row, o.out.find('\n', row) - row);
    // # kappa tau_u n_steps N_pred T_pred n_ctr rho_f rho_cstr max_iter alpha cost ...
    std::istringstream is(first);
    std::string field;
    for (int i = 0; i < 12 && is >> field; ++i)
        if (i == 11)
            a.best = std::strtod(field.c_str(), nullptr);
    return a;
}

} // namespace

TEST(DefaultAnswer, OnTheCarTheFrontCertifiesAtLeastTheAdmissibleSearchsBestAndAChoice)
{
    const std::string common = "study " + example("car.toml") +
                               " --trials 20 --batches 5 --batch-size 10 --seed 1 "
                               "--clock model --jobs 2";
    const Outcome front = run(common);
    ASSERT_EQ(front.code, 0) << front.out;
    const Outcome admissible = run(common + " --alpha-search admissible");
    ASSERT_EQ(admissible.code, 0) << admissible.out;
    const Answer f = answerOf(front), a = answerOf(admissible);
    ASSERT_GT(a.best, 0) << admissible.out;
    ASSERT_GT(f.best, 0) << front.out;
    EXPECT_LE(f.best, a.best) << front.out << admissible.out;
    EXPECT_GE(f.distinct, 5) << front.out;
}
