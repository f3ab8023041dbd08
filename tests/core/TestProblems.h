#pragma once
// Small problems written for the tests, compiled from document text.
#include "codec/Codec.h"
#include "ocp/OcpModel.h"
#include "problem/ProblemReader.h"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace mpct::test {

inline std::shared_ptr<const OcpModel> compileText(const std::string& text)
{
    ReadResult r = readProblem(text, "test.toml");
    if (!r.problem)
        throw std::runtime_error(r.errors.at(0).str());
    return OcpModel::compile(*r.problem);
}

/// The text of the shipped example `name`.
inline std::string exampleText(const std::string& name)
{
    std::ifstream f(std::string(MPCT_SOURCE_DIR) + "/resources/examples/" + name);
    std::stringstream text;
    text << f.rdbuf();
    return text.str();
}

inline std::shared_ptr<const OcpModel> example(const std::string& name)
{
    ReadResult r = readProblemFile(std::string(MPCT_SOURCE_DIR) + "/resources/examples/" + name);
    if (!r.problem)
        throw std::runtime_error(r.errors.at(0).str());
    return OcpModel::compile(*r.problem);
}

/// What a worker process or rank receives for the PVTOL example on `batches`: the fast solver,
/// the model clock.
inline WorkerSetup pvtolSetup(std::vector<std::vector<Scenario>> batches)
{
    WorkerSetup s;
    s.problemText = exampleText("pvtol.toml");
    s.problemFile = "pvtol.toml";
    s.batches = std::move(batches);
    s.options.clock = ClockKind::Model;
    s.options.solverKind = SolverKind::Fast;
    return s;
}

/// A problem from its variable part: `body` holds [variables] ... [scenario.*] sections.
inline std::string document(const std::string& body, double tau = 0.05)
{
    return "name = \"test\"\ntau = " + std::to_string(tau) + "\n" + body;
}

} // namespace mpct::test
