#pragma once
/// \file Commands.h
/// The sub-commands of `mpctuner`. Each adds itself to the CLI11 app and returns the code the
/// process exits with through `exitCode`.

#include <CLI/CLI.hpp>

namespace mpct::cli {

void addCheckCommand(CLI::App& app, int& exitCode);
void addSimulateCommand(CLI::App& app, int& exitCode);
void addStudyCommand(CLI::App& app, int& exitCode);
void addCertifyCommand(CLI::App& app, int& exitCode);
void addWorkerCommand(CLI::App& app, int& exitCode);

} // namespace mpct::cli
