#pragma once
/// \file Problem.h
/// The problem a user writes (method.md §1) as a value type: names, sampling period, control bounds,
/// expressions (kept as text with their source position) and the scenario generator.
/// A Problem only ever comes out of ProblemReader after full validation.

#include <optional>
#include <string>
#include <vector>

namespace mpct {

/// 1-based line and column in the document.
struct SourcePos {
    int line = 0;
    int column = 0;
};

/// An expression as written, and where its first character is in the document.
struct ExprText {
    std::string text;
    SourcePos pos;
    bool operator==(const ExprText& o) const { return text == o.text; }
};

/// A named expression: a helper definition or a soft constraint.
struct NamedExpr {
    std::string name;
    ExprText expr;
    bool operator==(const NamedExpr& o) const { return name == o.name && expr == o.expr; }
};

/// How one component of x0, p or q is drawn for a scenario.
struct Distribution {
    enum class Kind { Constant, Uniform, Normal, RelativeNormal };
    Kind kind = Kind::Constant;
    double a = 0.0;   ///< Constant: value; Uniform: lo; Normal: mean; RelativeNormal: nominal
    double b = 0.0;   ///< Uniform: hi; Normal: std; RelativeNormal: rel_std; Constant: unused
    std::string text; ///< as written, e.g. "uniform(-0.8*pi, 0.8*pi)"

    /// The value the controller assumes when it is told to use nominal parameters: the constant,
    /// the middle of a uniform range, the mean, or the nominal value.
    double nominal() const;
    /// How far apart its values lie: the width of a uniform range, 4 standard deviations of a
    /// normal (4 rel_std |nominal| for a relative one), 0 for a constant. The at-rest test of
    /// the long run measures a state's motion against it (method.md §5).
    double spread() const;
    bool operator==(const Distribution& o) const { return kind == o.kind && a == o.a && b == o.b; }
};

/// What "settled" means for the long-run certificate (method.md §5, the document's [settle]).
struct SettleSpec {
    /// A declared band: |x - setpoint| <= tolerance, for a state with a set-point.
    struct Tolerance {
        std::string state;
        double value = 0.0; ///< in the state's unit
        bool operator==(const Tolerance&) const = default;
    };
    /// Empty: settled means at rest (every state still within `rest` of its range over the dwell).
    std::vector<Tolerance> tolerances;
    std::optional<double> dwell; ///< s, how long the criterion must hold; default: the study's window T
    std::optional<double> tMax;  ///< s, by when the loop must have settled; default: kSettleStepsDefault tau
    double rest = 1e-3;          ///< at rest: a state's motion over the dwell, as a share of its range
    bool operator==(const SettleSpec&) const = default;
};

/// The default T_max in basic sampling periods: tau is the problem's own time scale (the largest
/// step at which RK4 is accurate, so set by its fastest dynamics); 500 of them are 10 s on PVTOL.
constexpr double kSettleStepsDefault = 500;
/// T_max / tau at most: a closed loop keeps its trajectories in memory (and a study stores some).
constexpr double kSettleStepsMax = 1e5;

/// Bounds of one state (the document's [states]): soft constraints with the meaning of every
/// other one, c <= 0 and 1 = violated by 100 % (method.md §1), where 100 % is `scale` in the
/// state's unit. They follow the document's [constraints] in Problem::constraints.
struct StateBound {
    std::string state;
    std::optional<ExprText> min, max; ///< expressions of p and q
    std::optional<double> scale;      ///< as declared; default: the bound's magnitude
    bool operator==(const StateBound&) const = default;
};

/// The control moves du = u - u_prev (the document's [moves], method.md §4): du_0 is the first
/// block's difference from the control applied at the last updating instant, du_k the
/// difference between blocks k and k-1 (none inside a block, which is held for tau_u).
struct ControlMoves {
    std::vector<double> weight;  ///< [nu] or empty: J gains sum_i weight_i du_i^2 per instant
    std::vector<double> rateMax; ///< [nu] or empty: |du_i| <= rateMax_i tau_u, per unit of time (inf: none)
    std::optional<std::vector<double>> initial; ///< [nu] u_prev at the first instant (default: nominal u)
    /// True if the document declares a weight or a rate limit (else the moves change nothing).
    bool any() const;
    bool operator==(const ControlMoves&) const = default;
};

/// What the plant meets beyond the controller's model, drawn per scenario (method.md §5, "The loop
/// as deployed"): the document's [scenario.noise], [scenario.d] and [scenario.q_steps].
struct Disturbance {
    /// How the signal of one disturbance input d (a fourth kind of variable: the ODE's input
    /// the controller does not know, predicting with `nominal`) goes in a scenario.
    enum class Kind {
        Constant,  ///< `value` drawn once, held from t = 0
        Step,      ///< `nominal` until a drawn time `at`, then nominal + a drawn `size`
        Piecewise, ///< a drawn `value` held for each `period` (drawn once per scenario)
    };
    Kind kind = Kind::Constant;
    double nominal = 0.0;
    Distribution value;  ///< Constant and Piecewise: the value; Step: the size of the step
    Distribution at;     ///< Step: when, in the document's time unit
    Distribution period; ///< Piecewise: how long each value holds
    bool operator==(const Disturbance&) const = default;
};

/// Set-points that change: `count` steps of q, each a drawn time `at` after the one before (the
/// first after t = 0), each q listed taking a new drawn value.
struct SetpointSteps {
    int count = 0;
    Distribution at;
    std::vector<std::optional<Distribution>> q; ///< [nq] empty or a distribution per q: the q that step
    bool operator==(const SetpointSteps&) const = default;
};

/// The unit of every time of a document (tau, the rates of its ODE, [settle]'s dwell and T_max)
/// and of a study of it (T); the real-time budget alone is in seconds of computation, converted
/// once (Problem::secondsPerTimeUnit, method.md §2).
enum class TimeUnit { Seconds, Minutes, Hours };
/// The unit's symbol, as a document writes it: "s", "min", "h".
const char* timeUnitSymbol(TimeUnit unit);

struct Problem {
    std::string name;
    std::string description;
    TimeUnit timeUnit = TimeUnit::Seconds;
    double tau = 0.0; ///< basic sampling period, in timeUnit

    std::vector<std::string> x, u, p, q; ///< component names, in order
    /// Disturbance inputs of the ODE, in order: the model's parameter block holds p, then d.
    std::vector<std::string> d;

    std::vector<double> uMin, uMax;          ///< [nu]
    std::optional<std::vector<double>> uNom; ///< [nu] first initial guess of the solver

    std::vector<NamedExpr> helpers; ///< `let` definitions, each using only earlier ones
    std::vector<ExprText> ode;      ///< [nx], ode[i] = d x[i] / dt
    /// [nc], c_i <= 0, normalised: the document's [constraints], then one per declared state
    /// bound (StateBound, boundConstraints() of them), each "state.max" or "state.min".
    std::vector<NamedExpr> constraints;
    std::vector<StateBound> stateBounds;
    ControlMoves moves;
    ExprText stageCost;    ///< l(x, u, p, q)
    ExprText terminalCost; ///< Psi(x, p, q)

    std::vector<Distribution> x0, pDist, qDist; ///< [nx], [np], [nq]
    /// [nx] additive measurement noise of each state, seen by the controller only (empty: none).
    std::vector<Distribution> noise;
    std::vector<Disturbance> disturbances; ///< [nd], the signals of d
    SetpointSteps steps;

    /// Optional targets of some states, as expressions of p and q (drawn in the state charts).
    std::vector<NamedExpr> setpoints;
    /// The long run's settle criterion and horizon (defaults when the document says nothing).
    SettleSpec settle;

    /// Constraints that come from stateBounds (the last ones of `constraints`).
    int boundConstraints() const;
    /// The control every first guess starts from: u_nom if the document has one, else the middle
    /// of the bounds (the solver's first initial guess, and u_prev before the first instant).
    std::vector<double> nominalU() const;
    /// u_prev at the first updating instant: moves.initial, else nominalU().
    std::vector<double> firstUPrev() const;

    /// T_max: the document's, or kSettleStepsDefault tau.
    double settleTMax() const;
    /// Seconds per unit of the document's time: what turns dev_acc tau_u into a budget of
    /// seconds of computation.
    double secondsPerTimeUnit() const;
    /// " s", " min", " h": what follows every time shown.
    std::string unitSuffix() const { return std::string(" ") + timeUnitSymbol(timeUnit); }

    int nx() const { return static_cast<int>(x.size()); }
    int nu() const { return static_cast<int>(u.size()); }
    int np() const { return static_cast<int>(p.size()); }
    int nq() const { return static_cast<int>(q.size()); }
    int nc() const { return static_cast<int>(constraints.size()); }
    int nd() const { return static_cast<int>(d.size()); }
    /// True if a scenario of this problem has signals: noise, disturbances or set-point steps.
    bool hasSignals() const;
    /// [nd] the disturbances' nominal values: what the controller predicts with.
    std::vector<double> nominalD() const;

    /// Value of each declared set-point for parameters p [np], q [nq]: (state index, value).
    std::vector<std::pair<int, double>> setpointValues(const std::vector<double>& p,
                                                       const std::vector<double>& q) const;

    /// Nominal model parameters (p drawn at its nominal values).
    std::vector<double> nominalP() const;

    bool operator==(const Problem& o) const;
};

/// The hash of what the OCP of `problem` computes (Model::hash of the model it compiles to, without
/// compiling it): what a device profile records as the model it was calibrated for.
std::string modelHash(const Problem& problem);

} // namespace mpct
