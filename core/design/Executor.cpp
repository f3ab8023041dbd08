#include "design/Executor.h"

namespace mpct {

void SerialExecutor::run(const std::vector<EvalRequest>& requests,
                         const std::function<void(size_t, const BatchEvaluation&)>& done,
                         const std::function<bool()>& cancelled)
{
    for (size_t i = 0; i < requests.size(); ++i) {
        if (cancelled && cancelled())
            return;
        try {
            done(i, m_eval.evaluate(requests[i], cancelled));
        } catch (const EvaluationCancelled&) {
            return;
        }
    }
}

} // namespace mpct
