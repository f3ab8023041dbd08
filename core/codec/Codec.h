#pragma once
/// \file Codec.h
/// Every JSON form of the project in one module: the worker protocol's messages, the project
/// file's payloads and the exports. Each type's form is one field list (Codec.cpp), so adding a
/// field touches one place, and encoding, decoding and checking cannot drift apart.
///
/// Decoding trusts nothing: a missing or unknown key, a wrong type, a number out of its range or
/// not finite, an unknown enum name, or a value its type's validate() refuses, throws
/// DecodeError naming the path in the document ("bounds.kappa[1]: ..."). Callers add where the
/// document came from (a file, a table and a row; a worker).

#include "design/Study.h"
#include "ocp/OcpModel.h"

#include <nlohmann/json_fwd.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace mpct {

/// Everything a worker needs to evaluate requests on its own (the first protocol line).
struct WorkerSetup {
    std::string problemText;
    std::string problemFile;
    std::vector<std::vector<Scenario>> batches;
    EvalOptions options;
    /// How the worker runs the sweeps: as the study's own process does.
    OcpBackend backend = OcpBackend::Native;
};

/// One evaluation request on the protocol.
struct RequestMessage {
    long id = 0;
    EvalRequest request;
};

/// A worker's answer: the outcome of request `id`, or why it could not be evaluated.
struct ResultMessage {
    long id = 0;
    BatchEvaluation outcome;
    std::string error; ///< empty on success
};

/// The certificate an exported setting carries.
struct ExportedCertificate {
    long scenarios = 0; ///< passed by every admissible setting (nb nsb)
    double eta = 1.0, delta = 1e-3;
    CertificationBound bound = CertificationBound::Conservative;
    std::string statement; ///< "with confidence 1 - delta, failure probability <= eta"
};

/// The conditions the certificate holds under.
struct ExportedConditions {
    double devAcc = 1.0, gamma = 0.98, cMax = 0.1, T = 0.5;
    ClockKind clock = ClockKind::Model;
    Horizon horizon = Horizon::Window; ///< exports before the long run: the paper's window
    Delay delay = Delay::None;         ///< exports before the delay: the paper's, none
    bool scenarioSignals = false;      ///< the document's noise, disturbances and set-point steps were met
    double tMax = 0.0;                 ///< s, long run: by when every loop settled
    std::string statement;             ///< describeConditions(): what the certificate covers, in words
};

/// How an exported setting computes its control: the solver and the transcription the study
/// certified (the JSON, the C header and the exported controller's README say the same).
struct ExportedController {
    SolverKind solver = SolverKind::Ipopt;
    HessianMode hessian = HessianMode::GaussNewton;
    double tol = 1e-8;
    std::string integration, parameterisation, penalty; ///< the transcription, in words
    std::vector<double> uMin, uMax;                     ///< [nu] control bounds
    bool nominalModel = false;                          ///< the controller assumed the nominal p
    std::string device;                                 ///< the device profile's summary, "" without
};

/// `mpctuner export --format json`: one setting of a study, what it implies and what certifies it.
struct ExportedSetting {
    std::string problem, problemHash;
    long study = 0;
    int candidate = 0;
    Candidate::Status status = Candidate::Status::Pending;
    DesignVector setting;
    int nSteps = 1;
    double tau = 0, tauU = 0, tPred = 0, alpha = 0;
    Sigma sigma{};
    double cost = 0, worstCRT = 0, worstCGamma = 0, worstCCstr = 0;
    ExportedCertificate certificate;
    ExportedConditions conditions;
    ExportedController controller;
};

} // namespace mpct

namespace mpct::codec {

struct DecodeError : std::runtime_error {
    DecodeError(std::string path, std::string message);
    std::string path;    ///< where in the document, "" for the whole of it
    std::string message; ///< what is wrong there
};

/// The JSON form of `value`.
template <class T>
nlohmann::json encode(const T& value);
/// The value of a JSON form, checked; throws DecodeError.
template <class T>
T decode(const nlohmann::json& json);
/// Compact JSON text.
template <class T>
std::string toText(const T& value);
/// Parses and decodes; text that is not JSON is a DecodeError too.
template <class T>
T fromText(const std::string& text);

/// The forms there are, each instantiated once in Codec.cpp: X(type) for every one.
#define MPCT_CODEC_FORMS(X)                                                                                            \
    X(DesignVector)                                                                                                    \
    X(DesignBounds)                                                                                                    \
    X(Scenario)                                                                                                        \
    X(ScenarioOutcome)                                                                                                 \
    X(BatchEvaluation)                                                                                                 \
    X(Exclusion)                                                                                                       \
    X(Candidate)                                                                                                       \
    X(DeviceProfile)                                                                                                   \
    X(EvalOptions)                                                                                                     \
    X(StudyOptions)                                                                                                    \
    X(ClosedLoopResult)                                                                                                \
    X(WorkerSetup)                                                                                                     \
    X(RequestMessage)                                                                                                  \
    X(ResultMessage)                                                                                                   \
    X(ExportedController)                                                                                              \
    X(ExportedSetting)                                                                                                 \
    X(std::vector<double>)

#define MPCT_CODEC_DECLARE(T)                                                                                          \
    extern template nlohmann::json encode<T>(const T&);                                                                \
    extern template T decode<T>(const nlohmann::json&);                                                                \
    extern template std::string toText<T>(const T&);                                                                   \
    extern template T fromText<T>(const std::string&);
MPCT_CODEC_FORMS(MPCT_CODEC_DECLARE)
#undef MPCT_CODEC_DECLARE

} // namespace mpct::codec
