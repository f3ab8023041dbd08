#include "Language.h"

#include <QCoreApplication>
#include <QLibraryInfo>

namespace mpct::gui {

std::vector<std::unique_ptr<QTranslator>> installTranslations(const QLocale& locale)
{
    std::vector<std::unique_ptr<QTranslator>> out;
    const std::pair<const char*, QString> sources[] = {{"mpctuner", QStringLiteral(":/i18n")},
                                                       {"qtbase", QLibraryInfo::path(QLibraryInfo::TranslationsPath)}};
    for (const auto& [name, folder] : sources) {
        auto t = std::make_unique<QTranslator>();
        if (t->load(locale, QString::fromLatin1(name), QStringLiteral("_"), folder)) {
            QCoreApplication::installTranslator(t.get());
            out.push_back(std::move(t));
        }
    }
    return out;
}

} // namespace mpct::gui
