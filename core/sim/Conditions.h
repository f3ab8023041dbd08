#pragma once
/// \file Conditions.h
/// What a closed loop must do to pass, in words: the conditions, how the loop is deployed and what
/// "settled" means, as phrases (base/Phrase.h) that the command line renders in English and the
/// workbench in its language, for every place that states a certificate.

#include "base/Phrase.h"
#include "problem/Problem.h"

#include <string>

namespace mpct {

struct SimOptions;

/// What a closed loop of `problem` must do under `options`, for every place that states a
/// certificate (report, JSON, export, workbench): "each closed loop settled by T_max = 10 s (...)".
/// The phrase for a client to render in its language; describeConditions is it in English.
Phrase conditionsPhrase(const Problem& problem, const SimOptions& options);
std::string describeConditions(const Problem& problem, const SimOptions& options);
/// How the loop is deployed: when a solve's control applies and from what state, and what the
/// scenarios' signals add (noise, disturbances, set-point steps).
Phrase deploymentPhrase(const Problem& problem, const SimOptions& options);
std::string describeDeployment(const Problem& problem, const SimOptions& options);
/// How "settled" is meant for `problem`: "y, z within 0.05, 0.05 of their set-points for 0.5 s"
/// or "at rest (...) for 0.5 s" (`window`: the study's T, the dwell's default; 0: unknown).
Phrase settlePhrase(const Problem& problem, double window);
std::string describeSettle(const Problem& problem, double window);

} // namespace mpct
