#pragma once
/// \file OcpBackend.h
/// How the sweeps run: natively compiled when that is available, or interpreted whatever (the
/// reference of tests and benchmarks; a machine without a C compiler). The programs take it from
/// their environment at their edge (app/Environment.h: MPCT_NATIVE=0) and pass it down.

#include "base/EnumNames.h"

#include <utility>

namespace mpct {

enum class OcpBackend { Native, Interpreted };
template <>
struct EnumNames<OcpBackend> {
    static constexpr const char* what = "OCP backend";
    static constexpr std::pair<OcpBackend, const char*> names[] = {{OcpBackend::Native, "native"},
                                                                   {OcpBackend::Interpreted, "interpreted"}};
};

} // namespace mpct
