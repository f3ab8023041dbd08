#pragma once
/// \file MetaTypes.h
/// Core value types carried by queued signals between the study thread and the views.
/// Included by every header whose signals or slots use them, before moc sees those.

#include "design/Study.h"
#include "session/Devices.h"

#include <QMetaType>

#include <vector>

Q_DECLARE_METATYPE(mpct::StudyProgress)
Q_DECLARE_METATYPE(mpct::StudyResult)
Q_DECLARE_METATYPE(std::vector<mpct::Candidate>)
Q_DECLARE_METATYPE(mpct::CachedProfile)
Q_DECLARE_METATYPE(mpct::SolverKind)
