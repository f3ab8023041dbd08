// The JSON forms: every one round-trips exactly, and decoding refuses what its field list does
// not describe (a missing or unknown key, a wrong type, a value out of range or not finite, an
// unknown enum name), naming the path.
#include "codec/Codec.h"
#include "codec/Differences.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace mpct;
using nlohmann::json;

namespace {

StudyOptions someOptions()
{
    StudyOptions o;
    o.nTrials = 7;
    o.seed = 0xFFFFFFFFFFFFFFFFull; // the whole uint64 range survives
    o.bounds.rhoCstrMax = 3.5e6;
    o.bounds.logPenalties = true;
    o.eval.sim.devAcc = 0.1 + 0.2; // not a short decimal: digits must round-trip exactly
    o.eval.clock = ClockKind::Cpu;
    o.eval.solverKind = SolverKind::Fast;
    o.eval.solver.hessian = HessianMode::Exact;
    o.alphaSearch = AlphaSearch::Admissible;
    o.workOrder = WorkOrder::Learned;
    o.certification = CertificationBound::Exact;
    return o;
}

/// The decode error of `text` as a `T`, or "" if it decodes.
template <class T>
std::string refusal(const std::string& text)
{
    try {
        codec::fromText<T>(text);
    } catch (const codec::DecodeError& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(Codec, EveryFormRoundTrips)
{
    const StudyOptions o = someOptions();
    EXPECT_EQ(codec::toText(codec::fromText<StudyOptions>(codec::toText(o))), codec::toText(o));
    EXPECT_EQ(codec::fromText<StudyOptions>(codec::toText(o)).eval.sim.devAcc, 0.1 + 0.2);
    EXPECT_EQ(codec::fromText<StudyOptions>(codec::toText(o)).seed, o.seed);
    EXPECT_EQ(codec::fromText<StudyOptions>(codec::toText(o)).workOrder, WorkOrder::Learned);

    Candidate c;
    c.index = 4;
    c.sigma = {1, -2, 3, -4, 5, -6, 7};
    c.solver = SolverKind::Fast;
    c.status = Candidate::Status::Admissible;
    c.alphaHat = 0.375;
    c.pi = DesignVector::parse("kappa=3,mu_d=0.25,N_pred=7,n_ctr=4,rho_f=12.5,rho_cstr=3e5,max_iter=9");
    c.worstCRT = -1e300;
    const Candidate back = codec::fromText<Candidate>(codec::toText(c));
    EXPECT_EQ(codec::toText(back), codec::toText(c));
    EXPECT_EQ(back.sigma, c.sigma);
    EXPECT_EQ(back.pi, c.pi);

    // Indicators of a failed closed loop may be non-finite: they survive as such.
    BatchEvaluation e;
    ScenarioOutcome s;
    s.failed = true;
    s.cost = std::nan("");
    s.cGamma = INFINITY;
    s.cRT = -INFINITY;
    e.scenarios = {s, ScenarioOutcome{}};
    const BatchEvaluation eb = codec::fromText<BatchEvaluation>(codec::toText(e));
    ASSERT_EQ(eb.scenarios.size(), 2u);
    EXPECT_TRUE(std::isnan(eb.scenarios[0].cost));
    EXPECT_EQ(eb.scenarios[0].cGamma, INFINITY);
    EXPECT_EQ(eb.scenarios[0].cRT, -INFINITY);
    EXPECT_EQ(codec::encode(eb), codec::encode(e));

    ClosedLoopResult r;
    r.x = {{1, 2}, {NAN, 4}};
    r.status = {SolveStatus::Converged, SolveStatus::Failed};
    r.clock = ClockKind::Wall;
    const ClosedLoopResult rb = codec::fromText<ClosedLoopResult>(codec::toText(r));
    EXPECT_TRUE(std::isnan(rb.x[1][0]));
    EXPECT_EQ(rb.status, r.status);
    EXPECT_EQ(rb.clock, ClockKind::Wall);

    WorkerSetup w;
    w.problemText = "name = \"x\"\n";
    w.batches = {{Scenario{{1, 2}, {3}, {}}}};
    w.options = o.eval;
    EXPECT_EQ(codec::toText(codec::fromText<WorkerSetup>(codec::toText(w))), codec::toText(w));
    // The backend travels to the workers: an interpreting study's workers interpret too.
    w.backend = OcpBackend::Interpreted;
    EXPECT_EQ(codec::fromText<WorkerSetup>(codec::toText(w)).backend, OcpBackend::Interpreted);
    const RequestMessage m{17, EvalRequest{c.pi, 3, EvalMode::RealTime, SolverKind::Fast}};
    const RequestMessage mb = codec::fromText<RequestMessage>(codec::toText(m));
    EXPECT_EQ(mb.id, 17);
    EXPECT_EQ(mb.request, m.request);

    // A study's device profiles travel with its options (the project file, the workers).
    DeviceProfile d;
    d.name = "bench";
    d.solver = SolverKind::Fast;
    d.modelHash = "0123456789abcdef";
    d.costs.perHessianStepNz = 1.0 / 3.0 * 1e-9;
    d.costs.perQpStepNz2 = 2e-9;
    d.margin = 1.25;
    d.validation.coverage = 0.97;
    StudyOptions od = o;
    od.eval.clock = ClockKind::Model;
    od.eval.devices = {d};
    EXPECT_EQ(codec::fromText<StudyOptions>(codec::toText(od)).eval.devices, od.eval.devices);
    json bad = codec::encode(od);
    bad["evaluation"]["devices"][0]["costs"]["per_solve"] = -0.5;
    EXPECT_NE(refusal<StudyOptions>(bad.dump()).find("evaluation.devices[0].costs.per_solve: -0.5 is out of range"),
              std::string::npos)
        << refusal<StudyOptions>(bad.dump());
    // A study stored before the box QP's steps were charged: its profile costs them nothing.
    json beforeQp = codec::encode(od);
    beforeQp["evaluation"]["devices"][0]["costs"].erase("per_qp_step_nz2");
    const StudyOptions oo = codec::decode<StudyOptions>(beforeQp);
    EXPECT_EQ(oo.eval.devices.at(0).costs.perQpStepNz2, 0.0);
    EXPECT_EQ(oo.eval.devices.at(0).costs.perHessianStepNz, d.costs.perHessianStepNz);

    // A re-certification's setting travels too; options stored before it existed lack it.
    StudyOptions orc = o;
    Candidate rc;
    rc.index = 2;
    rc.alphaHat = 0.625;
    rc.pi = DesignVector::parse("kappa=4,mu_d=0.5,N_pred=6,n_ctr=5,rho_f=153,rho_cstr=3.9e6,max_iter=5");
    rc.solver = SolverKind::Ipopt;
    orc.recertified = {rc};
    const StudyOptions rback = codec::fromText<StudyOptions>(codec::toText(orc));
    ASSERT_EQ(rback.recertified.size(), 1u);
    EXPECT_EQ(rback.recertified.front().pi, rc.pi);
    EXPECT_EQ(rback.recertified.front().solver, SolverKind::Ipopt);
    json older = codec::encode(o);
    older.erase("recertified");
    EXPECT_TRUE(codec::fromText<StudyOptions>(older.dump()).recertified.empty());
}

TEST(Codec, UnknownValuesAreErrorsNamingThePath)
{
    json j = codec::encode(someOptions());
    j["certification"] = "lenient"; // once silently read as "conservative"
    EXPECT_EQ(refusal<StudyOptions>(j.dump()),
              "certification: unknown certification bound 'lenient' (conservative, paper or exact)");
    j = codec::encode(someOptions());
    j["evaluation"]["clock"] = 3;
    EXPECT_EQ(refusal<StudyOptions>(j.dump()), "evaluation.clock: expected one of wall, cpu or model");
    j = codec::encode(someOptions());
    j["colour"] = "blue";
    EXPECT_EQ(refusal<StudyOptions>(j.dump()), "unknown key 'colour'");
    j = codec::encode(someOptions());
    j.erase("delta");
    EXPECT_EQ(refusal<StudyOptions>(j.dump()), "missing key 'delta'");
    j = codec::encode(someOptions());
    j["bounds"]["kappa"] = json::array({1});
    EXPECT_EQ(refusal<StudyOptions>(j.dump()), "bounds.kappa: expected [lower, upper]");
    j = codec::encode(someOptions());
    j["bounds"]["kappa"][1] = 0.5;
    EXPECT_NE(refusal<StudyOptions>(j.dump()).find("bounds.kappa[1]: expected an integer"), std::string::npos);
    EXPECT_NE(refusal<StudyOptions>("{\"trials\": ").find("not valid JSON"), std::string::npos);
}

TEST(Codec, NumbersOutOfRangeOrNotFiniteAreRefused)
{
    json pi = codec::encode(DesignVector{});
    pi["N_pred"] = 99999999999999999999.0; // does not fit an int
    EXPECT_NE(refusal<DesignVector>(pi.dump()).find("N_pred: expected an integer"), std::string::npos);
    pi["N_pred"] = -2147483648LL;
    EXPECT_NE(refusal<DesignVector>(pi.dump()).find("N_pred must be >= 1"), std::string::npos)
        << refusal<DesignVector>(pi.dump());
    pi["N_pred"] = 4294967296LL;
    EXPECT_NE(refusal<DesignVector>(pi.dump()).find("N_pred: 4294967296 is out of range"), std::string::npos);
    pi = codec::encode(DesignVector{});
    pi["rho_f"] = "inf"; // allowed only where a producer records non-finite values
    EXPECT_EQ(refusal<DesignVector>(pi.dump()), "rho_f: expected a number");
    pi["rho_f"] = nullptr;
    EXPECT_EQ(refusal<DesignVector>(pi.dump()), "rho_f: expected a number");
    json c = codec::encode(Candidate{});
    c["alpha_hat"] = 1.5;
    EXPECT_EQ(refusal<Candidate>(c.dump()), "alpha_hat: 1.5 is out of range [0, 1]");
    // A number beyond any double is JSON's out_of_range, not a parse error (the fuzzer's find).
    EXPECT_NE(refusal<Candidate>("{\"alpha_hat\": 2.588436132100e694}").find("not valid JSON"), std::string::npos);
}

TEST(Codec, OlderFormsWithoutLaterFieldsStillRead)
{
    json j = codec::encode(someOptions());
    j.erase("alpha_search"); // written before the admissible search existed
    j.erase("sample_solver");
    j.erase("work_order"); // written before the learned order
    j["evaluation"].erase("solver");
    j["evaluation"].erase("devices"); // written before device profiles
    const StudyOptions o = codec::decode<StudyOptions>(j);
    EXPECT_EQ(o.alphaSearch, AlphaSearch::RealTime);
    EXPECT_FALSE(o.sampleSolver);
    EXPECT_EQ(o.workOrder, WorkOrder::Batches);
    EXPECT_EQ(o.eval.solverKind, SolverKind::Ipopt);
    EXPECT_TRUE(o.eval.devices.empty());
}

TEST(Codec, TheLongRunsFieldsRoundTripAndOlderFilesReadAsThePapersWindow)
{
    StudyOptions o = someOptions();
    o.eval.sim.horizon = Horizon::LongRun;
    EXPECT_EQ(codec::fromText<StudyOptions>(codec::toText(o)).eval.sim.horizon, Horizon::LongRun);
    // A study stored before the long run has no horizon: it was the paper's window.
    json old = codec::encode(o);
    old["evaluation"].erase("horizon");
    EXPECT_EQ(codec::decode<StudyOptions>(old).eval.sim.horizon, Horizon::Window);

    ScenarioOutcome s;
    s.realTime = s.constraints = s.contraction = true;
    s.settles = false;
    s.tSettle = -1;
    s.detail = "not settled by T_max = 10 s: at t = 10 s, y = 1 (target 0 +- 0.05)";
    const ScenarioOutcome back = codec::fromText<ScenarioOutcome>(codec::toText(s));
    EXPECT_EQ(back, s);
    EXPECT_EQ(back.failedCondition(), Condition::Settle);
    json before = codec::encode(s);
    for (const char* k : {"settles", "t_settle", "detail"})
        before.erase(k);
    EXPECT_TRUE(codec::decode<ScenarioOutcome>(before).success()) << "the window did not ask";

    // Exclusions by their condition's name; before 0.3 a numerical failure was "failure: why".
    Exclusion e{3, 1, Condition::Settle, "it turned away", 0.5};
    EXPECT_EQ(codec::fromText<Exclusion>(codec::toText(e)), e);
    EXPECT_EQ(codec::encode(e)["condition"], "settle");
    const Exclusion failure = codec::fromText<Exclusion>(
        R"({"batch": 0, "scenario": 2, "condition": "failure: non-finite state at t = 0.04 s", "alpha": 0})");
    EXPECT_EQ(failure.condition, Condition::Failure);
    EXPECT_EQ(failure.detail, "non-finite state at t = 0.04 s");
    EXPECT_EQ(failure.describe(), "numerical failure: non-finite state at t = 0.04 s");
    EXPECT_EQ(
        codec::fromText<Exclusion>(R"({"batch": 1, "scenario": 0, "condition": "contraction", "alpha": 1})").condition,
        Condition::Contraction);
    EXPECT_NE(refusal<Exclusion>(R"({"batch": 1, "scenario": 0, "condition": "diverged", "alpha": 1})")
                  .find("condition: unknown condition 'diverged'"),
              std::string::npos);
}

TEST(Differences, NameEveryOptionThatDiffersAsTheStoredFormDoes)
{
    const StudyOptions a = recommendedStudyOptions();
    EXPECT_TRUE(codec::differences(a, a).empty());
    StudyOptions b = a;
    b.eval.solverKind = SolverKind::Ipopt;
    b.bounds.nPredMax = 40;
    b.alphaSearch = AlphaSearch::Admissible;
    DeviceProfile d;
    d.name = "target board";
    d.solver = SolverKind::Ipopt;
    b.eval.devices = {d};
    const std::vector<std::string> expected{"alpha_search: front / admissible", "bounds.N_pred: [5,25] / [5,40]",
                                            "evaluation.devices: (none) / target board",
                                            "evaluation.solver: fast / ipopt"};
    EXPECT_EQ(codec::differences(a, b), expected);
    EXPECT_EQ(codec::differences(b, a).size(), expected.size());
}
