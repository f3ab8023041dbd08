// The field list of every JSON form (see Codec.h). The keys are those of the project files
// written so far, which must keep reading.
#include "codec/Codec.h"

#include "codec/Fields.h"

#include <cstdio>

namespace mpct::codec {

DecodeError::DecodeError(std::string p, std::string m)
    : std::runtime_error(p.empty() ? m : p + ": " + m), path(std::move(p)), message(std::move(m))
{
}

namespace detail {

std::string at(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }
std::string at(const std::string& path, size_t index) { return path + "[" + std::to_string(index) + "]"; }
void fail(const std::string& path, const std::string& message) { throw DecodeError(path, message); }

std::string show(double v)
{
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}

namespace {
std::string range(long double lo, long double hi)
{
    auto one = [](long double v) {
        if (v <= -1e300L)
            return std::string("-inf");
        if (v >= 1e300L)
            return std::string("inf");
        return show(static_cast<double>(v));
    };
    // appended piece by piece: GCC 12 warns (-Wrestrict, wrongly) about "[" + std::string
    std::string r = "[";
    r.append(one(lo)).append(", ").append(one(hi)).append("]");
    return r;
}
} // namespace

void decodeValue(const Json& j, bool& v, const std::string& path, const Limits&)
{
    if (!j.is_boolean())
        fail(path, "expected true or false");
    v = j.get<bool>();
}

void decodeValue(const Json& j, std::string& v, const std::string& path, const Limits&)
{
    if (!j.is_string())
        fail(path, "expected a string");
    v = j.get<std::string>();
}

void decodeValue(const Json& j, double& v, const std::string& path, const Limits& l)
{
    if (j.is_number()) {
        v = j.get<double>();
    } else if (!l.finite && (j.is_null() || j.is_string())) {
        // null: how NaN was written before non-finite values were spelled out
        const std::string s = j.is_null() ? "nan" : j.get<std::string>();
        if (s == "nan")
            v = std::numeric_limits<double>::quiet_NaN();
        else if (s == "inf")
            v = std::numeric_limits<double>::infinity();
        else if (s == "-inf")
            v = -std::numeric_limits<double>::infinity();
        else
            fail(path, "expected a number, \"nan\", \"inf\" or \"-inf\", got \"" + s + "\"");
        return;
    } else {
        fail(path, "expected a number");
    }
    if (l.finite && !std::isfinite(v))
        fail(path, "expected a finite number");
    if (v < l.lo || v > l.hi)
        fail(path, show(v) + " is out of range " + range(l.lo, l.hi));
}

void decodeInteger(const Json& j, long double lo, long double hi, long double& out, const std::string& path)
{
    if (j.is_number_unsigned())
        out = static_cast<long double>(j.get<std::uint64_t>());
    else if (j.is_number_integer())
        out = static_cast<long double>(j.get<std::int64_t>());
    else
        fail(path, "expected an integer in " + range(lo, hi));
    if (out < lo || out > hi)
        fail(path, show(static_cast<double>(out)) + " is out of range " + range(lo, hi));
}

void encodeValue(Json& j, const BatchEvaluation& v, const Limits& l) { encodeValue(j, v.scenarios, l); }
void decodeValue(const Json& j, BatchEvaluation& v, const std::string& path, const Limits& l)
{
    decodeValue(j, v.scenarios, path, l);
}

namespace {

// Solve statuses are stored as their numbers (the first files did so).
void encodeStatuses(Json& j, const ClosedLoopResult& r)
{
    j = Json::array();
    for (SolveStatus s : r.status)
        j.push_back(static_cast<int>(s));
}
void decodeStatuses(const Json& j, ClosedLoopResult& r, const std::string& path)
{
    std::vector<int> v;
    decodeValue(j, v, path, within(0, static_cast<double>(SolveStatus::Failed)));
    r.status.clear();
    for (int s : v)
        r.status.push_back(static_cast<SolveStatus>(s));
}

// An exclusion's condition by its name; files before 0.3 wrote a numerical failure as
// "failure: why", which reads as the condition and its detail.
void encodeCondition(Json& j, const Exclusion& e) { j = toString(e.condition); }
void decodeCondition(const Json& j, Exclusion& e, const std::string& path)
{
    if (!j.is_string())
        fail(path, "expected one of " + enumChoices<Condition>());
    const std::string& s = j.get_ref<const std::string&>();
    constexpr std::string_view oldFailure = "failure: ";
    if (s.rfind(oldFailure, 0) == 0) {
        e.condition = Condition::Failure;
        e.detail = s.substr(oldFailure.size());
        return;
    }
    decodeValue(j, e.condition, path, Limits{});
}

} // namespace

template <>
struct Record<DesignVector> {
    using T = DesignVector;
    static constexpr auto fields = std::tuple{
        field("kappa", &T::kappa),       field("mu_d", &T::mu_d),   field("N_pred", &T::N_pred),
        field("n_ctr", &T::n_ctr),       field("rho_f", &T::rho_f), field("rho_cstr", &T::rho_cstr),
        field("max_iter", &T::max_iter),
    };
};

template <>
struct Record<DesignBounds> {
    using T = DesignBounds;
    static constexpr auto fields = std::tuple{
        pairField<T, int, &T::kappaMin, &T::kappaMax>("kappa"),
        pairField<T, double, &T::muMin, &T::muMax>("mu_d"),
        pairField<T, int, &T::nPredMin, &T::nPredMax>("N_pred"),
        field("n_ctr_min", &T::nCtrMin),
        pairField<T, double, &T::rhoFMin, &T::rhoFMax>("rho_f"),
        pairField<T, double, &T::rhoCstrMin, &T::rhoCstrMax>("rho_cstr"),
        pairField<T, int, &T::maxIterMin, &T::maxIterMax>("max_iter"),
        field("sigma_max", &T::sigmaMax),
        field("log_penalties", &T::logPenalties),
    };
};

template <>
struct Record<Scenario> {
    using T = Scenario;
    static constexpr auto fields = std::tuple{field("x0", &T::x0), field("p", &T::p), field("q", &T::q),
                                              optionalField("seed", &T::seed)}; // its signals' (sim/Signals.h)
};

template <>
struct Record<ScenarioOutcome> {
    using T = ScenarioOutcome;
    static constexpr auto fields = std::tuple{
        field("rt", &T::realTime),
        field("cstr", &T::constraints),
        field("contr", &T::contraction),
        field("failed", &T::failed),
        field("cRT", &T::cRT, kAnyDouble),
        field("cGamma", &T::cGamma, kAnyDouble),
        field("cCstr", &T::cCstr, kAnyDouble),
        field("cost", &T::cost, kAnyDouble),
        field("failure", &T::failure),
        optionalField("settles", &T::settles), // before the long run: the window, which does not ask
        optionalField("t_settle", &T::tSettle, kAnyDouble),
        optionalField("detail", &T::detail),
    };
};

template <>
struct Record<Exclusion> {
    using T = Exclusion;
    static constexpr auto fields =
        std::tuple{field("batch", &T::batch, atLeast(-1)), field("scenario", &T::scenario, atLeast(-1)),
                   Custom<T>{"condition", &encodeCondition, &decodeCondition}, optionalField("detail", &T::detail),
                   field("alpha", &T::alpha, within(0, 1))};
};

template <>
struct Record<Candidate> {
    using T = Candidate;
    static constexpr auto fields = std::tuple{
        field("index", &T::index, atLeast(0)),
        field("sigma", &T::sigma),
        field("solver", &T::solver),
        field("status", &T::status),
        field("alpha_hat", &T::alphaHat, within(0, 1)),
        field("pi", &T::pi),
        field("cumulated_cost", &T::cumulatedCost, kAnyDouble),
        field("scenarios_passed", &T::scenariosPassed, atLeast(0)),
        field("batches_passed", &T::batchesPassed, atLeast(0)),
        field("worst_c_rt", &T::worstCRT, kAnyDouble),
        field("worst_c_gamma", &T::worstCGamma, kAnyDouble),
        field("worst_c_cstr", &T::worstCCstr, kAnyDouble),
        field("exclusion", &T::exclusion),
        field("dichotomy_evaluations", &T::dichotomyEvaluations, atLeast(0)),
    };
};

constexpr Limits of(ProfileRange r) { return within(r.lo, r.hi); }

template <>
struct Record<ModelClock::Costs> {
    using T = ModelClock::Costs;
    static constexpr Limits kSeconds = of(kProfileCostRange);
    static constexpr auto fields = std::tuple{
        field(ModelClock::kTermNames[0], &T::perSolve, kSeconds),
        field(ModelClock::kTermNames[1], &T::perIteration, kSeconds),
        field(ModelClock::kTermNames[2], &T::perSubStep, kSeconds),
        field(ModelClock::kTermNames[3], &T::perSubStepGradient, kSeconds),
        field(ModelClock::kTermNames[4], &T::perSubStepHessian, kSeconds),
        field(ModelClock::kTermNames[5], &T::perIterationNz2, kSeconds),
        field(ModelClock::kTermNames[6], &T::perFactorisationNz3, kSeconds),
        field(ModelClock::kTermNames[7], &T::perHessianNz2, kSeconds),
        field(ModelClock::kTermNames[8], &T::perHessianStepNz, kSeconds),
        field(ModelClock::kTermNames[9], &T::perDerivativeStep, kSeconds),
        field(ModelClock::kTermNames[10], &T::perSolveNz2, kSeconds),
        optionalField(ModelClock::kTermNames[11], &T::perQpStepNz2, kSeconds), // studies stored before it: 0
    };
    static_assert(ModelClock::kRequiredTerms == 11 && ModelClock::kTerms == 12, "required fields, then optional");
};

template <>
struct Record<ProfileValidation> {
    using T = ProfileValidation;
    static constexpr auto fields = std::tuple{
        field("solves", &T::solves, of(kProfileCountRange)),
        field("closed_loops", &T::closedLoops, of(kProfileCountRange)),
        field("solve_median_error", &T::solveMedianError, of(kProfileErrorRange)),
        field("solve_p95_error", &T::solveP95Error, of(kProfileErrorRange)),
        field("worst_median_error", &T::worstMedianError, of(kProfileErrorRange)),
        field("worst_p95_error", &T::worstP95Error, of(kProfileErrorRange)),
        field("worst_ratio_median", &T::worstRatioMedian, of(kProfileErrorRange)),
        field("worst_ratio_p95", &T::worstRatioP95, of(kProfileErrorRange)),
        field("worst_ratio_p99", &T::worstRatioP99, of(kProfileErrorRange)),
        field("worst_ratio_max", &T::worstRatioMax, of(kProfileErrorRange)),
        field("coverage", &T::coverage, of(kProfileCoverageRange)),
    };
};

template <>
struct Record<DeviceProfile> {
    using T = DeviceProfile;
    static constexpr auto fields = std::tuple{
        field("name", &T::name),
        field("processor", &T::processor),
        field("date", &T::date),
        field("source", &T::source),
        field("solver", &T::solver),
        field("model_hash", &T::modelHash),
        field("costs", &T::costs),
        field("margin", &T::margin, of(kProfileMarginRange)),
        field("validation", &T::validation),
    };
};

template <>
struct Record<EvalOptions> {
    using T = EvalOptions;
    static constexpr auto fields = std::tuple{
        subField("T", &T::sim, &SimOptions::T),
        subField("dev_acc", &T::sim, &SimOptions::devAcc),
        subField("gamma", &T::sim, &SimOptions::gamma),
        subField("c_max", &T::sim, &SimOptions::cMax),
        subField("nominal_model", &T::sim, &SimOptions::nominalModel),
        subField("horizon", &T::sim, &SimOptions::horizon, {}, true),         // before the long run: the window
        subField("delay", &T::sim, &SimOptions::delay, {}, true),             // before the delay: none, the paper's
        subField("signals", &T::sim, &SimOptions::scenarioSignals, {}, true), // before them: none
        subField("hessian", &T::solver, &SolverOptions::hessian),
        subField("tol", &T::solver, &SolverOptions::tol),
        field("clock", &T::clock),
        optionalField("solver", &T::solverKind), // projects written before the option: Ipopt
        optionalField("devices", &T::devices),   // before device profiles: none
    };
};

template <>
struct Record<StudyOptions> {
    using T = StudyOptions;
    static constexpr auto fields = std::tuple{
        field("trials", &T::nTrials),
        field("batches", &T::nBatches),
        field("batch_size", &T::batchSize),
        field("eps", &T::eps),
        field("seed", &T::seed),
        field("scenario_seed", &T::scenarioSeed),
        field("bounds", &T::bounds),
        field("evaluation", &T::eval),
        field("admitted_failures", &T::admittedFailures, atLeast(0)),
        optionalField("sample_solver", &T::sampleSolver),
        optionalField("alpha_search", &T::alphaSearch), // absent before it existed: the paper's
        optionalField("work_order", &T::workOrder),     // likewise
        field("certification", &T::certification),
        field("delta", &T::delta),
        optionalField("recertified", &T::recertified), // studies before 0.2 have none
    };
};

template <>
struct Record<ClosedLoopResult> {
    using T = ClosedLoopResult;
    static constexpr auto fields = std::tuple{
        field("t", &T::t, kAnyDouble),
        field("x", &T::x, kAnyDouble),
        field("u", &T::u, kAnyDouble),
        field("violation", &T::violation, kAnyDouble),
        optionalField("d", &T::d, kAnyDouble),                  // without disturbances: none
        optionalField("q", &T::q, kAnyDouble),                  // without set-point steps: none
        optionalField("x_measured", &T::xMeasured, kAnyDouble), // without noise: none
        field("t_solver", &T::tSolver, kAnyDouble),
        optionalField("t_solver_measured", &T::tSolverMeasured, kAnyDouble),
        field("J_ol", &T::Jol, kAnyDouble),
        field("iterations", &T::iterations, atLeast(0)),
        Custom<T>{"status", &encodeStatuses, &decodeStatuses},
        field("m", &T::m, atLeast(0)),
        optionalField("tau_u", &T::tauU, atLeast(0.0)), // stored before it was kept: 0
        field("budget", &T::budget, kAnyDouble),
        field("real_time", &T::realTime),
        field("constraints", &T::constraints),
        field("contraction", &T::contraction),
        optionalField("horizon", &T::horizon), // before the long run: the window
        optionalField("settles", &T::settles),
        optionalField("t_settle", &T::tSettle, kAnyDouble),
        optionalField("t_certified", &T::tCertified, kAnyDouble),
        optionalField("detail", &T::detail),
        field("c_rt", &T::cRT, kAnyDouble),
        field("c_gamma", &T::cGamma, kAnyDouble),
        field("c_cstr", &T::cCstr, kAnyDouble),
        field("cost", &T::cost, kAnyDouble),
        field("penalty", &T::penalty, kAnyDouble),
        field("failed", &T::failed),
        field("failure", &T::failure),
        field("truncated", &T::truncated),
        field("clock", &T::clock),
    };
};

template <>
struct Record<WorkerSetup> {
    using T = WorkerSetup;
    static constexpr auto fields =
        std::tuple{field("problem", &T::problemText), field("file", &T::problemFile), field("batches", &T::batches),
                   field("options", &T::options), optionalField("backend", &T::backend)};
};

template <>
struct Record<RequestMessage> {
    using T = RequestMessage;
    static constexpr auto fields = std::tuple{
        field("id", &T::id, atLeast(0)),
        subField("pi", &T::request, &EvalRequest::pi),
        subField("batch", &T::request, &EvalRequest::batch, atLeast(0)),
        subField("mode", &T::request, &EvalRequest::mode),
        subField("solver", &T::request, &EvalRequest::solver),
    };
};

template <>
struct Record<ResultMessage> {
    using T = ResultMessage;
    static constexpr auto fields = std::tuple{
        field("id", &T::id, atLeast(-1)), // -1: a request that could not even be read
        optionalField("outcomes", &T::outcome),
        subField("seconds", &T::outcome, &BatchEvaluation::seconds, kAnyDouble, true),
        subField("solver_seconds", &T::outcome, &BatchEvaluation::solverSeconds, kAnyDouble, true),
        optionalField("error", &T::error),
    };
};

template <>
struct Record<ExportedCertificate> {
    using T = ExportedCertificate;
    static constexpr auto fields = std::tuple{
        field("scenarios", &T::scenarios, atLeast(0)), field("eta", &T::eta, within(0, 1)),
        field("delta", &T::delta, within(0, 1)), field("bound", &T::bound), field("statement", &T::statement)};
};

template <>
struct Record<ExportedConditions> {
    using T = ExportedConditions;
    static constexpr auto fields = std::tuple{field("dev_acc", &T::devAcc),
                                              field("gamma", &T::gamma),
                                              field("c_max", &T::cMax),
                                              field("T", &T::T),
                                              field("clock", &T::clock),
                                              optionalField("horizon", &T::horizon), // before the long run: window
                                              optionalField("delay", &T::delay),     // before the delay: none
                                              optionalField("signals", &T::scenarioSignals), // before them: none
                                              optionalField("T_max", &T::tMax, atLeast(0)),
                                              optionalField("statement", &T::statement)};
};

template <>
struct Record<ExportedController> {
    using T = ExportedController;
    static constexpr auto fields = std::tuple{
        field("solver", &T::solver),
        field("hessian", &T::hessian),
        field("tol", &T::tol, atLeast(0)),
        field("integration", &T::integration),
        field("control_parameterisation", &T::parameterisation),
        field("penalty", &T::penalty),
        field("u_min", &T::uMin),
        field("u_max", &T::uMax),
        field("nominal_model", &T::nominalModel),
        field("device", &T::device),
    };
};

template <>
struct Record<ExportedSetting> {
    using T = ExportedSetting;
    static constexpr auto fields = std::tuple{
        field("problem", &T::problem),
        field("problem_hash", &T::problemHash),
        field("study", &T::study),
        field("candidate", &T::candidate, atLeast(0)),
        field("status", &T::status),
        field("setting", &T::setting),
        field("n_steps", &T::nSteps, atLeast(1)),
        field("tau", &T::tau),
        field("tau_u", &T::tauU),
        field("T_pred", &T::tPred),
        field("alpha", &T::alpha, within(0, 1)),
        field("sigma", &T::sigma),
        field("cost", &T::cost, kAnyDouble),
        field("worst_C_RT", &T::worstCRT, kAnyDouble),
        field("worst_C_gamma", &T::worstCGamma, kAnyDouble),
        field("worst_C_cstr", &T::worstCCstr, kAnyDouble),
        field("certificate", &T::certificate),
        field("conditions", &T::conditions),
        optionalField("controller", &T::controller), // exports before 0.2 lack it
    };
};

} // namespace detail

template <class T>
nlohmann::json encode(const T& value)
{
    nlohmann::json j;
    detail::encodeValue(j, value, detail::Limits{});
    return j;
}

template <class T>
T decode(const nlohmann::json& json)
{
    T value{};
    detail::decodeValue(json, value, "", detail::Limits{});
    return value;
}

template <class T>
std::string toText(const T& value)
{
    return encode(value).dump();
}

template <class T>
T fromText(const std::string& text)
{
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        // Syntax, and numbers beyond a double (out_of_range.406; found by the fuzzer).
        // "[json.exception.parse_error.101] parse error at line 1, column 5: ..." without the tag
        std::string what = e.what();
        const auto close = what.find("] ");
        throw DecodeError("", "not valid JSON: " + (close == std::string::npos ? what : what.substr(close + 2)));
    }
    return decode<T>(j);
}

#define MPCT_CODEC_INSTANTIATE(T)                                                                                      \
    template nlohmann::json encode<T>(const T&);                                                                       \
    template T decode<T>(const nlohmann::json&);                                                                       \
    template std::string toText<T>(const T&);                                                                          \
    template T fromText<T>(const std::string&);
MPCT_CODEC_FORMS(MPCT_CODEC_INSTANTIATE)
#undef MPCT_CODEC_INSTANTIATE

} // namespace mpct::codec
