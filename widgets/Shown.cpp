#include "Shown.h"

#include <QCoreApplication>
#include <QLocale>

namespace mpct::gui {

namespace {

QString shownArg(const Phrase::Arg& a)
{
    switch (a.kind) {
    case Phrase::Arg::Kind::Number: return QLocale().toString(a.number, 'g', a.digits);
    case Phrase::Arg::Kind::Integer: return QLocale().toString(a.integer);
    case Phrase::Arg::Kind::Name: return shown(a.name);
    case Phrase::Arg::Kind::Phrase: return shown(a.phrases.front());
    case Phrase::Arg::Kind::List: break;
    }
    QString s;
    for (size_t i = 0; i < a.phrases.size(); ++i) {
        if (i > 0)
            s += a.joint == Phrase::Joint::And && i + 1 == a.phrases.size()
                     ? QCoreApplication::translate("Phrase", " and ")
                     : QCoreApplication::translate("Phrase", ", ");
        s += shown(a.phrases[i]);
    }
    return s;
}

} // namespace

QString shown(const Phrase& p)
{
    // Substituted here rather than with QString::arg, which would read a % inside a name.
    const QString text = p.text.empty() ? QString() : QCoreApplication::translate("Phrase", p.text.c_str());
    QString out;
    for (qsizetype i = 0; i < text.size(); ++i) {
        const QChar c = text[i];
        if (c == '%' && i + 1 < text.size() && text[i + 1] >= '1' && text[i + 1] <= '9') {
            const size_t k = static_cast<size_t>(text[i + 1].unicode() - '1');
            if (k < p.args.size()) {
                out += shownArg(p.args[k]);
                ++i;
                continue;
            }
        }
        out += c;
    }
    return out;
}

} // namespace mpct::gui
