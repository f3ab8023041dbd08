#include "problem/TomlBounds.h"

#include <vector>

namespace mpct {

std::optional<std::pair<size_t, std::string>> tomlBeyondBounds(std::string_view t)
{
    // What encloses the current position: 'A' an array, 'T' an inline table, 'H' a table header.
    std::vector<char> stack;
    bool keyContext = true; // where a key may be written: a line's start, or after { or , in a table
    int parts = 1;
    const size_t n = t.size();
    auto tooDeep = [&](size_t at) {
        return std::make_pair(at, std::string("document: arrays and inline tables nested more than ") +
                                      std::to_string(kMaxTomlDepth) + " deep");
    };
    for (size_t i = 0; i < n; ++i) {
        const char c = t[i];
        switch (c) {
        case '#':
            while (i < n && t[i] != '\n')
                ++i;
            --i; // the newline is seen next
            break;
        case '\n':
            if (stack.empty()) {
                keyContext = true;
                parts = 1;
            }
            break;
        case '"':
        case '\'': {
            const bool multi = t.substr(i, 3) == std::string_view(c == '"' ? "\"\"\"" : "'''");
            const size_t start = i;
            i += multi ? 3 : 1;
            while (i < n) {
                if (c == '"' && t[i] == '\\') {
                    i += 2;
                    continue;
                }
                if (!multi && t[i] == '\n')
                    break; // unterminated: toml11 says so
                if (t[i] == c && (!multi || t.substr(i, 3) == t.substr(start, 3)))
                    break;
                ++i;
            }
            if (multi && i < n)
                i += 2;
            break;
        }
        case '[':
            if (stack.empty() && keyContext) {
                stack.push_back('H'); // a table header: its name is a key
                parts = 1;
                if (i + 1 < n && t[i + 1] == '[')
                    ++i;
                break;
            }
            stack.push_back('A');
            keyContext = false;
            if (stack.size() > static_cast<size_t>(kMaxTomlDepth))
                return tooDeep(i);
            break;
        case '{':
            stack.push_back('T');
            keyContext = true;
            parts = 1;
            if (stack.size() > static_cast<size_t>(kMaxTomlDepth))
                return tooDeep(i);
            break;
        case ']':
        case '}':
            if (!stack.empty()) {
                const char top = stack.back();
                stack.pop_back();
                if (top == 'H') {
                    if (i + 1 < n && t[i + 1] == ']')
                        ++i;
                    keyContext = false;
                }
            }
            if (!stack.empty() && stack.back() == 'T')
                keyContext = false;
            break;
        case ',':
            if (!stack.empty() && stack.back() == 'T') {
                keyContext = true;
                parts = 1;
            }
            break;
        case '=':
            if (stack.empty() || stack.back() == 'T')
                keyContext = false;
            break;
        case '.':
            if (keyContext || (!stack.empty() && stack.back() == 'H'))
                if (++parts > kMaxTomlKeyParts)
                    return std::make_pair(i, std::string("document: a key with more than ") +
                                                 std::to_string(kMaxTomlKeyParts) + " dotted parts");
            break;
        default: break;
        }
    }
    return std::nullopt;
}

} // namespace mpct
