#pragma once
/// \file ConditionStyle.h
/// How every view shows a condition: one name and one colour per exclusion reason, so that the
/// reasons chart, the parallel coordinates and the table agree; and a solver, by one name.

#include "sim/Condition.h"
#include "solver/Solver.h"

#include <QColor>
#include <QString>

namespace mpct::gui {

/// The translated name of `c` ("real-time", "does not settle", ...).
QString conditionName(Condition c);
/// The translated short name of a solver ("Ipopt", "fast" / "rapide"), as the views name it.
QString solverName(SolverKind s);
/// The colour of candidates excluded for `c` (None: admissible).
QColor conditionColour(Condition c);

} // namespace mpct::gui
