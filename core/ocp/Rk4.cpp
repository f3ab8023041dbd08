#include "ocp/Rk4.h"

#include <algorithm>

namespace mpct {

Rk4Workspace::Rk4Workspace(const Model& m)
    : in(static_cast<size_t>(m.numInputs())), x0(static_cast<size_t>(m.nx())), tape(static_cast<size_t>(m.workSize()))
{
    for (auto& v : k)
        v.resize(static_cast<size_t>(m.nx()));
}

void rk4Step(const Model& m, double* x, const double* u, const double* p, double h, Rk4Workspace& ws)
{
    const int nx = m.nx(), nu = m.nu();
    double* in = ws.in.data();
    std::copy(u, u + nu, in + nx);
    std::copy(p, p + m.np(), in + nx + nu);
    std::copy(x, x + nx, ws.x0.data());
    const double c[4] = {0.0, 0.5 * h, 0.5 * h, h};
    for (int s = 0; s < 4; ++s) {
        for (int i = 0; i < nx; ++i)
            in[i] = ws.x0[static_cast<size_t>(i)] + (s ? c[s] * ws.k[s - 1][static_cast<size_t>(i)] : 0.0);
        m.dynamics().eval(in, ws.k[s].data(), ws.tape.data());
    }
    for (int i = 0; i < nx; ++i) {
        const size_t j = static_cast<size_t>(i);
        x[i] = ws.x0[j] + h / 6.0 * (ws.k[0][j] + 2.0 * ws.k[1][j] + 2.0 * ws.k[2][j] + ws.k[3][j]);
    }
}

} // namespace mpct
