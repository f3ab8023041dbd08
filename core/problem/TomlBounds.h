#pragma once
/// \file TomlBounds.h
/// toml11 parses nested arrays and inline tables by recursion and dotted keys part by part: about
/// 7,000 nested brackets (a 14 KB file) overflow the stack, a key of 100,000 parts or a million
/// nested tables take minutes. Every reader of TOML asks this first, and refuses beyond it.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace mpct {

constexpr int kMaxTomlDepth = 32;    ///< nested arrays and inline tables (a problem document needs 3)
constexpr int kMaxTomlKeyParts = 32; ///< parts of a dotted key or table name (a problem document needs 2)

/// Where `text` first nests arrays or inline tables deeper than kMaxTomlDepth, or names a key or
/// table with more than kMaxTomlKeyParts dotted parts: (byte offset, message). One pass that lexes
/// strings and comments as TOML does; nothing else of the syntax is checked (toml11 does that).
std::optional<std::pair<size_t, std::string>> tomlBeyondBounds(std::string_view text);

} // namespace mpct
