#include "base/Phrase.h"

#include <cstdio>

namespace mpct {

Phrase& Phrase::number(double v, int digits)
{
    Arg a;
    a.kind = Arg::Kind::Number;
    a.number = v;
    a.digits = digits;
    args.push_back(std::move(a));
    return *this;
}

Phrase& Phrase::integer(long long v)
{
    Arg a;
    a.kind = Arg::Kind::Integer;
    a.integer = v;
    args.push_back(std::move(a));
    return *this;
}

Phrase& Phrase::name(std::string v)
{
    Arg a;
    a.kind = Arg::Kind::Name;
    a.name = std::move(v);
    args.push_back(std::move(a));
    return *this;
}

Phrase& Phrase::phrase(Phrase p)
{
    Arg a;
    a.kind = Arg::Kind::Phrase;
    a.phrases.push_back(std::move(p));
    args.push_back(std::move(a));
    return *this;
}

Phrase& Phrase::list(std::vector<Phrase> items, Joint joint)
{
    Arg a;
    a.kind = Arg::Kind::List;
    a.phrases = std::move(items);
    a.joint = joint;
    args.push_back(std::move(a));
    return *this;
}

std::string shortNumber(double v, int digits)
{
    char b[64];
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    return b;
}

namespace {

std::string renderArg(const Phrase::Arg& a)
{
    switch (a.kind) {
    case Phrase::Arg::Kind::Number: return shortNumber(a.number, a.digits);
    case Phrase::Arg::Kind::Integer: return std::to_string(a.integer);
    case Phrase::Arg::Kind::Name: return a.name;
    case Phrase::Arg::Kind::Phrase: return render(a.phrases.front());
    case Phrase::Arg::Kind::List: break;
    }
    std::string s;
    for (size_t i = 0; i < a.phrases.size(); ++i) {
        if (i > 0)
            s += a.joint == Phrase::Joint::And && i + 1 == a.phrases.size() ? " and " : ", ";
        s += render(a.phrases[i]);
    }
    return s;
}

} // namespace

std::string render(const Phrase& p)
{
    std::string out;
    for (size_t i = 0; i < p.text.size(); ++i) {
        const char c = p.text[i];
        if (c == '%' && i + 1 < p.text.size() && p.text[i + 1] >= '1' && p.text[i + 1] <= '9') {
            const size_t k = static_cast<size_t>(p.text[i + 1] - '1');
            if (k < p.args.size()) {
                out += renderArg(p.args[k]);
                ++i;
                continue;
            }
        }
        out += c;
    }
    return out;
}

} // namespace mpct
