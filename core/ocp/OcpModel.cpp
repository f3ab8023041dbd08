#include "ocp/OcpModel.h"

#include "ocp/OcpNative.h"

namespace mpct {

std::shared_ptr<const OcpModel> OcpModel::make(std::shared_ptr<const Model> model, OcpBackend backend)
{
    return std::shared_ptr<const OcpModel>(new OcpModel(std::move(model), backend));
}

std::shared_ptr<const OcpModel> OcpModel::compile(const Problem& problem, const std::string& fileName,
                                                  OcpBackend backend)
{
    return make(Model::compile(problem, fileName), backend);
}

void OcpModel::ensureNative() const
{
    std::call_once(m_once, [this] {
        if (m_backend == OcpBackend::Interpreted) {
            m_status = "interpreted (asked for)";
            return;
        }
        std::string error;
        m_native = NativeKernels::build(*m_model, error);
        m_status = m_native ? "native (" + m_native->path() + ")" : "interpreted: " + error;
    });
}

const NativeKernels* OcpModel::native() const
{
    ensureNative();
    return m_native.get();
}

const std::string& OcpModel::nativeStatus() const
{
    ensureNative();
    return m_status;
}

} // namespace mpct
