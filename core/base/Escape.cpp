#include "base/Escape.h"

#include <algorithm>
#include <cstdio>

namespace mpct {

size_t utf8SequenceLength(std::string_view s)
{
    if (s.empty())
        return 0;
    const auto b = [&](size_t i) { return static_cast<unsigned char>(s[i]); };
    const unsigned char c = b(0);
    if (c < 0x80)
        return 1;
    size_t n;
    unsigned cp;
    if (c >= 0xC2 && c <= 0xDF)
        n = 2, cp = c & 0x1Fu;
    else if (c >= 0xE0 && c <= 0xEF)
        n = 3, cp = c & 0x0Fu;
    else if (c >= 0xF0 && c <= 0xF4)
        n = 4, cp = c & 0x07u;
    else
        return 0;
    if (s.size() < n)
        return 0;
    for (size_t i = 1; i < n; ++i) {
        if ((b(i) & 0xC0u) != 0x80u)
            return 0;
        cp = (cp << 6) | (b(i) & 0x3Fu);
    }
    const bool overlong = (n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000);
    if (overlong || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
        return 0;
    return n;
}

unsigned utf8CodePoint(std::string_view s, size_t n)
{
    const unsigned char c = static_cast<unsigned char>(s[0]);
    unsigned cp = n == 1 ? c : n == 2 ? (c & 0x1Fu) : n == 3 ? (c & 0x0Fu) : (c & 0x07u);
    for (size_t i = 1; i < n; ++i)
        cp = (cp << 6) | (static_cast<unsigned char>(s[i]) & 0x3Fu);
    return cp;
}

bool invisibleCodePoint(unsigned cp)
{
    return cp < 0x20 || (cp >= 0x7F && cp <= 0x9F) || (cp >= 0x200B && cp <= 0x200F) ||
           (cp >= 0x202A && cp <= 0x202E) || (cp >= 0x2060 && cp <= 0x2069) || cp == 0x061C || cp == 0xFEFF ||
           cp == 0x2028 || cp == 0x2029 || (cp >= 0xFFF9 && cp <= 0xFFFB);
}

namespace {
std::string hexByte(unsigned char c)
{
    char b[8];
    std::snprintf(b, sizeof b, "\\x%02x", c);
    return b;
}
std::string codePoint(unsigned cp)
{
    char b[16];
    std::snprintf(b, sizeof b, cp > 0xFFFF ? "\\U%08x" : "\\u%04x", cp);
    return b;
}
bool commentSafe(char c)
{
    if (c >= 'a' && c <= 'z')
        return true;
    if (c >= 'A' && c <= 'Z')
        return true;
    if (c >= '0' && c <= '9')
        return true;
    return std::string_view(" .,;:-_+=()[]{}<>'\"!#%&|~^@$`").find(c) != std::string_view::npos;
}
} // namespace

std::string cCommentText(std::string_view t)
{
    std::string out;
    for (size_t i = 0; i < t.size();) {
        const unsigned char c = static_cast<unsigned char>(t[i]);
        if (c < 0x80) {
            out += commentSafe(t[i]) ? std::string(1, t[i]) : hexByte(c);
            ++i;
            continue;
        }
        const size_t n = utf8SequenceLength(t.substr(i));
        if (n) {
            out += codePoint(utf8CodePoint(t.substr(i), n));
            i += n;
        } else {
            out += hexByte(c);
            ++i;
        }
    }
    return out;
}

std::string printable(std::string_view t)
{
    std::string out;
    for (size_t i = 0; i < t.size();) {
        const unsigned char c = static_cast<unsigned char>(t[i]);
        if (c == '\n' || c == '\t' || (c >= 0x20 && c < 0x7F)) {
            out += t[i++];
            continue;
        }
        if (c < 0x80) {
            out += hexByte(c);
            ++i;
            continue;
        }
        const size_t n = utf8SequenceLength(t.substr(i));
        if (!n) {
            out += hexByte(c);
            ++i;
            continue;
        }
        const unsigned cp = utf8CodePoint(t.substr(i), n);
        if (invisibleCodePoint(cp))
            out += codePoint(cp);
        else
            out.append(t.substr(i, n));
        i += n;
    }
    return out;
}

std::string cStringLiteral(std::string_view t)
{
    std::string out = "\"";
    for (const char ch : t) {
        const unsigned char c = static_cast<unsigned char>(ch);
        if (ch == '"' || ch == '\\' || ch == '?') {
            out += '\\';
            out += ch;
        } else if (c >= 0x20 && c < 0x7F) {
            out += ch;
        } else {
            char b[8];
            std::snprintf(b, sizeof b, "\\%03o", c);
            out += b;
        }
    }
    return out + "\"";
}

std::string markdownCode(std::string_view t)
{
    std::string body;
    size_t run = 0, longest = 0;
    for (size_t i = 0; i < t.size();) {
        const unsigned char c = static_cast<unsigned char>(t[i]);
        if (c == '`') {
            longest = std::max(longest, ++run);
            body += '`';
            ++i;
            continue;
        }
        run = 0;
        if (c < 0x20 || c == 0x7F) {
            body += ' ';
            ++i;
        } else if (c < 0x80) {
            body += t[i++];
        } else if (const size_t n = utf8SequenceLength(t.substr(i))) {
            const unsigned cp = utf8CodePoint(t.substr(i), n);
            if (invisibleCodePoint(cp))
                body += codePoint(cp);
            else
                body.append(t.substr(i, n));
            i += n;
        } else {
            body += "\xEF\xBF\xBD"; // U+FFFD
            ++i;
        }
    }
    const std::string fence(longest + 1, '`');
    // A space inside the fences when the content starts or ends with a backtick (CommonMark
    // strips one on each side).
    const bool pad = !body.empty() && (body.front() == '`' || body.back() == '`');
    return fence + (pad ? " " : "") + body + (pad ? " " : "") + fence;
}

std::string csvCell(std::string_view t)
{
    std::string cell(t);
    if (!cell.empty() && std::string_view("=+-@\t\r").find(cell.front()) != std::string_view::npos)
        cell.insert(cell.begin(), '\'');
    if (cell.find_first_of(",\"\n\r") == std::string::npos)
        return cell;
    std::string out = "\"";
    for (char c : cell) {
        if (c == '"')
            out += '"';
        out += c;
    }
    return out + "\"";
}

std::string tomlString(std::string_view t)
{
    std::string out = "\"";
    for (size_t i = 0; i < t.size();) {
        const unsigned char c = static_cast<unsigned char>(t[i]);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += t[i++];
        } else if (c == '\n') {
            out += "\\n", ++i;
        } else if (c == '\t') {
            out += "\\t", ++i;
        } else if (c < 0x20 || c == 0x7F) {
            char b[8];
            std::snprintf(b, sizeof b, "\\u%04x", c);
            out += b;
            ++i;
        } else if (c < 0x80) {
            out += t[i++];
        } else if (const size_t n = utf8SequenceLength(t.substr(i))) {
            out.append(t.substr(i, n));
            i += n;
        } else {
            out += "\\ufffd";
            ++i;
        }
    }
    return out + "\"";
}

} // namespace mpct
