#pragma once
/// \file Reproducible.h
/// GiNaC seeds its hashes with addresses (of type-info names), and its choice among equivalent
/// forms of an expression (term order, which sign a sum is written with) follows them. Under
/// address-space randomisation the same document then compiles to tapes that differ in the
/// last bits from one run to the next. Executables that must reproduce results bit for bit
/// (the CLI and its workers: resumed studies, --jobs) call this first: it re-executes the
/// program once with randomisation disabled for it (what `setarch -R` does).

namespace mpct {

/// Re-executes the current program without address-space randomisation, unless that is already
/// the case or not permitted (then it returns and the program runs as it is).
void ensureReproducibleLayout(char** argv);

} // namespace mpct
