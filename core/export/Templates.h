#pragma once
/// \file Templates.h
/// The fixed C text of the exported controller, kept as C files in export/templates/ (read,
/// formatted and, through the export tests, compiled as C) and embedded at build time
/// (core/CMakeLists.txt), as the fast solver's source is.

namespace mpct {

/// mpct_controller.h after the setting's #defines: the status, stats and controller types and
/// the calls.
const char* controllerApiTemplate();
/// mpct_controller.c after the setting's constants: the controller's calls.
const char* controllerGlueTemplate();
/// replay.c: the closed loop (or a replay of measured states) with the exported controller.
const char* replayTemplate();
/// The Makefile of the export.
const char* makefileTemplate();

/// The control moves' term (ocp/mpct_moves.h and .c), as the study's Ocp compiles it.
const char* movesHeaderText();
const char* movesSourceText();

} // namespace mpct
