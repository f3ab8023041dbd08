#include "codec/Differences.h"

#include "codec/Codec.h"

#include <nlohmann/json.hpp>

namespace mpct::codec {

namespace {

using nlohmann::json;

/// A value as a reader wants it beside another: strings bare, arrays of named objects (device
/// profiles) by their names, anything else as compact JSON, cut at 60 characters.
std::string shown(const json& v)
{
    if (v.is_null())
        return "(none)";
    if (v.is_string())
        return v.get<std::string>();
    if (v.is_array() && !v.empty() && v.front().is_object() && v.front().contains("name")) {
        std::string s;
        for (const json& e : v)
            s += (s.empty() ? "" : ", ") +
                 (e.contains("name") && e["name"].is_string() ? e["name"].get<std::string>() : std::string("?"));
        return s;
    }
    if (v.is_array() && v.empty())
        return "(none)";
    std::string s = v.dump();
    if (s.size() > 60)
        s = s.substr(0, 57) + "...";
    return s;
}

void walk(const std::string& path, const json& a, const json& b, std::vector<std::string>& out)
{
    if (a == b)
        return;
    if (a.is_object() && b.is_object()) {
        for (const auto& [key, va] : a.items())
            walk(path.empty() ? key : path + "." + key, va, b.contains(key) ? b[key] : json(), out);
        for (const auto& [key, vb] : b.items())
            if (!a.contains(key))
                walk(path.empty() ? key : path + "." + key, json(), vb, out);
        return;
    }
    out.push_back(path + ": " + shown(a) + " / " + shown(b));
}

} // namespace

std::vector<std::string> differences(const StudyOptions& a, const StudyOptions& b)
{
    std::vector<std::string> out;
    walk("", encode(a), encode(b), out);
    return out;
}

} // namespace mpct::codec
