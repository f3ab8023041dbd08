#pragma once
/// \file Fields.h
/// The machinery behind Codec.h: a JSON object form is declared once per type, as a list of
/// fields (key, member, limits), and encoding, decoding and checking all follow that list.
/// Decoding refuses what the list does not describe: a missing key, an unknown key, a value of
/// the wrong type, out of its limits or not finite, an unknown enum name; each error names the
/// path in the document. Included by the codec's own sources only.

#include "base/EnumNames.h"
#include "codec/Codec.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace mpct::codec::detail {

using Json = nlohmann::json;

/// What a decoded number (or every number of a list) must satisfy beyond its type.
struct Limits {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    /// Doubles: NaN and infinities refused. Where a producer can record them (the indicators of
    /// a failed closed loop, a diverged trajectory), they are allowed and written as "nan",
    /// "inf" and "-inf" (JSON has no such numbers).
    bool finite = true;
};
constexpr Limits kAnyDouble{-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), false};
constexpr Limits atLeast(double lo) { return Limits{lo}; }
constexpr Limits within(double lo, double hi) { return Limits{lo, hi}; }

std::string at(const std::string& path, const std::string& key);
std::string at(const std::string& path, size_t index);
[[noreturn]] void fail(const std::string& path, const std::string& message);
std::string show(double v);

template <class T>
struct Record; ///< specialised per type: `static constexpr auto fields = std::tuple{...}`

template <class T>
concept IsRecord = requires
{
    Record<T>::fields;
};

template <class T>
concept HasValidate = requires(const T& t)
{
    t.validate();
};

/// One member of an object form.
template <class T, class M>
struct Field {
    const char* key;
    M T::*member;
    Limits limits = {};
    bool optional = false; ///< may be absent (files written before it existed): the default stays
};

/// A member of a member, written at the outer level (the flat forms of nested options).
template <class T, class S, class M>
struct SubField {
    const char* key;
    S T::*outer;
    M S::*member;
    Limits limits = {};
    bool optional = false;
};

/// A member encoded by hand (a pair of bounds as [lo, hi], a fixed-size array).
template <class T>
struct Custom {
    const char* key;
    void (*encode)(Json&, const T&);
    void (*decode)(const Json&, T&, const std::string& path);
    bool optional = false;
};

// ---- values -------------------------------------------------------------------------------------

inline void encodeValue(Json& j, bool v, const Limits&) { j = v; }
inline void encodeValue(Json& j, const std::string& v, const Limits&) { j = v; }
template <std::integral I>
void encodeValue(Json& j, I v, const Limits&)
{
    j = v;
}
inline void encodeValue(Json& j, double v, const Limits&)
{
    if (std::isfinite(v))
        j = v;
    else
        j = std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf";
}
template <NamedEnum E>
void encodeValue(Json& j, E v, const Limits&)
{
    j = toString(v);
}
template <IsRecord T>
void encodeValue(Json& j, const T& v, const Limits&);
template <class T>
void encodeValue(Json& j, const std::vector<T>& v, const Limits& l)
{
    j = Json::array();
    for (const T& e : v) {
        Json item;
        encodeValue(item, e, l);
        j.push_back(std::move(item));
    }
}

void decodeValue(const Json& j, bool& v, const std::string& path, const Limits&);
void decodeValue(const Json& j, std::string& v, const std::string& path, const Limits&);
void decodeValue(const Json& j, double& v, const std::string& path, const Limits& l);
void decodeInteger(const Json& j, long double lo, long double hi, long double& out, const std::string& path);

template <std::integral I>
requires(!std::same_as<I, bool>) void decodeValue(const Json& j, I& v, const std::string& path, const Limits& l)
{
    const long double lo = std::max<long double>(std::numeric_limits<I>::min(), l.lo);
    const long double hi = std::min<long double>(std::numeric_limits<I>::max(), l.hi);
    long double out;
    decodeInteger(j, lo, hi, out, path);
    v = static_cast<I>(out);
}
template <NamedEnum E>
void decodeValue(const Json& j, E& v, const std::string& path, const Limits&)
{
    if (!j.is_string())
        fail(path, "expected one of " + enumChoices<E>());
    const auto e = tryParseEnum<E>(j.get_ref<const std::string&>());
    if (!e)
        fail(path, "unknown " + std::string(EnumNames<E>::what) + " '" + j.get<std::string>() + "' (" +
                       enumChoices<E>() + ")");
    v = *e;
}
template <IsRecord T>
void decodeValue(const Json& j, T& v, const std::string& path, const Limits&);
template <class T>
void decodeValue(const Json& j, std::vector<T>& v, const std::string& path, const Limits& l)
{
    if (!j.is_array())
        fail(path, "expected an array");
    v.clear();
    v.reserve(j.size());
    for (size_t i = 0; i < j.size(); ++i) {
        T e{};
        decodeValue(j[i], e, at(path, i), l);
        v.push_back(std::move(e));
    }
}

template <class T, size_t N>
void encodeValue(Json& j, const std::array<T, N>& v, const Limits& l)
{
    encodeValue(j, std::vector<T>(v.begin(), v.end()), l);
}
template <class T, size_t N>
void decodeValue(const Json& j, std::array<T, N>& v, const std::string& path, const Limits& l)
{
    std::vector<T> all;
    decodeValue(j, all, path, l);
    if (all.size() != N)
        fail(path, "expected " + std::to_string(N) + " values, got " + std::to_string(all.size()));
    std::copy(all.begin(), all.end(), v.begin());
}
/// A batch's outcomes are an array of scenario outcomes.
void encodeValue(Json& j, const BatchEvaluation& v, const Limits&);
void decodeValue(const Json& j, BatchEvaluation& v, const std::string& path, const Limits&);

// ---- records ------------------------------------------------------------------------------------

template <class T, class M>
void encodeField(Json& j, const T& v, const Field<T, M>& f)
{
    encodeValue(j[f.key], v.*(f.member), f.limits);
}
template <class T, class S, class M>
void encodeField(Json& j, const T& v, const SubField<T, S, M>& f)
{
    encodeValue(j[f.key], (v.*(f.outer)).*(f.member), f.limits);
}
template <class T>
void encodeField(Json& j, const T& v, const Custom<T>& f)
{
    f.encode(j[f.key], v);
}

template <class T, class M>
void decodeField(const Json& j, T& v, const Field<T, M>& f, const std::string& path)
{
    decodeValue(j, v.*(f.member), path, f.limits);
}
template <class T, class S, class M>
void decodeField(const Json& j, T& v, const SubField<T, S, M>& f, const std::string& path)
{
    decodeValue(j, (v.*(f.outer)).*(f.member), path, f.limits);
}
template <class T>
void decodeField(const Json& j, T& v, const Custom<T>& f, const std::string& path)
{
    f.decode(j, v, path);
}

template <IsRecord T>
void encodeValue(Json& j, const T& v, const Limits&)
{
    j = Json::object();
    std::apply([&](const auto&... f) { (encodeField(j, v, f), ...); }, Record<T>::fields);
}

template <IsRecord T>
void decodeValue(const Json& j, T& v, const std::string& path, const Limits&)
{
    if (!j.is_object())
        fail(path, "expected an object");
    std::set<std::string> known;
    auto one = [&](const auto& f) {
        known.insert(f.key);
        const auto it = j.find(f.key);
        if (it == j.end()) {
            if (!f.optional)
                fail(path, std::string("missing key '") + f.key + "'");
            return;
        }
        decodeField(*it, v, f, at(path, f.key));
    };
    std::apply([&](const auto&... f) { (one(f), ...); }, Record<T>::fields);
    for (const auto& [key, value] : j.items())
        if (!known.count(key))
            fail(path, "unknown key '" + key + "'");
    if constexpr (HasValidate<T>) {
        try {
            v.validate();
        } catch (const std::exception& e) {
            fail(path, e.what());
        }
    }
}

/// [lo, hi] of two members.
template <class T, class M, M T::*Lo, M T::*Hi>
void encodePair(Json& j, const T& v)
{
    j = Json::array({v.*Lo, v.*Hi});
}
template <class T, class M, M T::*Lo, M T::*Hi>
void decodePair(const Json& j, T& v, const std::string& path)
{
    if (!j.is_array() || j.size() != 2)
        fail(path, "expected [lower, upper]");
    decodeValue(j[0], v.*Lo, at(path, 0), Limits{});
    decodeValue(j[1], v.*Hi, at(path, 1), Limits{});
}
template <class T, class M, M T::*Lo, M T::*Hi>
constexpr Custom<T> pairField(const char* key)
{
    return Custom<T>{key, &encodePair<T, M, Lo, Hi>, &decodePair<T, M, Lo, Hi>};
}

} // namespace mpct::codec::detail

namespace mpct::codec::detail {

template <class T, class S, class M>
constexpr SubField<T, S, M> subField(const char* key, S T::*outer, M S::*member, Limits limits = {},
                                     bool optional = false)
{
    return SubField<T, S, M>{key, outer, member, limits, optional};
}
template <class T, class M>
constexpr Field<T, M> field(const char* key, M T::*member, Limits limits = {})
{
    return Field<T, M>{key, member, limits, false};
}
/// A field that files written before it existed lack: absent, the member keeps its default.
template <class T, class M>
constexpr Field<T, M> optionalField(const char* key, M T::*member, Limits limits = {})
{
    return Field<T, M>{key, member, limits, true};
}

} // namespace mpct::codec::detail
