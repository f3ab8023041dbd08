#pragma once
/// \file Language.h
/// The workbench's language: its own texts (mpctuner_<lang>.qm, in the application's resources
/// under :/i18n) and Qt's (the standard buttons and dialogs: Save, Discard, Cancel; Debian's
/// qt6-translations-l10n, in tools/packages.txt), both for one locale.

#include <QLocale>
#include <QTranslator>

#include <memory>
#include <vector>

namespace mpct::gui {

/// Installs into the running application the translations it has for `locale`; they stay in
/// effect while the returned translators live.
std::vector<std::unique_ptr<QTranslator>> installTranslations(const QLocale& locale);

} // namespace mpct::gui
