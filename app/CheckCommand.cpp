// `mpctuner check FILE`: validate a problem document and summarise it.
#include "Commands.h"

#include "design/StudyOptions.h"
#include "session/Documents.h"
#include "session/Inspection.h"
#include "sim/ClosedLoop.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <utility>

namespace mpct::cli {

namespace {

std::string fmtShort(double v)
{
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
}

std::string join(const std::vector<std::string>& v)
{
    std::string s;
    for (const auto& n : v)
        s += (s.empty() ? "" : ", ") + n;
    return s;
}

int runCheck(const std::string& file, bool listing, bool nativeSource, OcpBackend backend)
{
    Document r = readDocumentFile(file);
    if (!r.problem) {
        std::cerr << r.errorReport() << "\n";
        return 1;
    }
    ModelInspection model;
    try {
        model = inspectModel(*r.problem, file, backend, listing, nativeSource);
    } catch (const CompileError& e) {
        for (const auto& d : e.diagnostics)
            std::cerr << d.str() << "\n";
        return 1;
    }
    const Problem& p = *r.problem;
    std::cout << file << ": " << (p.name.empty() ? "(unnamed)" : p.name) << " is valid\n";
    std::cout << "  nx=" << p.nx() << " nu=" << p.nu() << " np=" << p.np() << " nq=" << p.nq()
              << (p.d.empty() ? std::string() : " nd=" + std::to_string(p.nd())) << " nc=" << p.nc()
              << "  tau=" << p.tau << p.unitSuffix()
              << (p.timeUnit == TimeUnit::Seconds ? ""
                                                  : " (budgets in seconds: dev_acc tau_u x " +
                                                        std::to_string(static_cast<int>(p.secondsPerTimeUnit())) + ")")
              << "\n";
    std::cout << "  x: " << join(p.x) << "\n  u: " << join(p.u) << "\n";
    if (!p.p.empty())
        std::cout << "  p: " << join(p.p) << "\n";
    if (!p.q.empty())
        std::cout << "  q: " << join(p.q) << "\n";
    if (!p.d.empty())
        std::cout << "  d: " << join(p.d) << " (disturbances: the plant meets their signals, the controller predicts "
                  << "with their nominal values)\n";
    // Every soft constraint, the state bounds' as the document declared them.
    const size_t fromDocument = p.constraints.size() - static_cast<size_t>(p.boundConstraints());
    for (size_t i = 0; i < p.constraints.size(); ++i)
        std::cout << (i == 0 ? "  constraints (c <= 0): " : ", ") << p.constraints[i].name
                  << (i >= fromDocument ? " [states]" : "");
    if (!p.constraints.empty())
        std::cout << "\n";
    for (const StateBound& b : p.stateBounds) {
        std::cout << "    " << b.state << " in [" << (b.min ? b.min->text : "-inf") << ", "
                  << (b.max ? b.max->text : "inf") << "]";
        if (b.scale)
            std::cout << ", scale " << *b.scale << " (1 = violated by " << *b.scale << ")";
        else
            std::cout << ", scale: the bound's magnitude";
        std::cout << "\n";
    }
    if (p.moves.any()) {
        const std::vector<double> first = p.firstUPrev();
        std::cout << "  moves du = u - u_prev:";
        for (size_t j = 0; j < p.u.size(); ++j) {
            const double w = p.moves.weight.empty() ? 0.0 : p.moves.weight[j];
            const double r = p.moves.rateMax.empty() ? HUGE_VAL : p.moves.rateMax[j];
            std::cout << (j ? ";" : "") << " " << p.u[j] << ": weight " << w << ", "
                      << (std::isfinite(r) ? "|du| <= " + fmtShort(r) + " per" + p.unitSuffix() + " x tau_u"
                                           : std::string("no rate limit"))
                      << ", first u_prev " << first[j];
        }
        std::cout << "\n";
    }
    // What the scenarios' signals add to every closed loop of a study (method.md §5).
    if (p.hasSignals()) {
        SimOptions deployed = recommendedStudyOptions().eval.sim;
        std::cout << "  deployed: " << describeDeployment(p, deployed) << "\n";
    }
    // What the long-run certificate will ask of every closed loop (the dwell defaults to the
    // study's window T, which the document does not know).
    std::cout << "  settle: " << describeSettle(p, 0.0) << ", by T_max = " << p.settleTMax() << p.unitSuffix()
              << (p.settle.tMax ? "" : " (500 tau)") << "\n";
    std::cout << "  instructions per function:\n";
    // Structural zeros are skipped by the OCP's derivative sweeps: worth seeing.
    for (const ModelInspection::Function& f : model.functions) {
        char label[16];
        std::snprintf(label, sizeof label, "%-15s", f.name.c_str());
        std::cout << "    " << label << ": " << f.instructions << " (" << f.outputs
                  << (f.outputs == 1 ? " output, " : " outputs, ") << f.nonzero << " not structurally zero)\n";
    }
    std::cout << "  OCP sweeps: " << model.sweeps << "\n";
    if (listing)
        for (const ModelInspection::Function& f : model.functions)
            std::cout << "\n# " << f.name << "\n" << f.listing;
    if (nativeSource)
        std::cout << "\n" << model.nativeSource;
    return 0;
}

} // namespace

void addCheckCommand(CLI::App& app, int& exitCode, const Launch& launch)
{
    auto* cmd = app.add_subcommand("check", "Validate a problem document and print a summary");
    auto file = std::make_shared<std::string>();
    auto listing = std::make_shared<bool>(false);
    cmd->add_option("FILE", *file, "problem document (.toml)")->required();
    cmd->add_flag("--listing", *listing, "also print the compiled instructions of every function");
    auto nativeSource = std::make_shared<bool>(false);
    cmd->add_flag("--native-source", *nativeSource, "also print the C code generated for the OCP's sweeps");
    cmd->callback([file, listing, nativeSource, backend = launch.backend, &exitCode] {
        exitCode = runCheck(*file, *listing, *nativeSource, backend);
    });
}

} // namespace mpct::cli
