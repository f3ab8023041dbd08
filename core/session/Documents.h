#pragma once
/// \file Documents.h
/// Reading a problem document, the one way every client does it (the command line's check,
/// study, simulate and calibrate; the workbench's editor and its Open): the text as read, which
/// is what a study stores and hashes, and its problem or its errors, each at its file, line and
/// column.

#include "problem/Diagnostic.h"
#include "problem/Problem.h"
#include "problem/ProblemReader.h" // kMaxDocumentBytes

#include <optional>
#include <string>
#include <vector>

namespace mpct {

struct Document {
    std::string file;
    std::string text;               ///< as read (empty when the file could not be read)
    std::optional<Problem> problem; ///< set iff `errors` is empty
    Diagnostics errors;
    bool readable = true; ///< false: the file itself could not be read (errors[0] says why, at 1:1)

    /// Each error on its line, then how many there are and where: what a terminal shows.
    std::string errorReport() const;
};

Document readDocument(std::string text, std::string file);
/// The file at `path` (a regular file of at most 16 MiB), read and validated.
Document readDocumentFile(const std::string& path);

/// The words of the document language an editor shows as the language's own: the expression
/// language's functions and constants, the distributions and the signal kinds of [scenario].
std::vector<std::string> languageWords();

} // namespace mpct
