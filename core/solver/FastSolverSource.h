#pragma once
/// \file FastSolverSource.h
/// The text of the fast solver's C iteration (mpct_fast_solver.h and .c), as compiled into this
/// program: the controller export writes it into the exported code, so there is one copy.

namespace mpct {

const char* fastSolverHeaderText();
const char* fastSolverSourceText();

} // namespace mpct
