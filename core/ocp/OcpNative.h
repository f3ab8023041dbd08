#pragma once
/// \file OcpNative.h
/// The OCP's forward sweeps over the prediction (OcpStagewise.cpp) generated as C for one model
/// and compiled to native code, as acados and CasADi generate theirs: the model's tapes become
/// straight-line code with their constants folded in, and the sensitivity kernels are unrolled
/// over the structural non-zeros at a fixed row width. Everything from RK4 through the local
/// Gauss-Newton model of each prediction step is in the generated code; the backward sweeps,
/// which run once per prediction step, stay in C++.
///
/// The generated code performs the interpreter's floating-point operations in the
/// interpreter's order and is compiled without contraction, so both backends give the same
/// bits (a test compares them with ==): studies reproduce whether or not a machine can compile.
/// A model is compiled on first use and kept in a cache (exec/NativeLibrary.h); with no C
/// compiler, or with MPCT_NATIVE=0, the interpreter runs and Model::nativeStatus says why.

#include "model/Model.h"

#include <memory>
#include <string>

namespace mpct {

class NativeLibrary;

class NativeKernels {
public:
    /// One forward sweep: simulates from x0, writes x_N to `x` and per prediction step k the
    /// sensitivity P_k [nx x W], the local gradient q_k [W] and, if dims[3], the local
    /// Gauss-Newton matrix Q_k [W x W] (W = stageStride(nx, nu), rows padded with zeros).
    /// dims = {N_pred, n_ctr, n_steps, want Q}, scalars = {h, h / N_pred, rho_cstr / N_pred}.
    /// Returns the running cost (the terminal penalty is not included).
    using Forward = double (*)(const double* z, const double* x0, const double* p, const double* q, const int* dims,
                               const double* scalars, double* x, double* stepP, double* stepq, double* stepQ);
    /// The same sweep with values only.
    using Values = double (*)(const double* z, const double* x0, const double* p, const double* q, const int* dims,
                              const double* scalars, double* x);

    /// The C source for `model`.
    static std::string source(const Model& model);
    /// Generates, compiles (or finds in the cache) and loads; null with `error` set on failure.
    static std::shared_ptr<const NativeKernels> build(const Model& model, std::string& error);

    Forward forward = nullptr;
    Values values = nullptr;
    /// The shared object in the cache.
    const std::string& path() const;

private:
    std::shared_ptr<const NativeLibrary> m_lib;
};

} // namespace mpct
