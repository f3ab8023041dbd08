#include "exec/Protocol.h"

#include <nlohmann/json.hpp>

namespace mpct::protocol {

std::string encodeSetup(const WorkerSetup& s) { return codec::toText(s); }

WorkerSetup decodeSetup(const std::string& line) { return codec::fromText<WorkerSetup>(line); }

std::string encodeRequest(long id, const EvalRequest& r) { return codec::toText(RequestMessage{id, r}); }

EvalRequest decodeRequest(const std::string& line, long& id)
{
    // The id first, so that even a request that does not decode gets its error answered.
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_object() && j.contains("id") && j["id"].is_number_integer())
        id = j["id"].get<long>();
    RequestMessage m = codec::fromText<RequestMessage>(line);
    id = m.id;
    return m.request;
}

std::string encodeResult(long id, const BatchEvaluation& e) { return codec::toText(ResultMessage{id, e, {}}); }

std::string encodeError(long id, const std::string& message) { return codec::toText(ResultMessage{id, {}, message}); }

BatchEvaluation decodeResult(const std::string& line, long& id)
{
    ResultMessage m = codec::fromText<ResultMessage>(line);
    id = m.id;
    if (!m.error.empty())
        throw std::runtime_error("worker: " + m.error);
    return m.outcome;
}

} // namespace mpct::protocol
