#pragma once
/// \file SweepsSource.h
/// The text of ocp/mpct_sweeps.c and of its native row operations, ocp/mpct_sweeps_vector.h,
/// embedded at build time: every model's native source holds both (ocp/OcpNative.h), so the
/// native and the interpreted sweeps are one text.

namespace mpct {

const char* sweepsSourceText();
const char* sweepsVectorRowsText();

} // namespace mpct
