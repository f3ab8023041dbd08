#pragma once
/// \file OcpNative.h
/// The OCP's sweeps over the prediction (ocp/mpct_sweeps.c) compiled to native code for one
/// model, as acados and CasADi generate theirs: the model's tapes become straight-line stage
/// functions with their constants folded in, the sensitivity kernels are unrolled over the
/// structural non-zeros, and a row of (x, u) is one vector type of fixed length, which the
/// compiler vectorises for the machine it runs on. The sweeps themselves (RK4, sensitivities, the
/// local Gauss-Newton models, the terminal penalty and the backward sweeps) are the text the
/// interpreter runs too (ocp/mpct_sweeps_interpreted.c), appended verbatim.
///
/// Both stage functions perform the same floating-point operations in the same order and are
/// compiled without contraction, so both backends give the same bits (a test compares them with
/// ==): studies reproduce whether or not a machine can compile.
/// A model is compiled on first use and kept in a cache (base/NativeLibrary.h); with no C
/// compiler, or with OcpBackend::Interpreted, the interpreter runs and OcpModel::nativeStatus
/// says why.

#include "model/Model.h"

#include <memory>
#include <string>

namespace mpct {

class NativeLibrary;

class NativeKernels {
public:
    /// J(z), its gradient `grad` [nz] and, if `hess` is not null, the condensed Gauss-Newton
    /// Hessian [nz x nz] (column-major), as Ocp::gaussNewton. dims = {N_pred, n_ctr, n_steps,
    /// nz}, scalars = {h, h / N_pred, rho_cstr / N_pred, rho_f}; the buffers are the
    /// workspace's: x [nx], stepP, stepq, stepQ, S0, S1 (see OcpWorkspace; S0 and S1 hold
    /// nx rows of nz rounded up to a multiple of 8).
    using Evaluate = double (*)(const double* z, const double* x0, const double* p, const double* q, const int* dims,
                                const double* scalars, double* grad, double* hess, double* x, double* stepP,
                                double* stepq, double* stepQ, double* S0, double* S1);
    /// J(z) alone, as Ocp::cost; x [nx] receives x_N.
    using Cost = double (*)(const double* z, const double* x0, const double* p, const double* q, const int* dims,
                            const double* scalars, double* x);

    /// The C source for `model`.
    static std::string source(const Model& model);
    /// The part of every model's source that does not depend on the model: the sweeps' loops
    /// and the math prelude (expr/mpct_math.h). What an evaluation costs changes with it.
    static std::string modelIndependentSource();
    /// Instructions of the model's tapes the generated code holds.
    static int instructions(const Model& model);
    /// Larger models run interpreted (the same bits): GCC takes about 2 s for this many, and its
    /// time grows quadratically beyond (40 s at 24,000). Real models have a few hundred.
    static constexpr int kMaxInstructions = 4000;
    /// Generates, compiles (or finds in the cache) and loads; null with `error` set on failure.
    static std::shared_ptr<const NativeKernels> build(const Model& model, std::string& error);

    Evaluate evaluate = nullptr;
    Cost cost = nullptr;
    /// The shared object in the cache.
    const std::string& path() const;

private:
    std::shared_ptr<const NativeLibrary> m_lib;
};

} // namespace mpct
