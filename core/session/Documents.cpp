#include "session/Documents.h"

#include "base/Files.h"
#include "expr/Ast.h"
#include "problem/ProblemReader.h"

namespace mpct {

std::string Document::errorReport() const
{
    std::string s = joinDiagnostics(errors);
    if (!errors.empty())
        s.append("\n")
            .append(std::to_string(errors.size()))
            .append(errors.size() == 1 ? " error in " : " errors in ")
            .append(file);
    return s;
}

Document readDocument(std::string text, std::string file)
{
    Document d;
    ReadResult r = readProblem(text, file);
    d.file = std::move(file);
    d.text = std::move(text);
    d.problem = std::move(r.problem);
    d.errors = std::move(r.errors);
    return d;
}

Document readDocumentFile(const std::string& path)
{
    try {
        return readDocument(readRegularFile(path, kMaxDocumentBytes, "a problem document is at most 16 MiB"), path);
    } catch (const FileError& e) {
        Document d;
        d.file = path;
        d.readable = false;
        d.errors.push_back({path, SourcePos{1, 1}, e.reason}); // the file as a whole: its first place
        return d;
    }
}

std::vector<std::string> languageWords()
{
    std::vector<std::string> words;
    for (const BuiltinFunction& f : builtinFunctions())
        words.emplace_back(f.name);
    for (const std::string& w : scenarioWords())
        words.push_back(w);
    for (const std::string& c : builtinConstants())
        words.push_back(c);
    return words;
}

} // namespace mpct
