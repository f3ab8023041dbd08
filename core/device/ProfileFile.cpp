#include "device/ProfileFile.h"

#include "base/Escape.h"
#include "base/Files.h"
#include "base/Machine.h"
#include "problem/TomlDocument.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>

namespace mpct {

namespace {

constexpr size_t kMaxProfileBytes = 1u << 20;

/// The numbers of [validation], in the order they are written.
struct ValidationNumber {
    const char* key;
    double ProfileValidation::*member;
    const char* comment;
};
constexpr ValidationNumber kValidationNumbers[] = {
    {"solve_median_error", &ProfileValidation::solveMedianError, "|predicted - measured| / measured, per solve"},
    {"solve_p95_error", &ProfileValidation::solveP95Error, ""},
    {"worst_median_error", &ProfileValidation::worstMedianError, "the same for each closed loop's worst solve"},
    {"worst_p95_error", &ProfileValidation::worstP95Error, ""},
    {"worst_ratio_median", &ProfileValidation::worstRatioMedian,
     "measured / predicted worst solve (without the margin)"},
    {"worst_ratio_p95", &ProfileValidation::worstRatioP95, ""},
    {"worst_ratio_p99", &ProfileValidation::worstRatioP99, ""},
    {"worst_ratio_max", &ProfileValidation::worstRatioMax, ""},
    {"coverage", &ProfileValidation::coverage, "share of closed loops whose worst solve is <= margin x predicted"},
};

/// A profile through the tool's TOML reading (problem/TomlDocument.h), stopping at the first error:
/// a profile is small and written by a tool, so one error is the whole story.
class Reader : public TomlDocument {
public:
    Reader(const std::string& text, std::string file) : TomlDocument(text, std::move(file)) {}

    DeviceProfile run()
    {
        const std::optional<toml::value> parsed =
            parse(kMaxProfileBytes, "a device profile is a few hundred bytes, at most 1 MiB");
        stopAtAnError();
        const toml::value& root = *parsed;
        DeviceProfile d;
        checkKeys(root, "",
                  {"name", "processor", "date", "source", "solver", "model_hash", "margin", "costs", "validation"});
        stopAtAnError();
        d.name = text(root, "name");
        d.processor = text(root, "processor");
        d.date = text(root, "date");
        d.source = text(root, "source");
        const toml::value& solver = get(root, "solver", "");
        if (!solver.is_string())
            fail(solver, "solver", "expected a string, one of " + enumChoices<SolverKind>());
        const auto kind = tryParseEnum<SolverKind>(solver.as_string().str);
        if (!kind)
            fail(solver, "solver",
                 "unknown solver '" + solver.as_string().str + "' (" + enumChoices<SolverKind>() + ")");
        d.solver = *kind;
        d.modelHash = text(root, "model_hash");
        if (d.modelHash.size() != 16 || d.modelHash.find_first_not_of("0123456789abcdef") != std::string::npos)
            fail(get(root, "model_hash", ""), "model_hash", "expected 16 hexadecimal digits (Model::hash)");
        d.margin = number(root, "margin", "", kProfileMarginRange);

        const toml::value& costs = section(root, "costs");
        std::set<std::string> costKeys(std::begin(ModelClock::kTermNames), std::end(ModelClock::kTermNames));
        checkKeys(costs, "costs", costKeys);
        stopAtAnError();
        std::array<double, ModelClock::kTerms> c{};
        for (int i = 0; i < ModelClock::kTerms; ++i) {
            // A profile written before a later cost existed lacks it and charges 0 for it.
            const bool optional = i >= ModelClock::kRequiredTerms;
            if (!optional || hasKey(costs, ModelClock::kTermNames[i]))
                c[static_cast<size_t>(i)] = number(costs, ModelClock::kTermNames[i], "costs.", kProfileCostRange, true);
        }
        d.costs = ModelClock::Costs::fromArray(c);

        if (hasKey(root, "validation")) {
            const toml::value& v = section(root, "validation");
            std::set<std::string> keys{"solves", "closed_loops"};
            for (const auto& n : kValidationNumbers)
                keys.insert(n.key);
            checkKeys(v, "validation", keys);
            stopAtAnError();
            d.validation.solves = static_cast<int>(number(v, "solves", "validation.", kProfileCountRange));
            d.validation.closedLoops = static_cast<int>(number(v, "closed_loops", "validation.", kProfileCountRange));
            for (const auto& n : kValidationNumbers)
                d.validation.*(n.member) =
                    number(v, n.key, "validation.",
                           n.member == &ProfileValidation::coverage ? kProfileCoverageRange : kProfileErrorRange);
        }
        try {
            d.validate();
        } catch (const std::exception& e) {
            throw ProfileError(m_file + ":1:1: " + e.what());
        }
        return d;
    }

private:
    void stopAtAnError() const
    {
        if (!errors().empty())
            throw ProfileError(errors().front().str());
    }
    [[noreturn]] void fail(const toml::value& v, const std::string& field, const std::string& message)
    {
        error(posOf(v), field + ": " + message);
        stopAtAnError();
        throw ProfileError(m_file); // not reached: stopAtAnError threw
    }

    const toml::value& get(const toml::value& t, const std::string& key, const std::string& prefix)
    {
        const toml::value* v = find(t, key);
        if (!v)
            fail(t, prefix + key, "missing");
        return *v;
    }

    const toml::value& section(const toml::value& root, const std::string& key)
    {
        const toml::value* v = table(root, key, true);
        stopAtAnError();
        return *v;
    }

    std::string text(const toml::value& t, const std::string& key)
    {
        const toml::value& v = get(t, key, "");
        if (!v.is_string())
            fail(v, key, "expected a string");
        std::string s = v.as_string().str;
        if (s.size() > 1000)
            fail(v, key, "longer than 1000 characters");
        return s;
    }

    double number(const toml::value& t, const std::string& key, const std::string& prefix, ProfileRange r,
                  bool seconds = false)
    {
        const toml::value& v = get(t, key, prefix);
        double d;
        if (v.is_floating() && !std::isfinite(v.as_floating())) {
            d = v.as_floating(); // refused below by the range, which says what is wanted
        } else {
            const std::optional<double> n = TomlDocument::number(v, prefix + key);
            stopAtAnError();
            d = *n;
        }
        if (!(std::isfinite(d) && d >= r.lo && d <= r.hi)) {
            std::ostringstream os;
            os << std::setprecision(6) << "must be " << (seconds ? "a time " : "") << "in [" << r.lo << ", " << r.hi
               << "]" << (seconds ? " s" : "") << ", got " << d;
            fail(v, prefix + key, os.str());
        }
        return d;
    }
};

std::string quoted(const std::string& s) { return tomlString(s); }

} // namespace

DeviceProfile readProfile(const std::string& text, const std::string& fileName) { return Reader(text, fileName).run(); }

DeviceProfile readProfileFile(const std::string& path)
{
    try {
        return readProfile(
            readRegularFile(path, kMaxProfileBytes, "a device profile is a few hundred bytes, at most 1 MiB"), path);
    } catch (const FileError& e) {
        throw ProfileError(e.positioned());
    }
}

std::string profileToToml(const DeviceProfile& d)
{
    std::ostringstream os;
    os << std::setprecision(17);
    os << "# mpctuner device profile: the model clock's costs for one device, solver and model.\n"
          "# A solve is charged  margin * (per_solve + per_iteration * iterations\n"
          "#   + sub_steps * (per_sub_step * evaluations + per_sub_step_gradient * (gradient + Hessian\n"
          "#   evaluations) + per_sub_step_hessian * Hessian evaluations)\n"
          "#   + per_iteration_nz2 * iterations * nz^2 + per_factorisation_nz3 * factorisations * nz^3\n"
          "#   + per_hessian_nz2 * Hessian evaluations * nz^2\n"
          "#   + per_hessian_step_nz * Hessian evaluations * steps * nz\n"
          "#   + per_derivative_step * (gradient + Hessian evaluations) * steps\n"
          "#   + per_solve_nz2 * nz^2 + per_qp_step_nz2 * QP steps * nz^2)  seconds, steps = N_pred\n"
          "#   (docs/method.md section 8).\n"
          "# With this profile a study's verdicts are the same on every machine and under any load.\n\n";
    os << "name = " << quoted(d.name) << "\n";
    os << "processor = " << quoted(d.processor) << "\n";
    os << "date = " << quoted(d.date) << "\n";
    os << "source = " << quoted(d.source) << "\n";
    os << "solver = " << quoted(toString(d.solver)) << "\n";
    os << "model_hash = " << quoted(d.modelHash) << "  # Model::hash of the problem it was fitted for\n";
    os << "margin = " << d.margin << "  # the modelled worst solve covers the measured one in "
       << "the margin set's closed loops\n\n";
    os << "[costs]  # seconds\n";
    const auto c = d.costs.asArray();
    for (int i = 0; i < ModelClock::kTerms; ++i)
        os << ModelClock::kTermNames[i] << " = " << c[static_cast<size_t>(i)] << "\n";
    os << "\n[validation]  # on closed loops kept out of the fit and out of the choice of the margin\n";
    os << "solves = " << d.validation.solves << "\n";
    os << "closed_loops = " << d.validation.closedLoops << "\n";
    for (const auto& n : kValidationNumbers) {
        os << n.key << " = " << d.validation.*(n.member);
        if (*n.comment)
            os << "  # " << n.comment;
        os << "\n";
    }
    return os.str();
}

void writeProfileFile(const std::string& path, const DeviceProfile& profile)
{
    if (!writeFileAtomically(path, profileToToml(profile)))
        throw std::runtime_error("cannot write " + path);
}

} // namespace mpct
