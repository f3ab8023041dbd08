#pragma once
/// \file Protocol.h
/// What crosses a process boundary, as one JSON object per line (forms in codec/Codec.h): the
/// study set-up sent to a worker once, evaluation requests, and their outcomes. Doubles
/// round-trip exactly, so a study gives the same results with one process or several.

#include "codec/Codec.h"

#include <string>

namespace mpct::protocol {

std::string encodeSetup(const WorkerSetup& s);
/// Throws codec::DecodeError.
WorkerSetup decodeSetup(const std::string& line);
std::string encodeRequest(long id, const EvalRequest& r);
/// Throws codec::DecodeError; `id` is set as soon as it is known.
EvalRequest decodeRequest(const std::string& line, long& id);
std::string encodeResult(long id, const BatchEvaluation& e);
std::string encodeError(long id, const std::string& message);
/// Throws codec::DecodeError for a line that is not a result, std::runtime_error when the worker
/// reported an error for the request.
BatchEvaluation decodeResult(const std::string& line, long& id);

} // namespace mpct::protocol
