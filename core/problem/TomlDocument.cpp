#include "problem/TomlDocument.h"

#include "problem/ProblemReader.h"
#include "problem/TomlBounds.h"

#include "base/Escape.h"
#include "expr/ExpressionParser.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

namespace mpct {

namespace {

/// True if the TOML integer literal `t` (sign, _ separators, 0x/0o/0b) fits in int64.
bool fitsInt64(const std::string& t)
{
    std::string digits;
    int base = 10;
    size_t i = 0;
    const bool negative = !t.empty() && t[0] == '-';
    if (!t.empty() && (t[0] == '-' || t[0] == '+'))
        i = 1;
    if (t.size() > i + 1 && t[i] == '0' && (t[i + 1] == 'x' || t[i + 1] == 'o' || t[i + 1] == 'b')) {
        base = t[i + 1] == 'x' ? 16 : t[i + 1] == 'o' ? 8 : 2;
        i += 2;
    }
    for (; i < t.size(); ++i)
        if (t[i] != '_')
            digits += t[i];
    if (negative)
        digits.insert(digits.begin(), '-');
    std::int64_t out = 0;
    const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), out, base);
    return r.ec == std::errc() && r.ptr == digits.data() + digits.size();
}

} // namespace

size_t invalidUtf8Offset(const std::string& text)
{
    const std::string_view t(text);
    for (size_t i = 0; i < t.size();) {
        const size_t n = utf8SequenceLength(t.substr(i));
        if (n == 0)
            return i;
        i += n;
    }
    return std::string::npos;
}

std::string tomlSyntaxMessage(const std::string& what)
{
    std::string s = what.substr(0, what.find('\n'));
    for (const char* prefix : {"[error] ", "[error]"})
        if (s.rfind(prefix, 0) == 0)
            s = s.substr(std::string(prefix).size());
    // toml11 prefixes the name of its internal function: "toml::parse_xxx: message"
    auto colon = s.find(": ");
    if (s.rfind("toml::", 0) == 0 && colon != std::string::npos)
        s = s.substr(colon + 2);
    return s;
}

TomlDocument::TomlDocument(const std::string& text, std::string file) : m_text(text), m_file(std::move(file))
{
    m_lineStarts.push_back(0);
    for (size_t i = 0; i < text.size(); ++i)
        if (text[i] == '\n')
            m_lineStarts.push_back(i + 1);
}

std::optional<toml::value> TomlDocument::parse(size_t maxBytes, const std::string& sizeLimit)
{
    if (m_text.size() > maxBytes) {
        error(SourcePos{1, 1}, "document: " + std::to_string(m_text.size()) + " bytes; " + sizeLimit + " (" +
                                   std::to_string(maxBytes) + " bytes)");
        return std::nullopt;
    }
    // toml11 3.7 reads past its buffer when it reports invalid UTF-8 inside a multi-line literal
    // string, and recurses without bound into nesting: both are refused before it sees the text.
    if (const size_t bad = invalidUtf8Offset(m_text); bad != std::string::npos) {
        error(posAt(bad), "document: invalid UTF-8 (a TOML document is UTF-8 text)");
        return std::nullopt;
    }
    if (const auto beyond = tomlBeyondBounds(m_text)) {
        error(posAt(beyond->first), beyond->second);
        return std::nullopt;
    }
    toml::value root;
    try {
        std::istringstream is(m_text);
        root = toml::parse(is, m_file);
    } catch (const toml::exception& e) {
        error(SourcePos{static_cast<int>(e.location().line()), static_cast<int>(e.location().column())},
              "TOML syntax: " + tomlSyntaxMessage(e.what()));
        return std::nullopt;
    } catch (const std::exception& e) {
        error(SourcePos{1, 1}, std::string("TOML syntax: ") + e.what());
        return std::nullopt;
    }
    if (!root.is_table()) {
        error(SourcePos{1, 1}, "document: expected a TOML table");
        return std::nullopt;
    }
    return root;
}

/// Read from toml11's region directly: its location() counts the newlines from the start of the
/// document at every call, which made reading a long document quadratic.
long TomlDocument::offsetOf(const toml::value& v)
{
    const auto* r = dynamic_cast<const toml::detail::region*>(toml::detail::get_region(v));
    return r ? static_cast<long>(std::distance(r->begin(), r->first())) : -1;
}

SourcePos TomlDocument::posAt(size_t offset) const
{
    const auto it = std::upper_bound(m_lineStarts.begin(), m_lineStarts.end(), offset);
    const size_t line = static_cast<size_t>(it - m_lineStarts.begin());
    return SourcePos{static_cast<int>(line), static_cast<int>(offset - m_lineStarts[line - 1] + 1)};
}

SourcePos TomlDocument::posOf(const toml::value& v) const
{
    const long o = offsetOf(v);
    if (o >= 0)
        return posAt(static_cast<size_t>(o));
    const auto loc = v.location();
    return SourcePos{static_cast<int>(loc.line()), static_cast<int>(loc.column())};
}

SourcePos TomlDocument::contentPos(const toml::value& v) const
{
    SourcePos pos = posOf(v);
    const long o = offsetOf(v);
    if (o < 0)
        return pos;
    const size_t c = static_cast<size_t>(o);
    if (m_text.compare(c, 3, "\"\"\"") == 0 || m_text.compare(c, 3, "'''") == 0)
        pos.column += 3;
    else if (c < m_text.size() && (m_text[c] == '"' || m_text[c] == '\''))
        pos.column += 1;
    return pos;
}

std::vector<std::pair<std::string, const toml::value*>> TomlDocument::ordered(const toml::value& t) const
{
    std::vector<std::pair<std::string, const toml::value*>> out;
    for (const auto& [k, v] : t.as_table())
        out.emplace_back(k, &v);
    std::vector<std::pair<long, size_t>> at; // (offset, index): each offset read once
    for (size_t i = 0; i < out.size(); ++i)
        at.emplace_back(offsetOf(*out[i].second), i);
    std::sort(at.begin(), at.end());
    std::vector<std::pair<std::string, const toml::value*>> sorted;
    for (const auto& [offset, i] : at)
        sorted.push_back(std::move(out[i]));
    return sorted;
}

const toml::value* TomlDocument::find(const toml::value& table, const std::string& key)
{
    const auto& t = table.as_table();
    auto it = t.find(key);
    return it == t.end() ? nullptr : &it->second;
}

bool TomlDocument::hasKey(const toml::value& t, const std::string& k) { return t.as_table().count(k) > 0; }

void TomlDocument::checkKeys(const toml::value& table, const std::string& where, const std::set<std::string>& allowed)
{
    for (const auto& [k, v] : ordered(table)) {
        if (!allowed.count(k)) {
            std::string list;
            for (const auto& a : allowed)
                list += (list.empty() ? "" : ", ") + a;
            error(posOf(*v), (where.empty() ? "" : where + ".") + k + ": unknown key (expected one of " + list + ")");
        }
    }
}

std::optional<double> TomlDocument::number(const toml::value& v, const std::string& field)
{
    double d;
    if (v.is_integer()) {
        // toml11 clamps an integer that does not fit to the int64 range; TOML says it is an
        // error. A clamped value is told apart by its literal.
        const std::int64_t i = v.as_integer();
        if ((i == std::numeric_limits<std::int64_t>::max() || i == std::numeric_limits<std::int64_t>::min()) &&
            !fitsInt64(literalOf(v))) {
            error(posOf(v), field + ": the integer " + shortened(literalOf(v)) +
                                " does not fit in 64 bits (write it as a float, e.g. 1e26)");
            return std::nullopt;
        }
        d = static_cast<double>(i);
    } else if (v.is_floating()) {
        d = v.as_floating();
    } else {
        error(posOf(v), field + ": expected a number");
        return std::nullopt;
    }
    if (!std::isfinite(d)) {
        error(posOf(v), field + ": number must be finite, got " + std::to_string(d));
        return std::nullopt;
    }
    return d;
}

const toml::value* TomlDocument::table(const toml::value& parent, const std::string& key, bool required,
                                       const std::string& where)
{
    const toml::value* v = find(parent, key);
    const std::string field = where.empty() ? key : where + "." + key;
    if (!v) {
        if (required)
            error(where.empty() ? SourcePos{1, 1} : posOf(parent), field + ": missing section [" + field + "]");
        return nullptr;
    }
    if (!v->is_table()) {
        error(posOf(*v), field + ": expected a table [" + field + "]");
        return nullptr;
    }
    return v;
}

std::string TomlDocument::literalOf(const toml::value& v) const
{
    const auto* r = dynamic_cast<const toml::detail::region*>(toml::detail::get_region(v));
    const long o = offsetOf(v);
    return r && o >= 0 ? m_text.substr(static_cast<size_t>(o), r->size()) : std::string();
}

std::optional<std::vector<double>> TomlDocument::numbers(const toml::value& v, const std::string& field,
                                                         size_t expected, const std::string& what)
{
    if (!v.is_array()) {
        error(posOf(v), field + ": expected an array of " + std::to_string(expected) + " numbers");
        return std::nullopt;
    }
    const auto& a = v.as_array();
    if (a.size() != expected) {
        error(posOf(v), field + ": expected " + std::to_string(expected) + " numbers (one per " + what + "), got " +
                            std::to_string(a.size()));
        return std::nullopt;
    }
    std::vector<double> out;
    bool ok = true;
    for (size_t i = 0; i < a.size(); ++i) {
        auto d = number(a[i], field + "[" + std::to_string(i + 1) + "]");
        ok = ok && d.has_value();
        out.push_back(d.value_or(0.0));
    }
    if (!ok)
        return std::nullopt;
    return out;
}

} // namespace mpct
