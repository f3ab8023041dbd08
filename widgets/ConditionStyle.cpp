#include "ConditionStyle.h"
#include "Shown.h"
#include "solver/SolverRegistry.h"

#include <QCoreApplication>

namespace mpct::gui {

QString conditionName(Condition c)
{
    switch (c) {
    case Condition::None: return QCoreApplication::translate("ConditionStyle", "admissible");
    case Condition::Failure: return QCoreApplication::translate("ConditionStyle", "numerical failure");
    case Condition::RealTime: return QCoreApplication::translate("ConditionStyle", "real-time");
    case Condition::Constraints: return QCoreApplication::translate("ConditionStyle", "constraints");
    case Condition::Contraction: return QCoreApplication::translate("ConditionStyle", "contraction");
    case Condition::Settle: return QCoreApplication::translate("ConditionStyle", "does not settle");
    }
    return {};
}

QString solverName(SolverKind s) { return shown(Phrase(solverInfo(s).name)); }

QColor conditionColour(Condition c)
{
    // Apart in hue and lightness, so that they stay apart for the common colour-vision deficiencies.
    switch (c) {
    case Condition::None: return QColor(0, 150, 70);
    case Condition::Failure: return QColor(90, 90, 90);
    case Condition::RealTime: return QColor(230, 140, 0);
    case Condition::Constraints: return QColor(200, 30, 30);
    case Condition::Contraction: return QColor(120, 60, 180);
    case Condition::Settle: return QColor(30, 110, 200);
    }
    return QColor(0, 0, 0);
}

} // namespace mpct::gui
