#pragma once
/// \file EnumNames.h
/// The names of an enum's values, in one table per enum, so that the value is parsed once at an
/// edge (command line, JSON, GUI) and everything inside compares enums, never strings.
///
/// An enum opts in by specialising EnumNames next to its declaration:
///
///     template <> struct EnumNames<ClockKind> {
///         static constexpr const char* what = "clock";
///         static constexpr std::pair<ClockKind, const char*> names[] = {{ClockKind::Wall, "wall"}, ...};
///     };

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace mpct {

template <class E>
struct EnumNames;

template <class E>
concept NamedEnum = requires
{
    EnumNames<E>::what;
    EnumNames<E>::names;
};

/// The name of `e` ("?" for a value outside the table, which a parsed value never is).
template <NamedEnum E>
const char* toString(E e)
{
    for (const auto& [value, name] : EnumNames<E>::names)
        if (value == e)
            return name;
    return "?";
}

/// "a, b or c": the accepted names, for messages and help texts.
template <NamedEnum E>
std::string enumChoices()
{
    std::string s;
    const size_t n = std::size(EnumNames<E>::names);
    for (size_t i = 0; i < n; ++i)
        s.append(i == 0 ? "" : i + 1 == n ? " or " : ", ").append(EnumNames<E>::names[i].second);
    return s;
}

template <NamedEnum E>
std::optional<E> tryParseEnum(std::string_view s)
{
    for (const auto& [value, name] : EnumNames<E>::names)
        if (s == name)
            return value;
    return std::nullopt;
}

/// The value named `s`; throws std::invalid_argument naming the bad value and the choices.
template <NamedEnum E>
E parseEnum(std::string_view s)
{
    if (auto v = tryParseEnum<E>(s))
        return *v;
    throw std::invalid_argument("unknown " + std::string(EnumNames<E>::what) + " '" + std::string(s) + "' (" +
                                enumChoices<E>() + ")");
}

} // namespace mpct
