#pragma once
/// \file ProblemReader.h
/// Reads and validates problem documents (TOML, see resources/examples/*.toml and the README's
/// "Problem documents" section). Every error carries its line and column; a Problem is returned
/// only when there is none.

#include "problem/Diagnostic.h"
#include "problem/Problem.h"

#include <optional>
#include <string>
#include <vector>

namespace mpct {

/// Limits of a document, far above any real model; beyond them, a positioned error (the
/// expressions have theirs too: expr/ExpressionParser.h).
constexpr size_t kMaxDocumentBytes = 16u << 20; ///< 16 MiB

/// The offset of the first byte that is not part of valid UTF-8, or std::string::npos. TOML
/// documents must be UTF-8, and toml11 3.7 reads past its buffer when reporting invalid UTF-8
/// inside a multi-line literal string (found by the fuzzer), so documents are checked first.
size_t invalidUtf8Offset(const std::string& text);
constexpr double kMinTau = 1e-6; ///< s: the basic sampling period, a microsecond ...
constexpr double kMaxTau = 1e4;  ///< ... to nearly three hours

struct ReadResult {
    std::optional<Problem> problem; ///< set iff `errors` is empty
    Diagnostics errors;
};

/// Parses and validates `text`; `fileName` only labels the diagnostics.
ReadResult readProblem(const std::string& text, const std::string& fileName);

/// The words [scenario] knows beside numbers and names: its distributions and signal kinds.
std::vector<std::string> scenarioWords();

/// Reads the file at `path` (a missing or unreadable file is reported as a diagnostic at 0:0).
ReadResult readProblemFile(const std::string& path);

} // namespace mpct
