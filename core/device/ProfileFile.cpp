#include "device/ProfileFile.h"

#include "base/Escape.h"
#include "base/Files.h"
#include "problem/TomlBounds.h"

#include "base/Machine.h"
#include "problem/ProblemReader.h"

#include <toml.hpp>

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

class Reader {
public:
    Reader(const std::string& text, std::string file) : m_text(text), m_file(std::move(file)) {}

    DeviceProfile run()
    {
        toml::value root;
        if (const size_t bad = invalidUtf8Offset(m_text); bad != std::string::npos) {
            const std::string before = m_text.substr(0, bad);
            const size_t nl = before.rfind('\n');
            fail(1 + static_cast<int>(std::count(before.begin(), before.end(), '\n')),
                 static_cast<int>(bad - (nl == std::string::npos ? 0 : nl + 1)) + 1,
                 "invalid UTF-8 (a TOML document is UTF-8 text)");
        }
        if (const auto beyond = tomlBeyondBounds(m_text)) {
            const std::string before = m_text.substr(0, beyond->first);
            const size_t nl = before.rfind('\n');
            fail(1 + static_cast<int>(std::count(before.begin(), before.end(), '\n')),
                 static_cast<int>(beyond->first - (nl == std::string::npos ? 0 : nl + 1)) + 1, beyond->second);
        }
        try {
            std::istringstream is(m_text);
            root = toml::parse(is, m_file);
        } catch (const toml::exception& e) {
            std::string what = e.what();
            what = what.substr(0, what.find('\n'));
            if (what.rfind("[error] ", 0) == 0)
                what = what.substr(8);
            if (const size_t colon = what.find(": "); what.rfind("toml::", 0) == 0 && colon != std::string::npos)
                what = what.substr(colon + 2); // toml11's internal function name
            fail(static_cast<int>(e.location().line()), static_cast<int>(e.location().column()),
                 "TOML syntax: " + what);
        }
        DeviceProfile d;
        checkKeys(root, "",
                  {"name", "processor", "date", "source", "solver", "model_hash", "margin", "costs", "validation"});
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

        const toml::value& costs = table(root, "costs");
        std::set<std::string> costKeys(std::begin(ModelClock::kTermNames), std::end(ModelClock::kTermNames));
        checkKeys(costs, "costs.", costKeys);
        std::array<double, ModelClock::kTerms> c{};
        for (int i = 0; i < ModelClock::kTerms; ++i) {
            // A profile written before a later cost existed lacks it and charges 0 for it.
            const bool optional = i >= ModelClock::kRequiredTerms;
            if (!optional || costs.as_table().count(ModelClock::kTermNames[i]))
                c[static_cast<size_t>(i)] = number(costs, ModelClock::kTermNames[i], "costs.", kProfileCostRange, true);
        }
        d.costs = ModelClock::Costs::fromArray(c);

        if (root.as_table().count("validation")) {
            const toml::value& v = table(root, "validation");
            std::set<std::string> keys{"solves", "closed_loops"};
            for (const auto& n : kValidationNumbers)
                keys.insert(n.key);
            checkKeys(v, "validation.", keys);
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
            fail(1, 1, e.what());
        }
        return d;
    }

private:
    [[noreturn]] void fail(int line, int column, const std::string& message) const
    {
        throw ProfileError(m_file + ":" + std::to_string(std::max(line, 1)) + ":" +
                           std::to_string(std::max(column, 1)) + ": " + message);
    }
    [[noreturn]] void fail(const toml::value& v, const std::string& field, const std::string& message) const
    {
        const auto loc = v.location();
        fail(static_cast<int>(loc.line()), static_cast<int>(loc.column()), field + ": " + message);
    }

    void checkKeys(const toml::value& t, const std::string& prefix, const std::set<std::string>& allowed) const
    {
        if (!t.is_table())
            fail(t, prefix.empty() ? "document" : prefix.substr(0, prefix.size() - 1), "expected a table");
        for (const auto& [k, v] : t.as_table())
            if (!allowed.count(k))
                fail(v, prefix + k, "unknown key");
    }

    const toml::value& get(const toml::value& t, const std::string& key, const std::string& prefix) const
    {
        const auto& tab = t.as_table();
        const auto it = tab.find(key);
        if (it == tab.end())
            fail(t, prefix + key, "missing");
        return it->second;
    }

    const toml::value& table(const toml::value& root, const std::string& key) const
    {
        const toml::value& v = get(root, key, "");
        if (!v.is_table())
            fail(v, key, "expected a table [" + key + "]");
        return v;
    }

    std::string text(const toml::value& t, const std::string& key) const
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
                  bool seconds = false) const
    {
        const toml::value& v = get(t, key, prefix);
        double d;
        if (v.is_floating())
            d = v.as_floating();
        else if (v.is_integer())
            d = static_cast<double>(v.as_integer());
        else
            fail(v, prefix + key, "expected a number");
        if (!(std::isfinite(d) && d >= r.lo && d <= r.hi)) {
            std::ostringstream os;
            os << std::setprecision(6) << "must be " << (seconds ? "a time " : "") << "in [" << r.lo << ", " << r.hi
               << "]" << (seconds ? " s" : "") << ", got " << d;
            fail(v, prefix + key, os.str());
        }
        return d;
    }

    const std::string& m_text;
    std::string m_file;
};

std::string quoted(const std::string& s) { return tomlString(s); }

} // namespace

DeviceProfile readProfile(const std::string& text, const std::string& fileName)
{
    if (text.size() > (1u << 20))
        throw ProfileError(fileName + ":1:1: a device profile is a few hundred bytes; this file has " +
                           std::to_string(text.size()));
    return Reader(text, fileName).run();
}

DeviceProfile readProfileFile(const std::string& path)
{
    try {
        return readProfile(readRegularFile(path, 1u << 20, "a device profile is a few hundred bytes, at most 1 MiB"),
                           path);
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
