#pragma once
/// \file Condition.h
/// The conditions a closed loop must meet (method.md §5), as one enum: the verdicts of a scenario,
/// the reason a candidate was excluded, the colours and counts of every view.

#include "base/EnumNames.h"

namespace mpct {

/// Which condition failed, in the order a failure is reported when several did.
enum class Condition {
    None,        ///< every condition held
    Failure,     ///< numerical: a non-finite state, cost or control, or a solver error
    RealTime,    ///< a solve exceeded dev_acc tau_u
    Constraints, ///< a violation beyond c_max
    Contraction, ///< the open-loop cost did not contract by gamma over a window
    Settle,      ///< the long run: not settled by T_max
};
template <>
struct EnumNames<Condition> {
    static constexpr const char* what = "condition";
    // The first four names are those project files have always held ("failure: why" before 0.3).
    static constexpr std::pair<Condition, const char*> names[] = {
        {Condition::None, ""},
        {Condition::Failure, "failure"},
        {Condition::RealTime, "real-time"},
        {Condition::Constraints, "constraints"},
        {Condition::Contraction, "contraction"},
        {Condition::Settle, "settle"},
    };
};
/// Every condition that can fail, in reporting order (for tables and charts).
constexpr Condition kFailedConditions[] = {Condition::Failure, Condition::RealTime, Condition::Constraints,
                                           Condition::Contraction, Condition::Settle};

/// The words a report uses: "numerical failure", "real-time", "constraints", "contraction",
/// "does not settle" ("" for None).
inline const char* conditionWords(Condition c)
{
    switch (c) {
    case Condition::None: return "";
    case Condition::Failure: return "numerical failure";
    case Condition::RealTime: return "real-time";
    case Condition::Constraints: return "constraints";
    case Condition::Contraction: return "contraction";
    case Condition::Settle: return "does not settle";
    }
    return "?";
}

/// The first condition that failed, in the order of the enum.
inline Condition firstFailed(bool failed, bool realTime, bool constraints, bool contraction, bool settles)
{
    return failed         ? Condition::Failure
           : !realTime    ? Condition::RealTime
           : !constraints ? Condition::Constraints
           : !contraction ? Condition::Contraction
           : !settles     ? Condition::Settle
                          : Condition::None;
}

} // namespace mpct
