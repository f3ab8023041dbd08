#pragma once
/// \file Protocol.h
/// What crosses a process boundary, as one JSON object per line: the study set-up sent to a
/// worker once, evaluation requests, and their outcomes. Doubles round-trip exactly, so a study
/// gives the same results with one process or several.

#include "design/Evaluation.h"
#include "design/Study.h"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace mpct::protocol {

/// Everything a worker needs to evaluate requests on its own.
struct WorkerSetup {
    std::string problemText;
    std::string problemFile;
    std::vector<std::vector<Scenario>> batches;
    EvalOptions options;
};

nlohmann::json toJson(const DesignVector& pi);
DesignVector designVectorFromJson(const nlohmann::json& j);
nlohmann::json toJson(const Scenario& s);
Scenario scenarioFromJson(const nlohmann::json& j);
nlohmann::json toJson(const ScenarioOutcome& o);
ScenarioOutcome outcomeFromJson(const nlohmann::json& j);
nlohmann::json toJson(const BatchEvaluation& e);
BatchEvaluation batchFromJson(const nlohmann::json& j);
nlohmann::json toJson(const Candidate& c);
Candidate candidateFromJson(const nlohmann::json& j);
nlohmann::json toJson(const EvalOptions& o);
EvalOptions evalOptionsFromJson(const nlohmann::json& j);

std::string encodeSetup(const WorkerSetup& s);
WorkerSetup decodeSetup(const std::string& line);
std::string encodeRequest(long id, const EvalRequest& r);
EvalRequest decodeRequest(const std::string& line, long& id);
std::string encodeResult(long id, const BatchEvaluation& e);
/// Throws std::runtime_error when the worker reported an error for the request.
BatchEvaluation decodeResult(const std::string& line, long& id);
std::string encodeError(long id, const std::string& message);

} // namespace mpct::protocol
