#pragma once
/// \file TomlDocument.h
/// What every TOML reader of the tool shares (the problem document's, the device profile's): the
/// guards a text passes before toml11 sees it (its size, UTF-8, the nesting bounds of
/// TomlBounds.h), toml11's syntax message cut to its first line, positions as an editor counts
/// them, keys checked against the allowed ones, and numbers that are finite and fit. Errors are
/// collected as Diagnostics; a reader that stops at the first (a profile) throws it.
/// Internal to core: toml11 is heavy to compile, and only the readers include this header.

#include "problem/Diagnostic.h"

#include <toml.hpp>

#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace mpct {

class TomlDocument {
public:
    TomlDocument(const std::string& text, std::string file);

    /// The root table once every guard passed: at most `maxBytes` (`sizeLimit` says so in words),
    /// UTF-8, within the nesting bounds, TOML, a table. Otherwise nullopt with the reason in errors().
    std::optional<toml::value> parse(size_t maxBytes, const std::string& sizeLimit);

    const Diagnostics& errors() const { return m_errors; }
    void error(SourcePos pos, const std::string& message) { m_errors.push_back({m_file, pos, message}); }

    SourcePos posAt(size_t offset) const;
    SourcePos posOf(const toml::value& v) const;
    /// Where the first character of a string value's content is (after its quotes).
    SourcePos contentPos(const toml::value& v) const;

    /// Entries of a table in document order (toml11 stores them unordered).
    std::vector<std::pair<std::string, const toml::value*>> ordered(const toml::value& table) const;
    static const toml::value* find(const toml::value& table, const std::string& key);
    static bool hasKey(const toml::value& table, const std::string& key);
    /// Reports each key of `table` not in `allowed`, as `where.key: unknown key (expected one of ...)`.
    void checkKeys(const toml::value& table, const std::string& where, const std::set<std::string>& allowed);
    /// A finite number (an integer that fits in 64 bits, or a float), else nullopt after reporting.
    std::optional<double> number(const toml::value& v, const std::string& field);
    /// An array of exactly `expected` numbers (one per `what`), else nullopt after reporting.
    std::optional<std::vector<double>> numbers(const toml::value& v, const std::string& field, size_t expected,
                                               const std::string& what);
    /// The table under `key` of `parent` (`where`: the parent's name in messages), else null after
    /// reporting it missing (when `required`) or not a table.
    const toml::value* table(const toml::value& parent, const std::string& key, bool required,
                             const std::string& where = "");
    /// The value's text as written in the document.
    std::string literalOf(const toml::value& v) const;

protected:
    const std::string& m_text;
    std::string m_file;

private:
    /// Where `v` starts in the text, as a byte offset (-1 if toml11 does not say).
    static long offsetOf(const toml::value& v);

    std::vector<size_t> m_lineStarts; ///< offset of the first character of each line
    Diagnostics m_errors;
};

/// toml11's message, its first line without its "[error]" and internal function name.
std::string tomlSyntaxMessage(const std::string& what);

} // namespace mpct
