#include "ocp/DesignVector.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace mpct {

int DesignVector::nSteps() const { return static_cast<int>(std::ceil(1.0 + mu_d * (kappa - 1) - 1e-12)); }

std::string DesignVector::str() const
{
    std::ostringstream os;
    os.precision(10);
    os << "kappa=" << kappa << ",mu_d=" << mu_d << ",N_pred=" << N_pred << ",n_ctr=" << n_ctr << ",rho_f=" << rho_f
       << ",rho_cstr=" << rho_cstr << ",max_iter=" << max_iter;
    return os.str();
}

DesignVector DesignVector::parse(const std::string& text)
{
    DesignVector d;
    std::stringstream ss(text);
    std::string item;
    std::vector<std::string> seen;
    while (std::getline(ss, item, ',')) {
        if (item.empty())
            continue;
        const auto eq = item.find('=');
        if (eq == std::string::npos)
            throw std::invalid_argument("setting: expected key=value, got '" + item + "'");
        const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
        double v;
        try {
            size_t used = 0;
            v = std::stod(value, &used);
            if (used != value.size())
                throw std::invalid_argument("");
        } catch (const std::exception&) {
            throw std::invalid_argument("setting: " + key + ": '" + value + "' is not a number");
        }
        if (std::find(seen.begin(), seen.end(), key) != seen.end())
            throw std::invalid_argument("setting: " + key + " is given twice");
        seen.push_back(key);
        auto integer = [&]() {
            if (v != std::floor(v) || !(v >= -2147483648.0 && v <= 2147483647.0))
                throw std::invalid_argument("setting: " + key + " must be an integer, got " + value);
            return static_cast<int>(v);
        };
        if (key == "kappa")
            d.kappa = integer();
        else if (key == "mu_d")
            d.mu_d = v;
        else if (key == "N_pred")
            d.N_pred = integer();
        else if (key == "n_ctr")
            d.n_ctr = integer();
        else if (key == "rho_f")
            d.rho_f = v;
        else if (key == "rho_cstr")
            d.rho_cstr = v;
        else if (key == "max_iter")
            d.max_iter = integer();
        else
            throw std::invalid_argument("setting: unknown key '" + key +
                                        "' (kappa, mu_d, N_pred, n_ctr, rho_f, rho_cstr, max_iter)");
    }
    // A partial setting is refused rather than completed with defaults nobody chose.
    std::string missing;
    for (const char* key : {"kappa", "mu_d", "N_pred", "n_ctr", "rho_f", "rho_cstr", "max_iter"})
        if (std::find(seen.begin(), seen.end(), key) == seen.end())
            missing.append(missing.empty() ? "" : ", ").append(key);
    if (!missing.empty())
        throw std::invalid_argument("setting: missing " + missing +
                                    " (a setting gives all of kappa, mu_d, N_pred, "
                                    "n_ctr, rho_f, rho_cstr, max_iter)");
    d.validate();
    return d;
}

void DesignVector::validate() const
{
    auto need = [](bool ok, const std::string& what) {
        if (!ok)
            throw std::invalid_argument("setting: " + what);
    };
    need(kappa >= 1, "kappa must be >= 1");
    need(kappa <= kMaxKappa, "kappa must be <= " + std::to_string(kMaxKappa));
    need(std::isfinite(mu_d) && mu_d >= 0 && mu_d <= 1, "mu_d must be in [0, 1]");
    need(N_pred >= 1, "N_pred must be >= 1");
    need(N_pred <= kMaxNPred, "N_pred must be <= " + std::to_string(kMaxNPred));
    need(n_ctr >= 1 && n_ctr <= N_pred, "n_ctr must be in [1, N_pred]");
    need(n_ctr <= kMaxNCtr, "n_ctr must be <= " + std::to_string(kMaxNCtr));
    need(std::isfinite(rho_f) && rho_f >= 0, "rho_f must be >= 0");
    need(std::isfinite(rho_cstr) && rho_cstr >= 0, "rho_cstr must be >= 0");
    need(max_iter >= 1, "max_iter must be >= 1");
    need(max_iter <= kMaxMaxIter, "max_iter must be <= " + std::to_string(kMaxMaxIter));
}

} // namespace mpct
