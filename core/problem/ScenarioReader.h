#pragma once
/// \file ScenarioReader.h
/// The [scenario] section of a problem document (ScenarioReader.cpp), read into `p` through the
/// document's shared TOML reading (TomlDocument.h). Internal to the problem reader.

#include "problem/Problem.h"
#include "problem/TomlDocument.h"

#include <string>

namespace mpct {

/// Reads [scenario] of `root` into p.x0, pDist, qDist, noise, disturbances and steps; `unit` is the
/// document's time unit as messages show it (" s", " min", " h").
void readScenario(TomlDocument& doc, const toml::value& root, Problem& p, const std::string& unit);

/// How far noise drawn from `d` reaches from 0 in most draws: two standard deviations of a
/// normal one beyond its mean, the farther end of a uniform range, a constant bias.
double noiseReach(const Distribution& d);

/// `d` as messages print it (6 significant digits).
std::string formatted(double d);

} // namespace mpct
