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

QString settingText(const DesignVector& pi)
{
    const QLocale l;
    return QStringLiteral("kappa %1, mu_d %2, N_pred %3, n_ctr %4, rho_f %5, rho_cstr %6, max_iter %7")
        .arg(pi.kappa)
        .arg(l.toString(pi.mu_d, 'g', 3))
        .arg(pi.N_pred)
        .arg(pi.n_ctr)
        .arg(l.toString(pi.rho_f, 'g', 3))
        .arg(l.toString(pi.rho_cstr, 'g', 3))
        .arg(pi.max_iter);
}

} // namespace mpct::gui
