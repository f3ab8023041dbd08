#pragma once
/// \file OcpModel.h
/// A compiled Model together with the code its OCPs run: the sweeps over the prediction compiled
/// to native code for this model (OcpNative.h) when a C compiler is available, else the
/// interpreter. Both give the same bits. Immutable and shared read-only by every Ocp,
/// Controller and thread of a study; the native code is built (or found in the cache) on first
/// use, once, thread-safe.

#include "base/EnumNames.h"
#include "model/Model.h"
#include "ocp/OcpBackend.h"

#include <memory>
#include <mutex>
#include <string>

namespace mpct {

class NativeKernels;

class OcpModel {
public:
    static std::shared_ptr<const OcpModel> make(std::shared_ptr<const Model> model,
                                                OcpBackend backend = OcpBackend::Native);
    /// Model::compile, then make. Throws CompileError.
    static std::shared_ptr<const OcpModel> compile(const Problem& problem, const std::string& fileName = "problem",
                                                   OcpBackend backend = OcpBackend::Native);

    const Model& model() const { return *m_model; }
    const std::shared_ptr<const Model>& sharedModel() const { return m_model; }
    OcpBackend backend() const { return m_backend; }
    /// The native sweeps, built on first use; null when they run interpreted.
    const NativeKernels* native() const;
    /// "native (<library>)" or "interpreted: <why>".
    const std::string& nativeStatus() const;

private:
    OcpModel(std::shared_ptr<const Model> model, OcpBackend backend) : m_model(std::move(model)), m_backend(backend) {}
    void ensureNative() const;

    std::shared_ptr<const Model> m_model;
    OcpBackend m_backend;
    mutable std::once_flag m_once;
    mutable std::shared_ptr<const NativeKernels> m_native;
    mutable std::string m_status;
};

} // namespace mpct
